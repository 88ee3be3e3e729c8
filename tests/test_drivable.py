"""The drivable area: synthetic lane / junction / walking-area shapes with known answers, and the
strip network's real lane and junction shapes (sumolib, the shipped net file)."""
from __future__ import annotations

import numpy as np
import pytest
import shapely

from cosim.closed_loop.drivable import build_drivable_area, network_drivable_area, outside_distance
from cosim.sumo.mapping import load_net_map
from cosim.sumo.networks import network_files
from driveirl.geometry import box_corners

L, W = 4.8, 1.9  # [m] the ego box
LANE_W = 3.2  # [m]


def box(x, y, yaw=0.0):
    return box_corners(np.array([x, y]), np.array(yaw), L, W)


def rect(x0, y0, x1, y1):
    return np.array([(x0, y0), (x1, y0), (x1, y1), (x0, y1)], float)


def test_straight_lane_inside_over_the_edge_and_past_the_flat_end():
    area = build_drivable_area([(np.array([(0.0, 0.0), (25.0, 0.0), (50.0, 0.0)]), LANE_W)])
    assert outside_distance(box(25.0, 0.0), area) == 0.0
    # the left side 0.5 m over the lane's left edge (y = 1.6)
    assert outside_distance(box(25.0, LANE_W / 2 + 0.5 - W / 2), area) == pytest.approx(0.5)
    # the front 0.5 m past the lane's end: flat caps (a round cap of radius 1.6 m would still cover it)
    assert outside_distance(box(50.0 + 0.5 - L / 2, 0.0), area) == pytest.approx(0.5)
    # a single point: its distance; the boundary counts as inside
    assert outside_distance(np.array([[10.0, -4.6]]), area) == pytest.approx(3.0)
    assert outside_distance(np.array([[10.0, 1.6]]), area) == 0.0


def test_junction_polygon_covers_the_gap_between_two_lanes():
    lanes = [(np.array([(0.0, 0.0), (20.0, 0.0)]), LANE_W), (np.array([(30.0, 0.0), (50.0, 0.0)]), LANE_W)]
    assert outside_distance(box(25.0, 0.0), build_drivable_area(lanes)) == pytest.approx(5.0 - L / 2)
    area = build_drivable_area(lanes, junctions=[rect(20.0, -1.6, 30.0, 1.6)])
    assert outside_distance(box(25.0, 0.0), area) == 0.0
    assert outside_distance(box(25.0, 1.6 + 0.5 - W / 2), area) == pytest.approx(0.5)
    # degenerate junction shapes (a dead end's line) add nothing
    area = build_drivable_area(lanes, junctions=[np.array([(20.0, 0.0), (30.0, 0.0), (20.0, 0.0)]),
                                                 np.zeros((0, 2))])
    assert area.geom_type == "MultiPolygon" and area.area == pytest.approx(2 * 20.0 * LANE_W)


def test_walking_area_and_sidewalk_are_not_drivable():
    lane = (np.array([(0.0, 0.0), (20.0, 0.0)]), LANE_W)
    # the junction reaches over the sidewalk corner (y -4.6 .. -1.6), which is a walking area
    area = build_drivable_area([lane], junctions=[rect(20.0, -4.6, 30.0, 1.6)],
                               walkingareas=[rect(20.0, -4.6, 30.0, -1.6)])
    assert outside_distance(box(25.0, 0.0), area) == 0.0
    assert outside_distance(box(25.0, -3.1), area) == pytest.approx(-1.6 - (-3.1 - W / 2))
    # a walking area over a vehicle lane does not take the lane away
    area = build_drivable_area([lane], walkingareas=[rect(5.0, -4.6, 15.0, 1.6)])
    assert outside_distance(box(10.0, 0.0), area) == 0.0
    # only vehicle lanes are passed in: a sidewalk-only area is off the road
    assert outside_distance(box(10.0, -3.1), area) == pytest.approx(-1.6 - (-3.1 - W / 2))
    with pytest.raises(ValueError, match="no vehicle lane"):
        build_drivable_area([], junctions=[rect(20.0, -4.6, 30.0, 1.6)])


# ------------------------------------------------------------------------------------------
# the strip network (networks/strip/)
# ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def strip():
    f = str(network_files("strip").net)
    return load_net_map(f), network_drivable_area(f)


def test_strip_area_built_once_from_vehicle_lanes_and_junctions(strip):
    nm, area = strip
    assert network_drivable_area(str(network_files("strip").net)) is area  # cached per process
    assert shapely.is_prepared(area) and area.geom_type == "Polygon"  # one connected road
    lanes_only = build_drivable_area([(ln.centerline, ln.width) for ln in nm.context.lanes])
    # entering a turnaround 0.75 m right of lane 3's centreline (yaw 78 deg at the north end; the
    # other three end junctions mirrored): a front corner lies in the end junction's trapezoid
    # beyond the boulevard lanes' ends, 0.42 m outside every lane (the old half-width segments
    # said the same: an offroad takeover), but on the real road
    yaw = np.radians(78.0)
    for sx, sy in ((1, 1), (-1, 1), (1, -1), (-1, -1)):  # y = 2604.55 / -4.55
        b = box(sx * 6.31, 1300.0 + sy * 1304.55, np.arctan2(sy * np.sin(yaw), sx * np.cos(yaw)))
        assert outside_distance(b, lanes_only) == pytest.approx(0.42, abs=0.01)
        assert outside_distance(b, area) == 0.0
    # the ego at the north loop's top, heading 14 deg outward (strip_route's offroad takeover with
    # driveirl): its front corner leaves the real turnaround lane, no junction there
    assert outside_distance(box(5.62, 2620.13, np.radians(128.1)), area) == pytest.approx(0.31, abs=0.01)
    # the loop's inside is off the road: its centre is 9 - 1.6 m from the lane's inner edge
    assert outside_distance(np.array([[0.0, 2612.8]]), area) == pytest.approx(7.35, abs=0.05)
    # boulevard: lanes 1-3 from x = 3 to 12.6 m (NB), a 6 m median, a 3 m sidewalk (lane 0)
    assert outside_distance(np.array([[0.0, 300.0]]), area) == pytest.approx(3.0)  # the median's middle
    assert outside_distance(np.array([[14.1, 300.0]]), area) == pytest.approx(1.5)  # on the NB sidewalk
    assert outside_distance(box(7.8, 300.0, np.pi / 2), area) == 0.0  # lane 2
    assert outside_distance(box(12.6 + 0.4 - W / 2, 300.0, np.pi / 2), area) == pytest.approx(0.4)
    assert outside_distance(box(60.0, 300.0), area) > 40.0  # far off the road


def test_strip_walking_areas_in_junctions_are_off_the_road(strip):
    nm, area = strip
    walk = [shapely.Polygon(w) for w in nm.walkingareas if len(w) >= 3]
    tropicana = [n for n in nm.net.getNodes() if n.getID() == "tropicana"][0]
    junction = shapely.Polygon(tropicana.getShape())
    inside = [w for w in walk if shapely.intersection(w, junction).area > 1.0]
    assert len(inside) == 6  # the signalized intersection's 4 sidewalk corners and 2 median refuges
    for w in inside:
        p = shapely.get_coordinates(shapely.point_on_surface(shapely.difference(w, area)))
        assert outside_distance(p, area) > 0.0

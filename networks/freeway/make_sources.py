"""Writes the plain-XML sources of the freeway network (nodes, edges, connections).

netconvert reads the committed ``freeway.*.xml`` files (see freeway.netccfg); this script writes
them so that the ramp curves and the lane alignment stay consistent. Edit the script, not the
XML, then:

    python networks/freeway/make_sources.py      # rewrites the sources
    cosim networks build   (or: cd networks/freeway && netconvert -c freeway.netccfg)

Coordinates [m]: x east, y north. The main line runs along +x. Its edges are laid to the right
of a reference line at y = REF_Y (``spreadType="right"``), so lane centres do not move when the
lane count changes: on a 3-lane edge lane 0 (right) is at y = -3.6, lane 1 (middle) at y = 0 and
lane 2 (left) at y = +3.6; the 4-lane acceleration edge adds its lane 0 at y = -7.2. The ramps are
one-lane edges whose shapes are their centrelines (``spreadType="center"``).
"""
from __future__ import annotations

import math
from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent

LANE_W = 3.6  # [m] every lane (a US freeway lane is 12 ft)
REF_Y = 1.5 * LANE_W  # [m] left border of the eastbound carriageway (5.4)
FREEWAY_SPEED = 29.06  # [m/s] 65 mph
RAMP_SPEED = 20.12  # [m/s] 45 mph, both ramps
ARTERIAL_SPEED = 20.12  # [m/s] 45 mph
MEDIAN_W = 2.0  # [m] between the arterial's two carriageways

GORE_X = 1000.0  # [m] on-ramp nose: the acceleration lane starts here
MERGE_END_X = 1350.0  # [m] the acceleration lane ends here (350 m parallel lane)
DIVERGE_X = 2500.0  # [m] the freeway ends: lane 0 leaves on the exit, lanes 1-2 become the arterial
ARTERIAL_END_X = 3700.0  # [m]

RAMP_STRAIGHT_M = 250.0  # [m] straight part of each ramp, away from the main line
RAMP_CURVE_M = 300.0  # [m] along x, the reverse curve between the ramp and the main line
RAMP_OFFSET_M = 52.8  # [m] lateral shift of the reverse curve
RAMP_STEP_M = 15.0  # [m] shape vertex spacing along x on the curve


def lane_y(index: int, n_lanes: int) -> float:
    """[m] centre y of lane ``index`` (0 = right) of an eastbound edge with ``n_lanes``; lanes
    keep their place when the count changes as long as the left lanes stay the same lanes."""
    return REF_Y - (n_lanes - index - 0.5) * LANE_W


ACCEL_LANE_Y = lane_y(0, 4)  # -7.2
RIGHT_LANE_Y = lane_y(0, 3)  # -3.6


def reverse_curve(x0: float, y0: float, x1: float, y1: float, step: float = RAMP_STEP_M) -> list[tuple[float, float]]:
    """Points of two tangent circular arcs (equal radii) from (x0, y0) heading +x to (x1, y1)
    heading +x: the ramp's S-curve."""
    dx, dy = x1 - x0, y1 - y0
    theta = 2.0 * math.atan2(abs(dy), dx)  # deflection of each arc: tan(theta / 2) = |dy| / dx
    radius = dx / (2.0 * math.sin(theta))
    sgn = 1.0 if dy > 0 else -1.0
    pts = []
    n = max(2, int(round(dx / step)))
    for i in range(n + 1):
        x = x0 + dx * i / n
        if x - x0 <= dx / 2.0:  # first arc, centre above (sgn) the start
            u = x - x0
            y = y0 + sgn * (radius - math.sqrt(max(radius ** 2 - u ** 2, 0.0)))
        else:  # second arc, mirrored about the curve's midpoint
            u = x1 - x
            y = y1 - sgn * (radius - math.sqrt(max(radius ** 2 - u ** 2, 0.0)))
        pts.append((round(x, 2), round(y, 2)))
    return pts


def ramp_radius_m() -> float:
    theta = 2.0 * math.atan2(RAMP_OFFSET_M, RAMP_CURVE_M)
    return RAMP_CURVE_M / (2.0 * math.sin(theta))


def nodes() -> list[dict]:
    ramp_y0 = ACCEL_LANE_Y - RAMP_OFFSET_M
    exit_y = RIGHT_LANE_Y - RAMP_OFFSET_M
    wb_ref = REF_Y + MEDIAN_W
    return [
        dict(id="fwy_start", x=0.0, y=REF_Y, type="priority"),
        dict(id="gore", x=GORE_X, y=REF_Y, type="priority"),
        dict(id="merge_end", x=MERGE_END_X, y=REF_Y, type="priority"),
        dict(id="diverge", x=DIVERGE_X, y=REF_Y, type="priority"),
        dict(id="art_end", x=ARTERIAL_END_X, y=REF_Y, type="priority"),
        dict(id="ramp_start", x=GORE_X - RAMP_CURVE_M - RAMP_STRAIGHT_M, y=ramp_y0, type="priority"),
        dict(id="exit_end", x=DIVERGE_X + RAMP_CURVE_M + RAMP_STRAIGHT_M, y=exit_y, type="priority"),
        dict(id="art_wb_start", x=ARTERIAL_END_X, y=wb_ref, type="priority"),
        dict(id="art_wb_end", x=DIVERGE_X, y=wb_ref, type="priority"),
    ]


def _shape(pts) -> str:
    return " ".join(f"{x:.2f},{y:.2f}" for x, y in pts)


def edges() -> list[dict]:
    ramp_y0 = ACCEL_LANE_Y - RAMP_OFFSET_M
    ramp = [(GORE_X - RAMP_CURVE_M - RAMP_STRAIGHT_M, ramp_y0)] + reverse_curve(
        GORE_X - RAMP_CURVE_M, ramp_y0, GORE_X, ACCEL_LANE_Y)
    exit_y = RIGHT_LANE_Y - RAMP_OFFSET_M
    exit_ = reverse_curve(DIVERGE_X, RIGHT_LANE_Y, DIVERGE_X + RAMP_CURVE_M, exit_y) + [
        (DIVERGE_X + RAMP_CURVE_M + RAMP_STRAIGHT_M, exit_y)]
    main = dict(priority=3, width=f"{LANE_W:.2f}", spreadType="right", disallow="pedestrian")
    return [
        dict(id="main_in", **{"from": "fwy_start"}, to="gore", numLanes=3, speed=FREEWAY_SPEED, **main),
        dict(id="main_merge", **{"from": "gore"}, to="merge_end", numLanes=4, speed=FREEWAY_SPEED, **main),
        dict(id="main_out", **{"from": "merge_end"}, to="diverge", numLanes=3, speed=FREEWAY_SPEED, **main),
        dict(id="art_eb", **{"from": "diverge"}, to="art_end", numLanes=2, speed=ARTERIAL_SPEED, **main),
        dict(id="art_wb", **{"from": "art_wb_start"}, to="art_wb_end", numLanes=2, speed=ARTERIAL_SPEED, **main),
        dict(id="ramp", **{"from": "ramp_start"}, to="gore", priority=1, numLanes=1, speed=RAMP_SPEED,
             width=f"{LANE_W:.2f}", spreadType="center", disallow="pedestrian", shape=_shape(ramp)),
        dict(id="exit", **{"from": "diverge"}, to="exit_end", priority=1, numLanes=1, speed=RAMP_SPEED,
             width=f"{LANE_W:.2f}", spreadType="center", disallow="pedestrian", shape=_shape(exit_)),
    ]


# (from edge, to edge, [(from lane, to lane)]): every connection of the net (no others are guessed)
CONNECTIONS = [
    ("main_in", "main_merge", [(0, 1), (1, 2), (2, 3)]),
    ("ramp", "main_merge", [(0, 0)]),
    ("main_merge", "main_out", [(1, 0), (2, 1), (3, 2)]),  # lane 0, the acceleration lane, ends
    ("main_out", "art_eb", [(1, 0), (2, 1)]),
    ("main_out", "exit", [(0, 0)]),
]


def _attrs(d: dict) -> str:
    return " ".join(f"{k}={quoteattr(f'{v:.2f}' if isinstance(v, float) else str(v))}" for k, v in d.items())


HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n<!-- generated by make_sources.py; edit that script, not this file -->\n'
XSD = 'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/{}"'


def write_all(out: Path = HERE) -> list[Path]:
    """Write freeway.nod.xml, freeway.edg.xml and freeway.con.xml into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    nod = [f"<nodes {XSD.format('nodes_file.xsd')}>"] + [f"    <node {_attrs(n)}/>" for n in nodes()] + ["</nodes>"]
    edg = [f"<edges {XSD.format('edges_file.xsd')}>"] + [f"    <edge {_attrs(e)}/>" for e in edges()] + ["</edges>"]
    con = [f"<connections {XSD.format('connections_file.xsd')}>"]
    for a, b, lanes in CONNECTIONS:
        con += [f'    <connection from="{a}" to="{b}" fromLane="{i}" toLane="{j}"/>' for i, j in lanes]
    con.append("</connections>")
    paths = []
    for name, lines in (("freeway.nod.xml", nod), ("freeway.edg.xml", edg), ("freeway.con.xml", con)):
        p = out / name
        p.write_text(HEADER + "\n".join(lines) + "\n")
        paths.append(p)
    return paths


GENERATED = ["freeway.nod.xml", "freeway.edg.xml", "freeway.con.xml"]

if __name__ == "__main__":
    for p in write_all():
        print("wrote", p)

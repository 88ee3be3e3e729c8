"""The shipped SUMO networks: geometry and topology requirements, metadata, rebuild, smoke run.

Static checks parse the committed nets with sumolib / ElementTree; the rebuild test runs
netconvert into a temp dir; the smoke tests run libsumo in-process (one simulation at a time).
"""
from __future__ import annotations

import types
import xml.etree.ElementTree as ET
from collections import Counter, defaultdict
from pathlib import Path

import pytest
import sumolib

from cosim.sumo import networks
from cosim.sumo.networks import NETWORKS_DIR, network_files

STRIP = NETWORKS_DIR / "strip"
BLVD_SPEED = 15.6  # [m/s] 35 mph
CROSS_SPEED = 13.9  # [m/s]


# ------------------------------------------------------------------------------------------
# fixtures and helpers
# ------------------------------------------------------------------------------------------
def _read(path: Path):
    return sumolib.net.readNet(str(path), withInternal=True, withPedestrianConnections=True)


@pytest.fixture(scope="module")
def strip():
    return network_files("strip")


@pytest.fixture(scope="module")
def net(strip):
    return _read(strip.net)


@pytest.fixture(scope="module")
def meta(strip):
    return strip.meta


@pytest.fixture(scope="module")
def xml(strip):
    return ET.parse(strip.net).getroot()


@pytest.fixture(scope="module")
def straight():
    return network_files("straight")


def _road_lanes(edge):
    return [ln for ln in edge.getLanes() if not ln.allows("pedestrian")]


def _blvd_edges(meta):
    return meta["boulevard"]["nb_edges"] + meta["boulevard"]["sb_edges"]


def _turn_edges(meta) -> set[str]:
    return {t["edge"] for t in meta.get("turnarounds", [])}


def _uses_turnaround(meta, route: str) -> bool:
    return bool(set(meta["routes"][route]) & _turn_edges(meta))


def _connected(net, a: str, b: str) -> bool:
    return net.getEdge(b) in net.getEdge(a).getOutgoing()


def _lane_chain(net, edges: list[str], lane_index: int):
    """Follow straight lane connections lane_index -> lane_index along ``edges``."""
    lane = net.getEdge(edges[0]).getLane(lane_index)
    chain = [lane.getID()]
    for nxt in edges[1:]:
        conns = [c for c in lane.getOutgoing() if c.getTo().getID() == nxt
                 and c.getToLane().getIndex() == lane_index]
        assert conns, f"{lane.getID()} has no connection to {nxt}_{lane_index}"
        assert conns[0].getDirection() == "s", f"{lane.getID()} -> {nxt}: not straight"
        lane = conns[0].getToLane()
        chain.append(lane.getID())
    return chain


def _tls_links(xml, tls_id):
    """linkIndex -> (kind, from edge, to edge, dir) for every signal of ``tls_id``;
    kind is 'vehicle' or 'crossing' (for crossings, to = the crossed edges)."""
    crossing_edges = {e.get("id"): e.get("crossingEdges", "").split()
                      for e in xml.iter("edge") if e.get("function") == "crossing"}
    links = {}
    for c in xml.iter("connection"):
        if c.get("tl") != tls_id:
            continue
        idx = int(c.get("linkIndex"))
        if c.get("to") in crossing_edges:
            links[idx] = ("crossing", c.get("to"), tuple(crossing_edges[c.get("to")]), "")
        else:
            links[idx] = ("vehicle", c.get("from"), c.get("to"), c.get("dir"))
    return links


def _programs(xml):
    return {t.get("id"): t for t in xml.iter("tlLogic")}


# ------------------------------------------------------------------------------------------
# cosim.sumo.networks
# ------------------------------------------------------------------------------------------
def test_networks_module_lists_and_finds_files(strip, straight):
    assert {"strip", "straight", "freeway"} <= set(networks.list_networks())
    assert networks.netconvert_binary().is_file()
    assert strip.net.name == "strip.net.xml" and strip.net.is_file()
    assert strip.additional is not None and strip.additional.name == "strip.add.xml"
    assert strip.additional_files == [strip.additional]
    assert straight.additional is None and straight.additional_files == []
    assert strip.meta["name"] == "strip" and straight.meta["name"] == "straight"
    with pytest.raises(FileNotFoundError):
        network_files("no_such_network")


def test_build_failure_raises_with_netconvert_stderr(tmp_path, monkeypatch):
    bad = tmp_path / "bad"
    bad.mkdir()
    (bad / "bad.netccfg").write_text(
        '<configuration><input><node-files value="missing.nod.xml"/></input>'
        '<output><output-file value="bad.net.xml"/></output></configuration>')
    monkeypatch.setattr(networks, "NETWORKS_DIR", tmp_path)
    assert networks.list_networks() == ["bad"]
    with pytest.raises(RuntimeError, match=r"(?s)netconvert failed building 'bad'.*Could not open nodes-file 'missing.nod.xml'"):
        networks.build("bad")


# ------------------------------------------------------------------------------------------
# strip and freeway: sources from their generators; rebuild
# ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["strip", "freeway"])
def test_sources_match_generator(name, tmp_path):
    """The committed plain-XML sources are what make_sources.py writes (no hand edits lost)."""
    folder = NETWORKS_DIR / name
    script = folder / "make_sources.py"
    mod = types.ModuleType(f"{name}_make_sources")  # exec'd, so no __pycache__ lands in networks/
    mod.__file__ = str(script)
    exec(compile(script.read_text(), str(script), "exec"), mod.__dict__)
    for p in mod.write_all(tmp_path):
        assert p.read_text() == (folder / p.name).read_text(), f"{p.name} differs from make_sources.py"


def _net_signature(root):
    edges = {}
    for e in root.iter("edge"):
        edges[e.get("id")] = (e.get("function", "normal"), e.get("from"), e.get("to"),
                              tuple((ln.get("id"), ln.get("allow"), ln.get("disallow"), ln.get("speed"),
                                     ln.get("width"), ln.get("length")) for ln in e.iter("lane")))
    junctions = {j.get("id"): (j.get("type"), j.get("x"), j.get("y")) for j in root.iter("junction")}
    tls = {t.get("id"): (t.get("offset"), tuple((p.get("duration"), p.get("state")) for p in t.iter("phase")))
           for t in root.iter("tlLogic")}
    conns = {(c.get("from"), c.get("to"), c.get("fromLane"), c.get("toLane"), c.get("via"), c.get("tl"),
              c.get("linkIndex"), c.get("dir")) for c in root.iter("connection")}
    return edges, junctions, tls, conns


@pytest.mark.parametrize("name", ["strip", "straight", "freeway"])
def test_rebuild_from_sources_matches_committed_net(name, tmp_path):
    out = networks.build(name, output=tmp_path / f"{name}.net.xml")
    assert out.is_file()
    new = _net_signature(ET.parse(out).getroot())
    old = _net_signature(ET.parse(network_files(name).net).getroot())
    for what, a, b in zip(("edges/lanes", "junctions", "traffic lights", "connections"), new, old):
        assert a == b, f"{name}: rebuilt {what} differ from the committed net; run `cosim networks build`"


# ------------------------------------------------------------------------------------------
# strip: boulevard
# ------------------------------------------------------------------------------------------
def test_corridor_length_and_direction(net, meta):
    for key, sign in (("nb_edges", 1), ("sb_edges", -1)):
        edges = [net.getEdge(e) for e in meta["boulevard"][key]]
        ys = [p[1] for e in edges for p in e.getShape()]
        assert max(ys) - min(ys) >= 2500.0
        start, end = edges[0].getShape()[0], edges[-1].getShape()[-1]
        assert sign * (end[1] - start[1]) >= 2500.0, f"{key} must run {'north' if sign > 0 else 'south'}"
        # along +/- y at x ~ 0 (the carriageways lie within 20 m of the axis)
        for e in edges:
            (x0, y0), (x1, y1) = e.getShape()[0], e.getShape()[-1]
            assert abs(x1 - x0) < 0.5 and sign * (y1 - y0) > 0 and abs(x0) < 20.0
        for a, b in zip(edges[:-1], edges[1:]):
            assert a.getToNode() is b.getFromNode()
    nb_len = sum(net.getEdge(e).getLength() for e in meta["boulevard"]["nb_edges"])
    assert nb_len >= 2400.0  # normal lanes only; the junctions add the rest


def test_boulevard_lanes_speed_and_sidewalks(net, meta):
    pockets = set(meta["boulevard"]["pocket_edges"])
    assert meta["boulevard"]["middle_lane_index"] == 2
    for eid in _blvd_edges(meta):
        e = net.getEdge(eid)
        road = _road_lanes(e)
        assert len(road) == (4 if eid in pockets else 3), eid
        assert [ln.getIndex() for ln in road] == list(range(1, len(road) + 1))
        side = e.getLane(0)
        assert side.allows("pedestrian") and not side.allows("passenger"), f"{eid}: lane 0 is the sidewalk"
        for ln in road:
            assert ln.getSpeed() == pytest.approx(BLVD_SPEED)
            assert 3.2 <= ln.getWidth() <= 3.5
            assert ln.allows("passenger") and not ln.allows("pedestrian")


def test_no_road_lane_allows_pedestrians(net):
    for e in net.getEdges(withInternal=False):
        for ln in e.getLanes():
            if ln.allows("passenger"):
                assert not ln.allows("pedestrian"), ln.getID()
                assert 3.2 <= ln.getWidth() <= 3.5, ln.getID()
            else:
                assert ln.allows("pedestrian"), f"{ln.getID()}: neither road nor sidewalk"


def test_median_separates_the_carriageways(net, meta):
    nb, sb = meta["boulevard"]["nb_edges"], meta["boulevard"]["sb_edges"]
    # no lane connection from one direction to the other anywhere (no U-turns, no gaps in the
    # median); the only way round is a turnaround bulb beyond a corridor end (test_turnarounds)
    for a in nb:
        assert not any(o.getID() in sb for o in net.getEdge(a).getOutgoing())
    for a in sb:
        assert not any(o.getID() in nb for o in net.getEdge(a).getOutgoing())

    def inner_border(eid, sign):  # |x| of the median-side edge of the leftmost road lane
        ln = _road_lanes(net.getEdge(eid))[-1]
        return min(sign * p[0] for p in ln.getShape()) - ln.getWidth() / 2

    for eid in nb:
        assert inner_border(eid, 1) >= -0.5  # a pocket may use part of the median
    for eid in sb:
        assert inner_border(eid, -1) >= -0.5
    # through lanes leave a raised median >= 5 m wide; pockets leave >= 2 m
    assert min(inner_border(e, 1) for e in nb if not e.endswith("_pocket")) + \
        min(inner_border(e, -1) for e in sb if not e.endswith("_pocket")) >= 5.0
    for e in nb:
        if e.endswith("_pocket"):
            assert inner_border(e, 1) + inner_border(sb[0], -1) >= 2.0


def test_left_turn_pockets(net, meta):
    for x in meta["intersections"]:
        for d in ("nb", "sb"):
            pocket = net.getEdge(f"{d}_{x['name']}_pocket")
            assert pocket.getToNode().getID() == x["junction"]
            assert 50.0 <= pocket.getLength() <= 80.0
            upstream = [e for e in pocket.getIncoming() if e.getFunction() == ""]
            assert len(upstream) == 1 and len(_road_lanes(upstream[0])) == 3
            # the pocket (lane 4, median side) branches off the leftmost through lane 3
            feeders = [c.getFromLane().getIndex() for c in upstream[0].getOutgoing()[pocket]
                       if c.getToLane().getIndex() == 4]
            assert feeders == [3]
            dirs = {c.getDirection() for c in pocket.getLane(4).getOutgoing()}
            assert dirs == {"l"}, f"{pocket.getID()}_4 must be left-only"
            through = {c.getDirection() for i in (2, 3) for c in pocket.getLane(i).getOutgoing()}
            assert through == {"s"}
            assert {c.getDirection() for c in pocket.getLane(1).getOutgoing()} == {"s", "r"}


def test_middle_lane_chain_of_ego_routes(net, meta):
    for ego in meta["ego_routes"]:
        edges = meta["routes"][ego["route"]]
        if _uses_turnaround(meta, ego["route"]):
            continue  # lane 3 -> turnaround lane 0 -> lane 3: test_loop_routes_build_without_lane_change
        chain = _lane_chain(net, edges, ego["start_lane_index"])
        assert chain == ego["lanes"]
        # the harness follows lane connections: exactly one straight successor on the route
        for lid, nxt in zip(chain[:-1], chain[1:]):
            succ = [c.getToLane().getID() for c in net.getLane(lid).getOutgoing()
                    if c.getTo().getID() == nxt.rsplit("_", 1)[0]]
            assert succ == [nxt]


# ------------------------------------------------------------------------------------------
# strip: turnarounds at the corridor ends
# ------------------------------------------------------------------------------------------
def _curvature_radii(shape, k: int = 3):
    """Radius [m] of the circle through shape points i, i + k, i + 2k (k > 1 smooths the 1 cm
    rounding of the net's coordinates)."""
    import math

    out = []
    for (ax, ay), (bx, by), (cx, cy) in zip(shape[:-2 * k], shape[k:-k], shape[2 * k:]):
        cross = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
        abc = math.dist((ax, ay), (bx, by)) * math.dist((bx, by), (cx, cy)) * math.dist((ax, ay), (cx, cy))
        out.append(math.inf if abs(cross) < 1e-9 else abc / (2.0 * abs(cross)))
    return out


def test_turnarounds(net, meta):
    nb, sb = meta["boulevard"]["nb_edges"], meta["boulevard"]["sb_edges"]
    turns = {t["name"]: t for t in meta["turnarounds"]}
    assert set(turns) == {"north", "south"}
    ends = {"north": (nb[-1], sb[0]), "south": (sb[-1], nb[0])}
    y_end = {"north": meta["coordinates"]["corridor_y"][1], "south": meta["coordinates"]["corridor_y"][0]}
    for name, t in turns.items():
        e_in, e_out = ends[name]
        assert (t["from_lane"], t["to_lane"]) == (f"{e_in}_3", f"{e_out}_3")
        edge = net.getEdge(t["edge"])
        # one road lane, no sidewalk, slow
        assert [ln.getID() for ln in edge.getLanes()] == [f"{t['edge']}_0"]
        lane = edge.getLane(0)
        assert lane.allows("passenger") and not lane.allows("pedestrian")
        assert lane.getSpeed() == pytest.approx(t["speed_limit_mps"]) and lane.getSpeed() <= 6.0
        assert 30.0 <= lane.getLength() <= 80.0
        # only the median-side through lane 3 leaves onto it, and it joins lane 3 of the other side
        into = [(c.getFromLane().getID(), c.getToLane().getID()) for cs in net.getEdge(e_in).getOutgoing().values()
                for c in cs]
        assert into == [(t["from_lane"], lane.getID())]
        out = [(c.getFromLane().getID(), c.getToLane().getID()) for cs in edge.getOutgoing().values() for c in cs]
        assert out == [(lane.getID(), t["to_lane"])]
        assert [e.getID() for e in edge.getIncoming() if e.getFunction() == ""] == [e_in]
        assert [e.getID() for e in net.getEdge(e_out).getIncoming() if e.getFunction() == ""] == [t["edge"]]
        # a U-turn of radius 8-10 m (plus gentler ease arcs), beyond the corridor end
        shape = lane.getShape()
        radii = _curvature_radii(shape)
        assert 8.0 <= min(radii) <= 10.0 and t["radius_m"] == pytest.approx(min(radii), abs=0.3)
        sign = 1.0 if name == "north" else -1.0
        assert all(sign * (y - y_end[name]) >= 0.0 for _, y in shape), "the bulb lies beyond the end"
        (x0, _), (x1, _) = shape[0], shape[-1]
        assert x0 * x1 < 0, "it joins the other carriageway"
        # it turns the car round: heading in +-y at both ends, opposite
        (_, ay), (_, by) = shape[0], shape[1]
        (_, cy), (_, dy) = shape[-2], shape[-1]
        assert sign * (by - ay) > 0 and sign * (dy - cy) < 0
    # background routes are unaffected: only the loop routes use a turnaround
    loops = {r for r in meta["routes"] if _uses_turnaround(meta, r)}
    assert loops == {"strip_loop", "strip_loop_sb"}
    for name, edges in meta["routes"].items():
        if name not in loops:
            assert edges[-1] in (nb[-1], sb[-1]) or not edges[-1].startswith(("nb_", "sb_")), name
    assert meta["routes"]["strip_loop"] == nb + [turns["north"]["edge"]] + sb
    assert meta["routes"]["strip_loop_sb"] == sb + [turns["south"]["edge"]] + nb


def test_loop_routes_build_without_lane_change(strip, meta):
    import numpy as np

    from cosim.sumo.mapping import RouteError, build_route, load_net_map

    net_map = load_net_map(str(strip.net))
    loops = [e for e in meta["ego_routes"] if _uses_turnaround(meta, e["route"])]
    assert {e["name"] for e in loops} == {"strip_loop", "strip_loop_sb"}
    for ego in loops:
        edges = meta["routes"][ego["route"]]
        assert ego["start_lane_index"] == 3
        route = build_route(net_map, edges, ego["start_lane_index"])
        normal = [lid for lid in route.lane_ids if not lid.startswith(":")]
        assert normal == ego["lanes"]
        # every lane of the chain is the one successor of the previous one on the route
        for a, b in zip(route.lane_ids[:-1], route.lane_ids[1:]):
            outs = net_map.net.getLane(a).getOutgoing()
            assert b in {c.getViaLaneID() for c in outs} | {c.getToLane().getID() for c in outs}, (a, b)
        # continuous centreline, the whole corridor and back: ~2 x 2600 m, ending where it began
        steps = np.linalg.norm(np.diff(route.centerline, axis=0), axis=1)
        assert steps.max() < 0.6
        assert 5200.0 <= route.s[-1] <= 5300.0
        assert abs(route.centerline[0][1] - route.centerline[-1][1]) < 1.0
        assert abs(route.centerline[0][0] + route.centerline[-1][0]) < 0.5  # mirrored lane 3
        assert route.speed_limit.min() == pytest.approx(5.6)
        # each lane's own limit: below 15.6 m/s only on the turnaround and its two junction lanes
        assert (route.speed_limit < BLVD_SPEED - 1e-6).sum() * 0.5 < 60.0  # [m] of 0.5 m vertex spacing
        # from the middle lane the turnaround cannot be reached without a lane change
        with pytest.raises(RouteError, match="does not connect"):
            build_route(net_map, edges, 2)


def test_strip_loop_libsumo_smoke(net, meta, strip, tmp_path):
    """SUMO drives each loop route on lane 3 without a lane change, among background traffic on
    the boulevard and across it, with pedestrians: it arrives, 0 teleports, 0 collisions."""
    import libsumo

    loops = {f"ego_{e['name']}": e for e in meta["ego_routes"] if _uses_turnaround(meta, e["route"])}
    bg = ["nb_through", "sb_through"] + [f"{x['name']}_{d}_through" for x in meta["intersections"]
                                         for d in ("eb", "wb")]
    rou = ['<routes>', '    <vType id="car" vClass="passenger"/>',
           '    <vType id="ego" vClass="passenger" sigma="0"/>']
    for name in bg + [e["route"] for e in loops.values()]:
        rou.append(f'    <route id="{name}" edges="{" ".join(meta["routes"][name])}"/>')
    for name in bg:
        rou.append(f'    <flow id="f_{name}" type="car" route="{name}" begin="0" end="300" period="15" '
                   f'departLane="best" departSpeed="max"/>')
    for name, (a, b) in meta["pedestrian_routes"].items():
        dep, arr = _walk_positions(net, a, b)
        rou.append(f'    <personFlow id="p_{name}" begin="0" end="300" period="30" departPos="{dep:.1f}">'
                   f'<walk edges="{a} {b}" arrivalPos="{arr:.1f}"/></personFlow>')
    for v, ego in loops.items():
        rou.append(f'    <vehicle id="{v}" type="ego" route="{ego["route"]}" depart="5" '
                   f'departLane="{ego["start_lane_index"]}" departSpeed="max"/>')
    rou.append("</routes>")
    path = tmp_path / "loop.rou.xml"
    path.write_text("\n".join(rou) + "\n")
    turn_edges = _turn_edges(meta)
    lanes, turn_speed, arrived = defaultdict(set), defaultdict(float), {}  # turn_speed: v / allowed
    collisions = 0
    libsumo.start(["sumo", "-n", str(strip.net), "-r", str(path), *SUMO_OPTS])
    try:
        while libsumo.simulation.getTime() < 900.0 and len(arrived) < len(loops):
            libsumo.simulationStep()
            for v in libsumo.simulation.getDepartedIDList():
                if v in loops:
                    libsumo.vehicle.setLaneChangeMode(v, 0)
            for v in libsumo.simulation.getArrivedIDList():
                if v in loops:
                    arrived[v] = libsumo.simulation.getTime()
            for v in set(loops) & set(libsumo.vehicle.getIDList()):
                lid = libsumo.vehicle.getLaneID(v)
                if not lid.startswith(":"):
                    lanes[v].add(lid)
                if libsumo.vehicle.getRoadID(v) in turn_edges:  # relative to its own limit
                    rel = libsumo.vehicle.getSpeed(v) / libsumo.vehicle.getAllowedSpeed(v)
                    turn_speed[v] = max(turn_speed[v], rel)
            collisions += len(libsumo.simulation.getCollisions())
            assert libsumo.simulation.getStartingTeleportNumber() == 0
    finally:
        libsumo.close()
    assert set(arrived) == set(loops), f"loop vehicles arrived: {arrived}"
    for v, ego in loops.items():
        assert lanes[v] == set(ego["lanes"]), f"{v} left its lane chain"
        assert 0.0 < turn_speed[v] <= 1.01, f"{v}: {turn_speed[v]:.2f} x its limit on the turnaround"
        assert arrived[v] - 5.0 < 700.0  # 5.3 km with 8 signals
    assert collisions == 0


# ------------------------------------------------------------------------------------------
# strip: intersections
# ------------------------------------------------------------------------------------------
def test_signalized_intersections(net, meta, xml):
    xs = meta["intersections"]
    assert len(xs) >= 4
    ys = [x["y"] for x in xs]
    assert ys == sorted(ys)
    for a, b in zip(ys[:-1], ys[1:]):
        assert 400.0 <= b - a <= 700.0
    tls_ids = {t.getID() for t in net.getTrafficLights()}
    crossings = defaultdict(list)
    for e in xml.iter("edge"):
        if e.get("function") == "crossing":
            crossings[e.get("id")[1:].rsplit("_c", 1)[0]].append(e.get("crossingEdges").split())
    walkingareas = Counter(e.get("id")[1:].rsplit("_w", 1)[0] for e in xml.iter("edge")
                           if e.get("function") == "walkingarea")
    for x in xs:
        node = net.getNode(x["junction"])
        assert node.getType() == "traffic_light" and x["tls"] in tls_ids
        assert node.getCoord()[1] == pytest.approx(x["y"]) and abs(node.getCoord()[0]) < 1.0
        assert node.getInternal(), "junction internal lanes must exist"
        crossed = {e for c in crossings[x["junction"]] for e in c}
        name = x["name"]
        nb_in, sb_in = f"nb_{name}_pocket", f"sb_{name}_pocket"
        # both legs of the boulevard (each carriageway, median refuge between) and both cross legs
        assert {nb_in, sb_in} <= crossed
        assert {f"{name}_west_in", f"{name}_west_out", f"{name}_east_in", f"{name}_east_out"} <= crossed
        assert len(crossings[x["junction"]]) >= 6 and walkingareas[x["junction"]] >= 6
        # cross streets: 2 lanes each way, 13.9 m/s, 200-300 m each side
        for side in ("west", "east"):
            for io in ("in", "out"):
                e = net.getEdge(f"{name}_{side}_{io}")
                assert len(_road_lanes(e)) == 2 and e.getLane(0).allows("pedestrian")
                assert all(ln.getSpeed() == pytest.approx(CROSS_SPEED) for ln in _road_lanes(e))
                far = max(abs(p[0]) for p in e.getShape())
                assert 200.0 <= far <= 300.0
        # turns: right and left from the boulevard and from the cross streets
        def dirs(eid):
            return {c.getDirection() for cs in net.getEdge(eid).getOutgoing().values() for c in cs}
        for eid in (nb_in, sb_in, f"{name}_west_in", f"{name}_east_in"):
            assert {"r", "s", "l"} <= dirs(eid), eid


def test_traffic_light_programs(meta, xml):
    progs = _programs(xml)
    for x in meta["intersections"]:
        prog = progs[x["tls"]]
        phases = [(float(p.get("duration")), p.get("state")) for p in prog.iter("phase")]
        cycle = sum(d for d, _ in phases)
        assert 90.0 <= cycle <= 120.0 and cycle == meta["tls_cycle_s"]
        links = _tls_links(xml, x["tls"])
        assert sorted(links) == list(range(len(phases[0][1])))
        blvd = set(_blvd_edges(meta))
        groups = defaultdict(set)
        for i, (kind, a, b, d) in links.items():
            if kind == "crossing":
                groups["walk_blvd" if set(b) & blvd else "walk_cross"].add(i)
            else:
                groups[("blvd_" if a in blvd else "cross_") + d].add(i)
        assert set(groups) == {"blvd_s", "blvd_r", "blvd_l", "cross_s", "cross_r", "cross_l",
                               "walk_blvd", "walk_cross"}

        def green(state, group, strong=False):
            ok = "G" if strong else "Gg"
            return any(state[i] in ok for i in groups[group])

        for _, st in phases:
            # conflicting through movements and pedestrians never share a green
            assert not (green(st, "blvd_s") and green(st, "cross_s"))
            assert not (green(st, "walk_blvd") and (green(st, "blvd_s") or green(st, "blvd_l")))
            assert not (green(st, "walk_cross") and green(st, "cross_s"))
            assert not (green(st, "blvd_l", strong=True) and green(st, "blvd_s"))
        for i in links:
            assert any(st[i] in "Gg" for _, st in phases), f"{x['tls']} link {i} is never green"
        # a protected left phase for the pockets, and time enough to walk across the boulevard
        assert any(green(st, "blvd_l", strong=True) for _, st in phases)
        walk = sum(d for d, st in phases if green(st, "walk_blvd", strong=True))
        assert walk >= 20.0


# ------------------------------------------------------------------------------------------
# strip: hotels, bays, mid-block crosswalk
# ------------------------------------------------------------------------------------------
def test_parking_bays(net, meta, strip):
    add = ET.parse(strip.additional).getroot()
    areas = {p.get("id"): p for p in add.iter("parkingArea")}
    bays = {b["id"]: b for b in meta["bays"]}
    assert set(areas) == set(bays)
    blvd = set(_blvd_edges(meta))
    on_blvd = 0
    for bid, pa in areas.items():
        b = bays[bid]
        lane = net.getLane(pa.get("lane"))
        assert lane.getEdge().getID() == b["edge"] and lane.getIndex() == b["lane"]
        assert lane == _road_lanes(lane.getEdge())[0], f"{bid} must be on the rightmost road lane"
        a, z = float(pa.get("startPos")), float(pa.get("endPos"))
        assert (a, z) == (b["start_pos"], b["end_pos"])
        assert 40.0 <= z - a <= 60.0 and 0.0 <= a and z <= lane.getLength()
        assert int(pa.get("roadsideCapacity")) >= 4 and pa.get("onRoad") == "false"
        on_blvd += b["edge"] in blvd
    assert on_blvd >= 2
    sides = {net.getEdge(b["edge"]).getShape()[0][0] > 0 for b in meta["bays"] if b["edge"] in blvd}
    assert sides == {True, False}, "one hotel frontage per side of the boulevard"
    assert set(meta["hotel_routes"].values()) == set(areas)
    for route, bay in meta["hotel_routes"].items():
        assert bays[bay]["edge"] in meta["routes"][route]


def test_hotel_driveways(net):
    for h in ("hotelE", "hotelW"):
        for node in (f"{h}_in", f"{h}_out"):
            assert net.getNode(node).getType() == "priority"
        assert _connected(net, net.getNode(f"{h}_in").getIncoming()[0].getID(), f"{h}_entry")
        assert _connected(net, f"{h}_entry", f"{h}_porte") and _connected(net, f"{h}_porte", f"{h}_exit")
        out = [e.getID() for e in net.getEdge(f"{h}_exit").getOutgoing() if e.getFunction() == ""]
        assert len(out) == 1 and out[0].startswith(("nb_", "sb_"))


def test_midblock_crosswalk(net, xml):
    node = net.getNode("midblock")
    assert node.getType() == "priority"
    cross = [e for e in xml.iter("edge") if e.get("function") == "crossing"
             and e.get("id").startswith(":midblock_c")]
    crossed = {c.get("crossingEdges") for c in cross}
    assert crossed == {"nb_harmon_mid", "sb_mid_harmon"}
    # pedestrians have priority at the unsignalized crossing: vehicle links yield ('m' / minor)
    states = {c.get("state") for c in xml.iter("connection")
              if c.get("via", "").startswith(":midblock_") and c.get("to") in ("nb_mid_flamingo", "sb_mid_harmon")}
    assert states and states <= {"m"}


# ------------------------------------------------------------------------------------------
# strip: metadata routes
# ------------------------------------------------------------------------------------------
def test_routes_are_connected(net, meta):
    routes = meta["routes"]
    assert {"nb_through", "sb_through"} <= set(routes)
    for x in meta["intersections"]:
        n = x["name"]
        assert {f"nb_right_{n}", f"nb_left_{n}", f"sb_right_{n}", f"sb_left_{n}", f"{n}_eb_through",
                f"{n}_wb_through", f"{n}_eb_left", f"{n}_eb_right", f"{n}_wb_left", f"{n}_wb_right"} <= set(routes)
    assert routes["nb_through"] == meta["boulevard"]["nb_edges"]
    assert routes["sb_through"] == meta["boulevard"]["sb_edges"]
    for name, edges in routes.items():
        for a, b in zip(edges[:-1], edges[1:]):
            assert _connected(net, a, b), f"route {name}: {a} -> {b} not connected"


def test_pedestrian_routes_cross_the_boulevard(net, meta, xml):
    blvd = set(_blvd_edges(meta))
    crossing_edges = {e.get("id"): set(e.get("crossingEdges").split())
                      for e in xml.iter("edge") if e.get("function") == "crossing"}
    for name, (a, b) in {**meta["pedestrian_routes"], **meta["sidewalk_routes"]}.items():
        ea, eb = net.getEdge(a), net.getEdge(b)
        assert ea.getLane(0).allows("pedestrian") and eb.getLane(0).allows("pedestrian")
        shared = {ea.getFromNode(), ea.getToNode()} & {eb.getFromNode(), eb.getToNode()}
        assert len(shared) == 1, name
        node = shared.pop().getID()
        here = [c for cid, c in crossing_edges.items() if cid.startswith(f":{node}_c")]
        if name in meta["pedestrian_routes"]:
            # one side to the other: x changes sign, and the node has crossings over the boulevard
            assert ea.getShape()[0][0] * eb.getShape()[0][0] < 0, name
            assert any(c & blvd for c in here), name


# ------------------------------------------------------------------------------------------
# libsumo smoke runs
# ------------------------------------------------------------------------------------------
SUMO_OPTS = ["--collision.action", "warn", "--time-to-teleport", "-1", "--step-length", "0.1",
             "--seed", "1", "--no-step-log", "--no-warnings"]


def _walk_positions(net, a, b):
    """departPos on a / arrivalPos on b [m], a few metres from the node the two edges share."""
    ea, eb = net.getEdge(a), net.getEdge(b)
    node = ({ea.getFromNode(), ea.getToNode()} & {eb.getFromNode(), eb.getToNode()}).pop()
    dep = ea.getLength() - 5.0 if ea.getToNode() is node else 5.0
    arr = eb.getLength() - 5.0 if eb.getToNode() is node else 5.0
    return dep, arr


def _strip_routes_xml(net, meta) -> str:
    rou = ['<routes>', '    <vType id="car" vClass="passenger"/>',
           '    <vType id="ego" vClass="passenger" sigma="0"/>']
    for name, edges in meta["routes"].items():
        rou.append(f'    <route id="{name}" edges="{" ".join(edges)}"/>')
    # the loop routes (whole corridor and back, ~450 s) have their own smoke test
    # everything departs in [0, 40] s, sorted by departure time
    for name, (a, b) in meta["pedestrian_routes"].items():
        dep, arr = _walk_positions(net, a, b)
        rou.append(f'    <personFlow id="p_{name}" begin="0" end="40" period="20" departPos="{dep:.1f}">'
                   f'<walk edges="{a} {b}" arrivalPos="{arr:.1f}"/></personFlow>')
    for name in meta["routes"]:
        if name not in meta["hotel_routes"] and not _uses_turnaround(meta, name):
            rou.append(f'    <flow id="f_{name}" type="car" route="{name}" begin="0" end="40" period="20" '
                       f'departLane="best" departSpeed="max"/>')
    for ego in meta["ego_routes"]:
        if _uses_turnaround(meta, ego["route"]):
            continue
        rou.append(f'    <vehicle id="ego_{ego["name"]}" type="ego" route="{ego["route"]}" depart="2" '
                   f'departLane="{ego["start_lane_index"]}" departSpeed="max"/>')
    for name, bay in meta["hotel_routes"].items():
        rou.append(f'    <vehicle id="bay_{name}" type="car" route="{name}" depart="5" departLane="best">'
                   f'<stop parkingArea="{bay}" duration="20"/></vehicle>')
    rou.append("</routes>")
    return "\n".join(rou) + "\n"


def test_strip_libsumo_smoke(net, meta, strip, tmp_path):
    import libsumo

    rou = tmp_path / "smoke.rou.xml"
    rou.write_text(_strip_routes_xml(net, meta))
    flows = {f"f_{n}" for n in meta["routes"] if n not in meta["hotel_routes"] and not _uses_turnaround(meta, n)}
    bays = {f"bay_{n}" for n in meta["hotel_routes"]}
    egos = {f"ego_{e['name']}": e for e in meta["ego_routes"] if not _uses_turnaround(meta, e["route"])}
    peds = {f"p_{n}" for n in meta["pedestrian_routes"]}
    arrived, parked, unparked, ped_arrived = Counter(), set(), set(), Counter()
    ped_crossings = defaultdict(set)
    ego_lanes = defaultdict(set)
    collisions = 0
    libsumo.start(["sumo", "-n", str(strip.net), "-a", str(strip.additional), "-r", str(rou), *SUMO_OPTS])
    try:
        while libsumo.simulation.getTime() < 600.0:
            libsumo.simulationStep()
            for v in libsumo.simulation.getDepartedIDList():
                if v in egos:  # no lane changes: the middle lane must carry it through
                    libsumo.vehicle.setLaneChangeMode(v, 0)
            for v in libsumo.simulation.getArrivedIDList():
                arrived[v.rsplit(".", 1)[0]] += 1
            parked |= set(libsumo.simulation.getParkingStartingVehiclesIDList())
            unparked |= set(libsumo.simulation.getParkingEndingVehiclesIDList())
            for p in libsumo.simulation.getArrivedPersonIDList():
                ped_arrived[p.rsplit(".", 1)[0]] += 1
            for p in libsumo.person.getIDList():
                road = libsumo.person.getRoadID(p)
                if "_c" in road and road.startswith(":"):
                    ped_crossings[p.rsplit(".", 1)[0]].add(road)
            for v in egos:
                if v in libsumo.vehicle.getIDList():
                    lid = libsumo.vehicle.getLaneID(v)
                    if not lid.startswith(":"):
                        ego_lanes[v].add(lid)
            collisions += len(libsumo.simulation.getCollisions())
            assert libsumo.simulation.getStartingTeleportNumber() == 0
            done = (all(arrived[f] >= 2 for f in flows) and all(arrived[b] for b in bays | set(egos))
                    and all(ped_arrived[p] >= 2 for p in peds))
            if done and libsumo.simulation.getTime() >= 200.0:
                break
        t_end = libsumo.simulation.getTime()
    finally:
        libsumo.close()
    assert not [f for f in flows if arrived[f] < 2], f"flows without 2 arrivals by t={t_end}"
    assert parked == bays and unparked == bays, "every bay vehicle parks and leaves"
    assert all(arrived[b] == 1 for b in bays)
    for v, ego in egos.items():
        assert arrived[v] == 1
        assert ego_lanes[v] == set(ego["lanes"]), f"{v} left its lane chain"
    assert not [p for p in peds if ped_arrived[p] < 2]
    xc = {e.get("id"): set(e.get("crossingEdges").split())
          for e in ET.parse(strip.net).getroot().iter("edge") if e.get("function") == "crossing"}
    blvd = set(_blvd_edges(meta))
    for p in peds:  # both carriageways crossed
        crossed = set().union(*(xc[c] for c in ped_crossings[p]))
        assert crossed & set(meta["boulevard"]["nb_edges"]) and crossed & set(meta["boulevard"]["sb_edges"]), p
        assert crossed <= blvd
    assert collisions == 0


# ------------------------------------------------------------------------------------------
# straight
# ------------------------------------------------------------------------------------------
def test_straight_network(straight):
    net = _read(straight.net)
    meta = straight.meta
    edges = [net.getEdge(e) for e in meta["routes"]["main"]]
    assert sum(e.getLength() for e in edges) == pytest.approx(1000.0, abs=0.5)
    assert {n.getType() for n in net.getNodes()} <= {"priority", "dead_end"}
    assert len(net.getNodes()) == 3
    for e in edges:
        assert e.getLaneNumber() == 3
        (x0, y0), (x1, y1) = e.getShape()[0], e.getShape()[-1]
        assert y0 == pytest.approx(0.0) and y1 == pytest.approx(0.0) and x1 > x0
        for ln in e.getLanes():
            assert ln.getSpeed() == pytest.approx(BLVD_SPEED) and 3.2 <= ln.getWidth() <= 3.5
            assert not ln.allows("pedestrian")
    assert edges[0].getShape()[0] == pytest.approx((0.0, 0.0))
    assert _connected(net, "road_0", "road_1")
    ego = meta["ego_routes"][0]
    assert _lane_chain(net, meta["routes"][ego["route"]], ego["start_lane_index"]) == ego["lanes"]
    mid = net.getLane(ego["lanes"][0]).getShape()
    assert all(abs(p[1]) < 1e-6 for p in mid), "middle lane runs along y = 0"


def test_straight_libsumo_smoke(straight, tmp_path):
    import libsumo

    rou = tmp_path / "straight.rou.xml"
    edges = " ".join(straight.meta["routes"]["main"])
    rou.write_text(f'<routes><route id="main" edges="{edges}"/>'
                   '<flow id="f" route="main" begin="0" end="30" period="3" departLane="random" departSpeed="max"/>'
                   '</routes>')
    libsumo.start(["sumo", "-n", str(straight.net), "-r", str(rou), *SUMO_OPTS])
    try:
        n_arrived = 0
        while libsumo.simulation.getTime() < 120.0:
            libsumo.simulationStep()
            n_arrived += libsumo.simulation.getArrivedNumber()
            assert libsumo.simulation.getStartingTeleportNumber() == 0
    finally:
        libsumo.close()
    assert n_arrived == 10

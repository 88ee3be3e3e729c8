"""Writes the plain-XML sources of the Strip network (nodes, edges, types, connections).

netconvert reads the committed ``strip.*.xml`` files (see strip.netccfg); this script writes
them (and strip.add.xml, network.yaml) so that geometry, ids and metadata stay consistent.
Edit the script, not the XML, then:

    /work/venv/bin/python networks/strip/make_sources.py      # rewrites the sources
    cosim networks build   (or: netconvert -c networks/strip/strip.netccfg)

Coordinates [m]: x east, y north; the corridor (Las Vegas Blvd) runs south -> north along
x ~ 0 from y = 0 to y = CORRIDOR_END. Each carriageway is its own set of one-way edges whose
shapes are offset from x = 0 by half the median (``MEDIAN_HALF``); lanes are spread to the
right of that reference line (``spreadType="right"``), so the northbound lanes lie east of
the median and the southbound lanes west of it.
"""
from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

HERE = Path(__file__).resolve().parent

LANE_W = 3.2  # [m] every road lane
SIDEWALK_W = 3.0  # [m] boulevard sidewalks (cross streets: 2.0)
MEDIAN_HALF = 3.0  # [m] reference line of each carriageway from x = 0 (median 6 m)
CORRIDOR_END = 2600.0  # [m] northern end of the corridor
POCKET_LEN = 80.0  # [m] left-turn pocket, node to node (lane ~66 m + 8 m taper in the junction)
CROSS_HALF = 250.0  # [m] cross streets reach x = +-CROSS_HALF
CARRIAGEWAY_C = MEDIAN_HALF + 1.5 * LANE_W  # [m] |x| of the carriageway centre (one-way nodes)

# name -> y of the signalized intersection (south -> north)
INTERSECTIONS = {"tropicana": 450.0, "harmon": 1000.0, "flamingo": 1600.0, "sands": 2150.0}

# Mid-block features (y)
HOTEL_E = {"in": 620.0, "out": 780.0, "depth": 50.0}  # east side, northbound frontage
HOTEL_W = {"in": 1430.0, "out": 1270.0, "depth": 50.0}  # west side, southbound frontage
MIDBLOCK_Y = 1200.0  # unsignalized mid-block crosswalk south of hotel W

# Turnarounds at the corridor ends: one-lane "bulb" edges beyond the end of the boulevard from the
# leftmost (median-side) through lane 3 of one carriageway into lane 3 of the other, so that one
# ego route can drive the whole corridor and back. The lane-3 centres are only 2 * LANE3_X =
# 9.2 m apart, less than a 9 m radius U-turn needs, so each bulb swings out first: a right arc
# (TURN_R_EASE) leaves lane 3, a left loop (TURN_R) around a centre on the axis turns the car
# round, and a mirrored right arc joins the other lane 3. Drivable at TURN_SPEED (lateral
# acceleration v^2 / TURN_R = 3.5 m/s^2 on the loop, 2.6 m/s^2 on the ease arcs).
LANE3_X = MEDIAN_HALF + 0.5 * LANE_W  # [m] |x| of the lane-3 centreline (4.6)
TURN_R = 9.0  # [m] radius of the loop
TURN_R_EASE = 12.0  # [m] radius of the entry / exit arcs
TURN_SPEED = 5.6  # [m/s] 20 km/h, like the driveways
# end -> (edge id, from node, to node, incoming boulevard edge, outgoing boulevard edge)
TURNAROUNDS = {
    "north": ("uturn_north", "nb_end", "sb_start", "nb_north", "sb_north"),
    "south": ("uturn_south", "sb_end", "nb_start", "sb_south", "nb_south"),
}
TURN_LANE = 3  # boulevard lane index the turnarounds leave from and join


TURN_JUNCTION_DEPTH = 4.0  # [m] the junction where a turnaround leaves / joins lies beyond the end


def end_junction_shape(node: str) -> str:
    """Explicit shape of a corridor-end junction: a trapezoid beyond the end line, from the
    full carriageway width at the end of the boulevard edge to the turnaround lane. With it the
    boulevard lanes keep ending (or starting) exactly at y = 0 / CORRIDOR_END (netconvert's
    guessed shape would cut them back by about 4 m)."""
    sx = 1.0 if node in ("nb_end", "nb_start") else -1.0  # east (NB) or west (SB) carriageway
    y0, sy = (CORRIDOR_END, 1.0) if node in ("nb_end", "sb_start") else (0.0, -1.0)
    outer = MEDIAN_HALF + 3 * LANE_W + SIDEWALK_W
    d = TURN_JUNCTION_DEPTH
    pts = [(MEDIAN_HALF, 0.0), (outer, 0.0), (LANE3_X + LANE_W, d), (MEDIAN_HALF + 0.5, d)]
    return " ".join(f"{sx * x:.2f},{y0 + sy * y:.2f}" for x, y in pts)


def turnaround_shape(end: str, step_deg: float = 7.5) -> list[tuple[float, float]]:
    """Centreline of a turnaround bulb (spreadType center): starts on the lane-3 centre of the
    incoming carriageway at the corridor end, ends on the lane-3 centre of the other one."""
    import math

    a, r, R = LANE3_X, TURN_R_EASE, TURN_R
    # local frame: enter at (a, 0) heading +v, leave at (-a, 0) heading -v, bulb toward +v
    h = math.sqrt((r + R) ** 2 - (a + r) ** 2)  # loop centre (0, h); ease centres (+-(a + r), 0)
    phi = math.atan2(h, a + r)  # angle turned on each ease arc
    pts = []

    def arc(cx, cy, rad, t0, t1):
        n = max(2, int(math.ceil(abs(math.degrees(t1 - t0)) / step_deg)) + 1)
        for i in range(n):
            t = t0 + (t1 - t0) * i / (n - 1)
            p = (cx + rad * math.cos(t), cy + rad * math.sin(t))
            if not pts or math.dist(pts[-1], p) > 1e-6:
                pts.append(p)

    arc(a + r, 0.0, r, math.pi, math.pi - phi)  # ease right (clockwise)
    arc(0.0, h, R, -phi, math.pi + phi)  # loop left (counter-clockwise)
    arc(-(a + r), 0.0, r, phi, 0.0)  # ease right onto the other carriageway
    if end == "north":
        return [(u, CORRIDOR_END + v) for u, v in pts]
    return [(-u, -v) for u, v in pts]  # rotated by 180 degrees about the south end


CORNER_RADIUS_M = 10.0  # [m] kerb radius at the signalized intersections (netconvert's default is 4)


def nodes():
    n = []  # (id, x, y, type)
    for name, y in INTERSECTIONS.items():
        n.append((name, 0.0, y, "traffic_light"))
        n.append((f"{name}_nbp", CARRIAGEWAY_C, y - POCKET_LEN, "priority"))
        n.append((f"{name}_sbp", -CARRIAGEWAY_C, y + POCKET_LEN, "priority"))
        n.append((f"{name}_west", -CROSS_HALF, y, "dead_end"))
        n.append((f"{name}_east", CROSS_HALF, y, "dead_end"))
    # corridor ends: priority nodes, where a turnaround leaves / joins the boulevard
    n.append(("nb_start", CARRIAGEWAY_C, 0.0, "priority"))
    n.append(("nb_end", CARRIAGEWAY_C, CORRIDOR_END, "priority"))
    n.append(("sb_start", -CARRIAGEWAY_C, CORRIDOR_END, "priority"))
    n.append(("sb_end", -CARRIAGEWAY_C, 0.0, "priority"))
    d = HOTEL_E["depth"]
    n.append(("hotelE_in", CARRIAGEWAY_C, HOTEL_E["in"], "priority"))
    n.append(("hotelE_out", CARRIAGEWAY_C, HOTEL_E["out"], "priority"))
    n.append(("hotelE_a", d, HOTEL_E["in"] + 15.0, "priority"))
    n.append(("hotelE_b", d, HOTEL_E["out"] - 15.0, "priority"))
    d = HOTEL_W["depth"]
    n.append(("hotelW_in", -CARRIAGEWAY_C, HOTEL_W["in"], "priority"))
    n.append(("hotelW_out", -CARRIAGEWAY_C, HOTEL_W["out"], "priority"))
    n.append(("hotelW_a", -d, HOTEL_W["in"] - 15.0, "priority"))
    n.append(("hotelW_b", -d, HOTEL_W["out"] + 15.0, "priority"))
    n.append(("midblock", 0.0, MIDBLOCK_Y, "priority"))
    return n


def boulevard_chain(direction):
    """Ordered (edge id, from node, to node, y_from, y_to, is_pocket) of one carriageway."""
    names = list(INTERSECTIONS)
    ys = INTERSECTIONS
    if direction == "nb":
        stops = [("nb_start", 0.0)]
        for i, name in enumerate(names):
            prev = names[i - 1] if i else None
            # mid-block nodes between prev and this intersection
            if prev == "tropicana":
                stops += [("hotelE_in", HOTEL_E["in"]), ("hotelE_out", HOTEL_E["out"])]
            if prev == "harmon":
                stops += [("midblock", MIDBLOCK_Y)]
            stops += [(f"{name}_nbp", ys[name] - POCKET_LEN), (name, ys[name])]
        stops.append(("nb_end", CORRIDOR_END))
    else:
        stops = [("sb_start", CORRIDOR_END)]
        for i, name in enumerate(reversed(names)):
            prev = list(reversed(names))[i - 1] if i else None
            if prev == "flamingo":
                stops += [("hotelW_in", HOTEL_W["in"]), ("hotelW_out", HOTEL_W["out"]),
                          ("midblock", MIDBLOCK_Y)]
            stops += [(f"{name}_sbp", ys[name] + POCKET_LEN), (name, ys[name])]
        stops.append(("sb_end", 0.0))
    ends = {"nb_start": "south", "sb_end": "south", "nb_end": "north", "sb_start": "north"}
    label = {**ends, "hotelE_in": "hotelE", "hotelE_out": "hotelE", "hotelW_in": "hotelW",
             "hotelW_out": "hotelW", "midblock": "mid"}
    label.update({n: n for n in names})
    label.update({f"{n}_{d}p": n for n in names for d in ("nb", "sb")})  # pocket-start nodes
    chain = []
    for (a, ya), (b, yb) in zip(stops[:-1], stops[1:]):
        pocket = b in INTERSECTIONS
        if pocket:  # e.g. nb_harmon_pocket
            eid = f"{direction}_{b}_pocket"
        elif label[a] == label[b]:  # hotel frontage with the curbside bay, e.g. nb_hotelE
            eid = f"{direction}_{label[a]}"
        elif a in ends or b in ends:  # nb_south, nb_north, sb_north, sb_south
            eid = f"{direction}_{label[a] if a in ends else label[b]}"
        else:  # block between two features, e.g. nb_tropicana_hotelE, sb_mid_harmon
            eid = f"{direction}_{label[a]}_{label[b]}"
        chain.append((eid, a, b, ya, yb, pocket))
    return chain


def edges():
    e = []  # (id, from, to, type, extra attrs dict)
    for direction, sign in (("nb", 1.0), ("sb", -1.0)):
        for eid, a, b, ya, yb, pocket in boulevard_chain(direction):
            xref = sign * (MEDIAN_HALF - (LANE_W if pocket else 0.0))
            attrs = {"shape": f"{xref:.2f},{ya:.2f} {xref:.2f},{yb:.2f}", "spreadType": "right"}
            if pocket:
                attrs["numLanes"] = "4"
            e.append((eid, a, b, "boulevard", attrs))
    for name in INTERSECTIONS:
        e.append((f"{name}_west_in", f"{name}_west", name, "cross", {}))
        e.append((f"{name}_west_out", name, f"{name}_west", "cross", {}))
        e.append((f"{name}_east_in", f"{name}_east", name, "cross", {}))
        e.append((f"{name}_east_out", name, f"{name}_east", "cross", {}))
    for end, (eid, a, b, _, _) in TURNAROUNDS.items():
        shape = " ".join(f"{x:.2f},{y:.2f}" for x, y in turnaround_shape(end))
        e.append((eid, a, b, "turnaround", {"shape": shape, "spreadType": "center"}))
    for h in ("hotelE", "hotelW"):
        e.append((f"{h}_entry", f"{h}_in", f"{h}_a", "driveway", {}))
        e.append((f"{h}_porte", f"{h}_a", f"{h}_b", "driveway", {}))
        e.append((f"{h}_exit", f"{h}_b", f"{h}_out", "driveway", {}))
    return e


def _attrs(d):
    return " ".join(f"{k}={quoteattr(str(v))}" for k, v in d.items())


HEADER = '<?xml version="1.0" encoding="UTF-8"?>\n<!-- generated by make_sources.py; edit that script, not this file -->'


def write(out: Path = HERE):
    """The netconvert inputs: nodes, edges, connections, traffic-light programs."""
    lines = [HEADER, '<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">']
    ends = {n for _, a, b, _, _ in TURNAROUNDS.values() for n in (a, b)}
    for nid, x, y, t in nodes():
        extra = {"shape": end_junction_shape(nid)} if nid in ends else {}
        if t == "traffic_light":  # round the kerbs: a turning car's swept path clears the corner walking areas
            extra["radius"] = f"{CORNER_RADIUS_M:.1f}"
        lines.append(f'    <node {_attrs({"id": nid, "x": f"{x:.2f}", "y": f"{y:.2f}", "type": t, **extra})}/>')
    lines.append("</nodes>\n")
    (out / "strip.nod.xml").write_text("\n".join(lines))

    lines = [HEADER, '<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">']
    for eid, a, b, t, extra in edges():
        lines.append(f'    <edge {_attrs({"id": eid, "from": a, "to": b, "type": t, **extra})}/>')
    lines.append("</edges>\n")
    (out / "strip.edg.xml").write_text("\n".join(lines))
    write_connections(out)
    write_tls(out)


# --- traffic lights -------------------------------------------------------------------------
# Link indices netconvert assigns at each of the four (identical) intersections: incoming
# edges clockwise from the north approach, lanes right -> left, then the six crossings.
#   SB approach  0 right, 1-3 through, 4 left (pocket)     NB approach 9 right, 10-12 through, 13 left
#   east street  5 right, 6-7 through, 8 left              west street 14 right, 15-16 through, 17 left
#   crossings 18 c0 (SB lanes, north leg), 19 c1 (NB lanes, north leg), 20 c2 (east street),
#             21 c3 (NB lanes, south leg), 22 c4 (SB lanes, south leg), 23 c5 (west street)
# tests/test_networks.py re-derives these groups from the built net and checks the program.
N_LINKS = 24
GROUPS = {
    "blvd_right": [0, 9], "blvd_through": [1, 2, 3, 10, 11, 12], "blvd_left": [4, 13],
    "cross_right": [5, 14], "cross_through": [6, 7, 15, 16], "cross_left": [8, 17],
    "walk_cross_street": [20, 23], "walk_blvd": [18, 19, 21, 22],
}
# (duration [s], {group: state}); groups not named are red. Cycle 100 s.
PHASES = [
    (40, {"blvd_through": "G", "blvd_right": "g", "blvd_left": "g", "walk_cross_street": "G"}),
    (5, {"blvd_through": "G", "blvd_right": "g", "blvd_left": "g"}),  # pedestrian clearance
    (3, {"blvd_through": "y", "blvd_right": "y", "blvd_left": "g"}),
    (10, {"blvd_left": "G"}),  # protected (lagging) left from the pockets
    (3, {"blvd_left": "y"}),
    (2, {}),  # all red
    (27, {"cross_through": "G", "cross_right": "g", "cross_left": "g", "walk_blvd": "G"}),
    (5, {"cross_through": "G", "cross_right": "g", "cross_left": "g"}),  # pedestrian clearance
    (3, {"cross_through": "y", "cross_right": "y", "cross_left": "y"}),
    (2, {}),  # all red
]
CYCLE = sum(d for d, _ in PHASES)
SPEED_BLVD = 15.6  # [m/s]


def tls_offsets():
    """Northbound progression: each signal's boulevard green starts when a platoon leaving the
    previous one at the speed limit arrives (SUMO: program time = (t + offset) mod cycle is
    shifted so that phase 0 starts at t = offset)."""
    names = list(INTERSECTIONS)
    y0 = INTERSECTIONS[names[0]]
    return {n: int(round((INTERSECTIONS[n] - y0) / SPEED_BLVD)) % CYCLE for n in names}


def phase_state(states):
    s = ["r"] * N_LINKS
    for group, c in states.items():
        for i in GROUPS[group]:
            s[i] = c
    return "".join(s)


def write_tls(out: Path = HERE):
    lines = [HEADER, '<tlLogics xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/tllogic_file.xsd">']
    for name, off in tls_offsets().items():
        lines.append(f'    <tlLogic id="{name}" programID="0" type="static" offset="{off}">')
        for dur, states in PHASES:
            lines.append(f'        <phase duration="{dur}" state="{phase_state(states)}"/>')
        lines.append("    </tlLogic>")
    lines.append("</tlLogics>\n")
    (out / "strip.tll.xml").write_text("\n".join(lines))


def write_connections(out: Path = HERE):
    """Netconvert's guessed lane-to-lane connections are what we want (right turn + through on
    the curb lane, straight lane i -> lane i, left turns only from the pocket); here only the
    mid-block crosswalk is added, one crossing per carriageway with the median as refuge, and
    the turnarounds, which leave from and join lane 3 only (the curb and middle lanes end)."""
    lines = [HEADER, '<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">',
             '    <crossing node="midblock" edges="nb_harmon_mid" priority="1" width="4.00"/>',
             '    <crossing node="midblock" edges="sb_mid_harmon" priority="1" width="4.00"/>']
    for eid, _, _, e_in, e_out in TURNAROUNDS.values():
        lines.append(f'    <connection from="{e_in}" to="{eid}" fromLane="{TURN_LANE}" toLane="0"/>')
        lines.append(f'    <connection from="{eid}" to="{e_out}" fromLane="0" toLane="{TURN_LANE}"/>')
    lines.append("</connections>\n")
    (out / "strip.con.xml").write_text("\n".join(lines))


# --- additional: pickup / drop-off bays ---------------------------------------------------------
# Road lanes start at index 1 (lane 0 of boulevard and cross-street edges is the sidewalk);
# driveways have no sidewalk, their single lane is index 0.
BAYS = [
    # id, lane index, edge, startPos, endPos, roadside capacity, name
    ("bay_hotelE_curb", "nb_hotelE", 1, 50.0, 100.0, 6, "hotel E curbside (NB, east side)"),
    ("bay_hotelW_curb", "sb_hotelW", 1, 50.0, 100.0, 6, "hotel W curbside (SB, west side)"),
    ("bay_hotelE_porte", "hotelE_porte", 0, 40.0, 90.0, 6, "hotel E porte-cochere (driveway)"),
    ("bay_hotelW_porte", "hotelW_porte", 0, 40.0, 90.0, 6, "hotel W porte-cochere (driveway)"),
]


def write_additional(out: Path = HERE):
    lines = [HEADER, '<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
             'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">',
             "    <!-- Roadside pickup/drop-off bays: a vehicle with <stop parkingArea=\"ID\" duration=\"..\"/>",
             "         leaves its lane into the bay (off-lane, capacity places) and merges back when done. -->"]
    for bid, edge, lane, a, b, cap, name in BAYS:
        lines.append(f'    <parkingArea {_attrs({"id": bid, "lane": f"{edge}_{lane}", "startPos": f"{a:.2f}", "endPos": f"{b:.2f}", "roadsideCapacity": cap, "onRoad": "false", "width": "3.00", "name": name})}/>')
    lines.append("</additional>\n")
    (out / "strip.add.xml").write_text("\n".join(lines))


# --- metadata for the harness ----------------------------------------------------------------
MIDDLE_LANE = 2  # the middle of the 3 through lanes (sidewalk 0, through 1-3, pocket 4)


def _chain_ids(direction):
    return [c[0] for c in boulevard_chain(direction)]


def _upto(chain, edge):
    return chain[: chain.index(edge) + 1]


def _from(chain, edge):
    return chain[chain.index(edge):]


def routes():
    nb, sb = _chain_ids("nb"), _chain_ids("sb")
    r = {"nb_through": nb, "sb_through": sb}
    names = list(INTERSECTIONS)
    for i, s in enumerate(names):
        nb_in, sb_in = f"nb_{s}_pocket", f"sb_{s}_pocket"
        nb_out = nb[nb.index(nb_in) + 1]
        sb_out = sb[sb.index(sb_in) + 1]
        # boulevard turns start one block upstream (just after the previous signal)
        nb_start = nb.index(nb_in)
        while nb_start > 0 and nb[nb_start - 1] not in [f"nb_{p}_pocket" for p in names]:
            nb_start -= 1
        sb_start = sb.index(sb_in)
        while sb_start > 0 and sb[sb_start - 1] not in [f"sb_{p}_pocket" for p in names]:
            sb_start -= 1
        nb_app, sb_app = nb[nb_start: nb.index(nb_in) + 1], sb[sb_start: sb.index(sb_in) + 1]
        r[f"nb_right_{s}"] = nb_app + [f"{s}_east_out"]
        r[f"nb_left_{s}"] = nb_app + [f"{s}_west_out"]
        r[f"sb_right_{s}"] = sb_app + [f"{s}_west_out"]
        r[f"sb_left_{s}"] = sb_app + [f"{s}_east_out"]
        # cross streets: through, and turns onto the boulevard to the end of the corridor
        r[f"{s}_eb_through"] = [f"{s}_west_in", f"{s}_east_out"]
        r[f"{s}_wb_through"] = [f"{s}_east_in", f"{s}_west_out"]
        r[f"{s}_eb_left"] = [f"{s}_west_in"] + _from(nb, nb_out)
        r[f"{s}_eb_right"] = [f"{s}_west_in"] + _from(sb, sb_out)
        r[f"{s}_wb_left"] = [f"{s}_east_in"] + _from(sb, sb_out)
        r[f"{s}_wb_right"] = [f"{s}_east_in"] + _from(nb, nb_out)
    # hotels: curbside stop on the boulevard edge, or through the driveway loop
    r["hotelE_curb"] = list(nb)
    i = nb.index("nb_hotelE")
    r["hotelE_porte"] = nb[:i] + ["hotelE_entry", "hotelE_porte", "hotelE_exit"] + nb[i + 1:]
    r["hotelW_curb"] = list(sb)
    i = sb.index("sb_hotelW")
    r["hotelW_porte"] = sb[:i] + ["hotelW_entry", "hotelW_porte", "hotelW_exit"] + sb[i + 1:]
    # the whole corridor and back (lane 3 all the way, over a turnaround); background routes
    # above still end at the corridor ends
    r["strip_loop"] = nb + [TURNAROUNDS["north"][0]] + sb
    r["strip_loop_sb"] = sb + [TURNAROUNDS["south"][0]] + nb
    return r


HOTEL_ROUTES = {"hotelE_curb": "bay_hotelE_curb", "hotelE_porte": "bay_hotelE_porte",
                "hotelW_curb": "bay_hotelW_curb", "hotelW_porte": "bay_hotelW_porte"}

def pedestrian_routes():
    """Walks across the boulevard (west <-> east), each as the two sidewalk edges at either end;
    SUMO inserts the walking areas and crossings between them (a person crosses one
    carriageway, waits on the median refuge if the signal turns, then the other)."""
    nb, sb = _chain_ids("nb"), _chain_ids("sb")
    r = {}
    for s in INTERSECTIONS:
        nb_in, sb_in = f"nb_{s}_pocket", f"sb_{s}_pocket"
        nb_out, sb_out = nb[nb.index(nb_in) + 1], sb[sb.index(sb_in) + 1]
        r[f"ped_{s}_south_leg"] = [sb_out, nb_in]  # west -> east over the south leg
        r[f"ped_{s}_north_leg"] = [nb_out, sb_in]  # east -> west over the north leg
    # the unsignalized mid-block crosswalk south of hotel W (on the south side of its node)
    r["ped_midblock_eastbound"] = ["sb_hotelW_mid", "nb_mid_flamingo"]
    r["ped_midblock_westbound"] = ["nb_harmon_mid", "sb_mid_harmon"]
    return r


# Walks along a boulevard sidewalk over a cross-street crosswalk (conflict with right turners).
SIDEWALK_ROUTES = {
    "walk_east_side_tropicana": ["nb_tropicana_pocket", "nb_tropicana_hotelE"],
    "walk_west_side_flamingo": ["sb_flamingo_pocket", "sb_flamingo_hotelW"],
}


def write_meta(out: Path = HERE):
    import yaml

    nb, sb = _chain_ids("nb"), _chain_ids("sb")
    meta = {
        "name": "strip",
        "description": "Las Vegas Boulevard-like corridor: divided 3+3 lanes, 4 signalized "
                       "intersections, 2 hotels with curbside and driveway bays, crosswalks",
        "net": "strip.net.xml",
        "additional": ["strip.add.xml"],
        "coordinates": {
            "frame": "x east, y north [m]; netconvert offset normalization disabled, so these "
                     "are the source coordinates",
            "corridor_x": 0.0, "corridor_y": [0.0, CORRIDOR_END],
            "median_width_m": 2 * MEDIAN_HALF, "lane_width_m": LANE_W,
            "sidewalk_width_m": SIDEWALK_W, "cross_street_x": [-CROSS_HALF, CROSS_HALF],
        },
        "boulevard": {
            "speed_limit_mps": SPEED_BLVD,
            "nb_edges": nb, "sb_edges": sb,
            "pocket_edges": [e for e in nb + sb if e.endswith("_pocket")],
            "sidewalk_lane_index": 0, "through_lane_indices": [1, 2, 3],
            "middle_lane_index": MIDDLE_LANE, "left_pocket_lane_index": 4,
        },
        "intersections": [
            {"name": n, "tls": n, "junction": n, "y": y,
             "cross_street_edges": [f"{n}_west_in", f"{n}_west_out", f"{n}_east_in", f"{n}_east_out"]}
            for n, y in INTERSECTIONS.items()],
        "midblock_crosswalk": {"junction": "midblock", "y": MIDBLOCK_Y, "signalized": False},
        "tls_cycle_s": CYCLE,
        "routes": routes(),
        "hotel_routes": dict(HOTEL_ROUTES),
        "bays": [{"id": b, "edge": e, "lane": ln, "start_pos": a, "end_pos": z, "capacity": c,
                  "name": name} for b, e, ln, a, z, c, name in BAYS],
        "pedestrian_routes": pedestrian_routes(),
        "sidewalk_routes": dict(SIDEWALK_ROUTES),
        "turnarounds": [
            {"name": end, "edge": eid, "from_node": a, "to_node": b,
             "from_lane": f"{e_in}_{TURN_LANE}", "to_lane": f"{e_out}_{TURN_LANE}",
             "radius_m": TURN_R, "ease_radius_m": TURN_R_EASE, "speed_limit_mps": TURN_SPEED}
            for end, (eid, a, b, e_in, e_out) in TURNAROUNDS.items()],
        "ego_routes": [
            {"name": "nb_through", "route": "nb_through", "start_lane_index": MIDDLE_LANE,
             "lanes": [f"{e}_{MIDDLE_LANE}" for e in nb]},
            {"name": "sb_through", "route": "sb_through", "start_lane_index": MIDDLE_LANE,
             "lanes": [f"{e}_{MIDDLE_LANE}" for e in sb]},
            {"name": "strip_loop", "route": "strip_loop", "start_lane_index": TURN_LANE,
             "lanes": [f"{e}_{TURN_LANE}" for e in nb] + [f"{TURNAROUNDS['north'][0]}_0"]
             + [f"{e}_{TURN_LANE}" for e in sb]},
            {"name": "strip_loop_sb", "route": "strip_loop_sb", "start_lane_index": TURN_LANE,
             "lanes": [f"{e}_{TURN_LANE}" for e in sb] + [f"{TURNAROUNDS['south'][0]}_0"]
             + [f"{e}_{TURN_LANE}" for e in nb]},
        ],
    }
    text = "# generated by make_sources.py; edit that script, not this file\n"
    text += yaml.safe_dump(meta, sort_keys=False, default_flow_style=None, width=100)
    (out / "network.yaml").write_text(text)


def write_all(out: Path = HERE) -> list[Path]:
    """Write every source file (and strip.add.xml, network.yaml) into ``out``."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    write(out)
    write_additional(out)
    write_meta(out)
    return [out / f for f in GENERATED]


GENERATED = ["strip.nod.xml", "strip.edg.xml", "strip.con.xml", "strip.tll.xml", "strip.add.xml",
             "network.yaml"]

if __name__ == "__main__":
    for p in write_all():
        print("wrote", p)

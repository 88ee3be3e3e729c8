"""Who drove, and with whom: the fault attribution of a run's safety events (docs/metrics.md).

A run has up to two drivers: the one under test (the planner; in an expert run, SUMO's expert)
and, in a planner run, SUMO's expert driving a takeover recovery. Events at steps the driver
under test did not drive are the recovery driver's, kept apart from the planner's, never mixed
into one rate. Every event names the other road user: its SUMO id, kind and speed [m/s].
Pure numpy over the RunLog, no SUMO. ``compute_metrics`` scores the driver under test's own
collisions (``collision``, ``recovery_collision``); this module names the events, for metrics.json
and the run report.
"""
from __future__ import annotations

import numpy as np

from cosim.metrics import collision_matrix, min_ttc_pair, own_steps
from driveirl.api import AgentKind
from driveirl.runlog import RunLog

MAX_EVENTS = 20  # collision events listed per run (the first ones; the count is always complete)


def road_user(log: RunLog, k: int, n: int) -> dict:
    """The road user in agent slot n at step k: SUMO id, kind, speed [m/s]."""
    uid = int(log.agents_uid[k, n])
    name = str(log.agent_names[uid]) if 0 <= uid < len(log.agent_names) else f"slot {n}"
    return {"agent": name, "kind": AgentKind(int(log.agents_kind[k, n])).name.lower(),
            "agent_speed_mps": round(float(log.agents_v[k, n]), 2)}


def event(log: RunLog, k: int, n: int, own: np.ndarray, expert_run: bool) -> dict:
    """One event at step k with the road user in slot n: time from the log start [s], who
    drove, the ego's speed and the road user."""
    driver = "expert" if expert_run else ("planner" if own[k] else "recovery")
    return {"t_s": round(float(log.t[k] - log.t[0]), 3), "driver": driver,
            "ego_speed_mps": round(float(log.ego_v[k]), 2), **road_user(log, k, n)}


def collision_events(log: RunLog, overlap: np.ndarray, front: np.ndarray, own: np.ndarray,
                     expert_run: bool) -> list[dict]:
    """The collisions of a run, one per contact (the first step of each run of consecutive
    overlapping steps with one road user), in time order; ``front``: the road user's centre was
    ahead of the ego's (at fault, the paper's collision)."""
    ks, ns = np.nonzero(overlap)
    if ks.size == 0:
        return []
    uid = np.asarray(log.agents_uid)[ks, ns]
    touching = set(zip(ks.tolist(), uid.tolist()))
    out = []
    for k, n, u in zip(ks.tolist(), ns.tolist(), uid.tolist()):
        if (k - 1, u) in touching:
            continue  # the same contact, going on
        out.append({**event(log, k, n, own, expert_run), "front": bool(front[k, n])})
    return out


def safety_events(log: RunLog, expert_run: bool = False) -> dict:
    """metrics.json's named events: ``collision_count``, the first MAX_EVENTS ``collision_events``
    and the ``min_ttc_event`` (the step and road user of the run's minimum TTC, None without one)."""
    overlap, front = collision_matrix(log)
    own = own_steps(log, expert_run)
    events = collision_events(log, overlap, front, own, expert_run)
    pair = min_ttc_pair(log)  # one TTC pass: the step, the road user and the value
    return {"collision_count": len(events), "collision_events": events[:MAX_EVENTS],
            "min_ttc_event": None if pair is None else {"ttc_s": round(pair[2], 3),
                                                        **event(log, pair[0], pair[1], own, expert_run)}}

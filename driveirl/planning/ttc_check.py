"""Projected time-to-collision check of the proposals (ours; PDM-Closed scores nuPlan's TTC).

nuPlan's ``time_to_collision_within_bound`` and this project's takeover monitor project the ego
and every road user ahead of it at constant velocity along their *current headings*, and flag a
state whose projected boxes meet within the bound (0.95 s in the metric, 1 s for a takeover).
The safety filter checks the proposal's own (curved) path instead, so in a turn it passes a
proposal whose straight-line projection meets a walker who will in fact pass beside the ego: the
three right-turn TTC takeovers of paper_test (session 4) were all of this kind, at 1.8-4.3 m/s.

Rule. At the proposal's states t_k in (0, ``states_horizon_s``] (every ``states_step_s``), where
the ego moves faster than ``moving_speed``, the ego box is projected along its heading at its
speed, and every walker or cyclist (``kinds``) whose centre is ahead (ego-frame x > 0) along its *predicted*
heading at its predicted speed, over tau = 0, ``projection_step_s``, .., ``bound_s``. A proposal
*violates* when some projected pair overlaps (``driveirl.geometry.projected_contact``, the
projection the TTC metric uses). The planner drops violating proposals from the safe set unless none is
left (``planner._narrow``). Pure numpy over proposals x states x road users x tau.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from driveirl.api import AgentKind
from driveirl.geometry import projected_contact
from driveirl.planning.proposals import PredictedAgents, ProposalSet


@dataclass(frozen=True)
class TTCCheckConfig:
    bound_s: float = 1.0  # [s] projected contact sooner than this violates (the takeover rule's 1 s)
    projection_step_s: float = 0.1  # [s] tau grid of the projection (the metric's)
    states_horizon_s: float = 2.0  # [s] the proposal's states checked: t_k in (0, this]
    states_step_s: float = 0.2  # [s] every this often
    moving_speed: float = 0.1  # [m/s] the metric's "ego moves"
    # road users checked: walkers and cyclists. With vehicles too, on paper_dev's turn_left/1 the
    # ego, creeping into a left turn, braked for the straight projection of an oncoming car and
    # stopped with its nose in the oncoming lane, where the next car hit it (TTC -> collision).
    kinds: tuple[int, ...] = (int(AgentKind.PEDESTRIAN), int(AgentKind.CYCLIST))


def _reach(ego_length, ego_width, length, width):
    """[m] sum of the bounding-circle radii of the ego's and the road users' boxes."""
    return 0.5 * np.hypot(ego_length, ego_width) + 0.5 * np.hypot(length, width)


def _swept(xy, c, s, v, bound):
    """Per-axis bounds (lo, hi) (..., 2) [m] of centres xy (..., 2) moved by v * tau, tau in
    [0, bound] [s], along the heading (cos c, sin s)."""
    step = (v * bound)[..., None] * np.stack([c, s], axis=-1)
    return xy + np.minimum(step, 0.0), xy + np.maximum(step, 0.0)


def _reachable(ai, exy, ec, es, ev, predicted: PredictedAgents, ks, ego_length, ego_width, bound):
    """The road users of ``ai`` whose centre can come within reach (:func:`_reach`) of some
    proposal's projected centre within ``bound`` [s] at some checked state (ego states exy
    (P, K, 2), cos / sin of the yaw ec, es and speeds ev (P, K)): an exact pre-filter on the
    bounds of the swept centres, all proposals at once."""
    e_lo, e_hi = _swept(exy, ec, es, ev, bound)
    e_lo, e_hi = e_lo.min(axis=0), e_hi.max(axis=0)  # (K, 2)
    axy, ayaw, av = (np.take(x[ai], ks, axis=1) for x in (predicted.xy, predicted.yaw, predicted.v))
    a_lo, a_hi = _swept(axy, np.cos(ayaw), np.sin(ayaw), np.abs(av), bound)  # (N, K, 2)
    gap = np.maximum(a_lo - e_hi, e_lo - a_hi).max(axis=-1)  # (N, K) [m]
    reach = _reach(ego_length, ego_width, predicted.length[ai], predicted.width[ai])
    return ai[(gap <= reach[:, None] + 1e-6).any(axis=1)]


def ttc_violations(proposals: ProposalSet, predicted: PredictedAgents, n_agents: int,
                   ego_length: float, ego_width: float,
                   cfg: TTCCheckConfig = TTCCheckConfig(), rows: np.ndarray | None = None) -> np.ndarray:
    """(P,) bool: the proposal reaches a state whose constant-velocity projection meets a road
    user within ``cfg.bound_s``. Only the first ``n_agents`` rows of ``predicted`` are road
    users (the prediction appends stop-line boxes after them). ``rows``: check only these
    proposals (bool mask (P,); the others read False)."""
    t = np.asarray(proposals.t, float)
    out = np.zeros(proposals.n, bool)
    sel = np.flatnonzero(rows) if rows is not None else np.arange(proposals.n)
    P = sel.size
    n = min(int(n_agents), len(predicted.valid))
    if P == 0 or n == 0 or len(t) < 2:
        return out
    dt = float(t[1] - t[0])
    stride = max(int(round(cfg.states_step_s / dt)), 1)
    ks = np.arange(stride, len(t), stride)
    ks = ks[t[ks] <= cfg.states_horizon_s + 1e-9]
    kind = np.asarray(predicted.kind[:n])
    ok_agent = np.asarray(predicted.valid[:n], bool) & np.logical_or.reduce([kind == k for k in cfg.kinds])
    if ks.size == 0 or not ok_agent.any():
        return out
    taus = np.arange(int(np.floor(cfg.bound_s / cfg.projection_step_s + 1e-9)) + 1) * cfg.projection_step_s
    exy, eyaw, ev = (np.take(x[sel], ks, axis=1) for x in (proposals.xy, proposals.yaw, proposals.v))  # (P, K, ..)
    ec, es = np.cos(eyaw), np.sin(eyaw)
    ai = _reachable(np.flatnonzero(ok_agent), exy, ec, es, ev, predicted, ks, ego_length, ego_width, taus[-1])
    if ai.size == 0:
        return out
    axy, ayaw, av = (np.take(x[ai], ks, axis=1) for x in (predicted.xy, predicted.yaw, predicted.v))  # (N, K, ..)
    av = np.abs(av)
    alen, awid = predicted.length[ai], predicted.width[ai]

    # candidate (proposal, state, agent) triples: the ego moves, the agent's centre is ahead,
    # and the bounding circles of the two projected boxes come within reach of each other over
    # tau in [0, bound] (the centres' relative motion is linear: a necessary condition)
    d = axy[None] - exy[:, None]  # (P, N, K, 2)
    c, s = ec[:, None], es[:, None]  # (P, 1, K)
    ahead = d[..., 0] * c + d[..., 1] * s > 0.0
    wx = (av * np.cos(ayaw))[None] - ev[:, None] * c  # relative velocity (P, N, K) [m/s]
    wy = (av * np.sin(ayaw))[None] - ev[:, None] * s
    ww = np.maximum(wx * wx + wy * wy, 1e-12)
    tau = np.clip(-(d[..., 0] * wx + d[..., 1] * wy) / ww, 0.0, taus[-1])
    dmin = np.hypot(d[..., 0] + wx * tau, d[..., 1] + wy * tau)
    reach = _reach(ego_length, ego_width, alen, awid)[None, :, None]
    cand = ahead & (ev[:, None] > cfg.moving_speed) & (dmin <= reach)
    p_i, n_i, k_i = np.nonzero(cand)
    if p_i.size == 0:
        return out

    hit = projected_contact(exy[p_i, k_i], eyaw[p_i, k_i], ev[p_i, k_i], ego_length, ego_width,
                            axy[n_i, k_i], ayaw[n_i, k_i], av[n_i, k_i], alen[n_i], awid[n_i],
                            taus).any(axis=-1)  # (C,)
    out[sel[np.unique(p_i[hit])]] = True
    return out

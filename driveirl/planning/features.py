"""The six DriveIRL trajectory features (paper Sec. 3.4 and appendix "Feature implementation
details"); one code path for training and planning.

``compute_features(proposals, predicted, inp, cfg)`` returns, per enabled feature, a float32
tensor (P, L_i, D_i): a sequence of L_i feature tuples of dimension D_i for each of the P
proposals (single-tuple features have L_i = 1). With the default ``FeatureConfig``:

==============  =====  ===  ===========================================================
feature          L_i   D_i  tuple
==============  =====  ===  ===========================================================
ttc                6    1   time to collision [s] at t_k in (0.2, 0.4, 0.6, 1, 2, 4) s
acc_info           6    5   (d_ahead [m], b_ahead, v_ego, v_ahead, v_ego - v_ahead [m/s])
                            at 1, 2, .., 6 s
max_jerk           1   22   21 flags [j_max < th], th = 0, 0.5, .., 10 m/s^3; then j_max
max_lat_accel      1   27   26 flags [a_lat_max < th], th = 0, 0.2, .., 5 m/s^2; a_lat_max
past_coupling     16    5   (x, y, yaw, v, a) in the current ego frame at -1.0, -0.8, ..,
                            0.8, 1.0 s (every 0.2 s), then 2, 3, 4, 5, 6 s
speed_limit        6    2   ((v - v_lim) / v_lim, v > v_lim) at 1, 2, .., 6 s
==============  =====  ===  ===========================================================

Choices where the paper is silent (all in ``FeatureConfig``):

* Time: proposals and predictions share the relative grid ``t`` (t[0] = 0 = now, fixed step
  dt). Samples at times off the grid are linearly interpolated (yaw along the short way).
  Where a feature needs a time past the horizon (TTC searches up to 4 s + 4 s = 8 s), every
  trajectory - ego proposal and predicted road user alike - is extrapolated at constant
  velocity: last position moved along the last yaw at the last speed, yaw and speed held,
  ego acceleration 0 there.
* TTC ("propagated"): at sample time t_k the ego box follows its *proposal* from t_k onward
  and every road user box follows its *prediction* from t_k onward (no re-simulation from
  t_k). TTC_k = min over road users of the first time tau in [0, 4] s at which the two boxes
  overlap or touch, 4.0 (saturation) if none; 0 when they overlap at t_k already (the first
  contact found). Because both boxes follow fixed trajectories the overlap depends only on
  absolute time, so it is searched once, for all k, on a search grid of step
  ``ttc_search_dt`` = 0.2 s (every 2nd step of a 0.1 s grid). Overlap is the exact
  separating-axis test of the two oriented boxes; the onset between two search steps is
  found by linear interpolation of the separation along each of the 4 box axes (the boxes
  touch once every axis is closed: the latest of the axes' crossings; exact for boxes
  translating without rotating), so TTC is not quantised to the step. An overlap that
  begins and ends between two search steps (relative speed > ~30 m/s for cars) is missed.
  Pruning (all in the ego's current frame, where traffic mostly runs along the axes):
  road users whose axis-aligned bounds never meet those of all proposals are dropped;
  proposals are split into compact groups of <= 16 and (group, road user, time) triples
  whose bounds do not meet are skipped; survivors get the separation along the ego's own
  two axes, and only where that does not already separate the boxes the full 4-axis test.
  Invalid (padded) road users are ignored.
* ACCInfo: ``driveirl.planning.ahead.track_ahead`` (lateral margin 0.3 m, range 100 m) at the sample
  times, on the proposal and the predictions (extrapolated as above where needed);
  d_ahead is the bumper-to-bumper gap (may be <= 0 when overlapping), capped at
  ``acc_max_range`` = 100 m, which is also its value when there is nobody ahead;
  b_ahead = 1 when d_ahead <= 20 m; when nobody is ahead v_ahead = v_ego (relative speed
  0), so "nobody ahead" reads as a far-away car keeping our speed, and only b_ahead /
  d_ahead say it is absent.
* Sample times for ACCInfo and SpeedLimit: every 1 s over (0, 6] s (6 s is the paper's
  open-loop trajectory length; t = 0 is the same for every proposal). Short sequences keep
  the LSTMs cheap on the planner's one CPU thread.
* MaxJerk: longitudinal jerk = da/dt by forward differences along the accelerations of
  the past ~1 s of ego history (``inp.ego_history``, actual states only, their real
  timestamps; none at the first step of a run) followed by the whole proposal from t = 0
  (the proposal's a[0] stands for now). j_max = max |jerk|, raw value capped at 100 m/s^3
  (guards against timestamp glitches; the flags saturate far below that). Pairs of samples
  less than 1 ms apart are skipped. With the generator's piecewise-constant profiles the
  jerk is |delta a| / dt at the junction with the past and where a profile clamps (0.1 s
  grid: the 0 .. 10 m/s^3 flags resolve |delta a| of 0 .. 1 m/s^2).
* MaxLateralAccel: a_lat = v * yaw rate (= v^2 * curvature) along the proposal only (the
  history is common to all proposals): yaw rate = wrapped yaw difference / dt per step,
  times the mean speed of the step. Raw value capped at 20 m/s^2.
* PastCoupling: ego states at -1.0, -0.8, .., -0.2 s (interpolated from ``ego_history``),
  the proposal's state at t = 0, then the proposal at 0.2, 0.4, .., 1.0 s and 2, .., 6 s
  (the joint between past and future at the history's resolution, the rest coarsely),
  all expressed in the ego's *current* frame (x forward, y left, yaw relative, wrapped) so
  the values are invariant to where the scene is on the map. Missing history (start of a
  run) is filled by constant-velocity backward extrapolation from the oldest known state
  (its v and a held).
* SpeedLimit: the route's speed limit at arc position s0 + s_prop(t), where s0 is the
  projection of the current ego centre on the route centerline and s_prop the distance the
  proposal has travelled (proposals follow the route); the limit is piecewise constant from
  each route vertex on; limits below 1 m/s are raised to 1 m/s before normalising.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from driveirl.planning.ahead import track_ahead
from driveirl.api import PlannerInput
from driveirl.geometry import project_to_polyline, wrap_angle
from driveirl.planning.proposals import PredictedAgents, ProposalSet
from driveirl.planning.timegrid import extend, grid_step, interp_weights, sample
from driveirl.planning.ttc_feature import ttc_seconds

FEATURE_NAMES: tuple[str, ...] = (
    "ttc",
    "acc_info",
    "max_jerk",
    "max_lat_accel",
    "past_coupling",
    "speed_limit",
)


def _grid(start: float, stop: float, step: float) -> tuple[float, ...]:
    n = int(round((stop - start) / step))
    return tuple(round(start + i * step, 6) for i in range(n + 1))


# settings older checkpoints carry that no longer change anything: the TTC search's proposal
# groups went with its numpy version (issue 19)
RETIRED_KEYS = frozenset({"ttc_group_size"})


@dataclass(frozen=True)
class FeatureConfig:
    """What the features compute. Times are relative to now [s]."""

    enabled: tuple[str, ...] = FEATURE_NAMES  # kept in FEATURE_NAMES order
    # TTC
    ttc_times: tuple[float, ...] = (0.2, 0.4, 0.6, 1.0, 2.0, 4.0)  # [s] sample times t_k
    ttc_saturation: float = 4.0  # [s] search window (0, sat]; value when no collision
    ttc_prune_margin: float = 0.1  # [m] slack of the bounds test that skips far pairs
    ttc_search_dt: float = 0.2  # [s] step of the collision search (a multiple of the grid dt)
    # ACCInfo
    sample_times: tuple[float, ...] = _grid(1.0, 6.0, 1.0)  # [s] ACCInfo, SpeedLimit
    acc_ahead_range: float = 20.0  # [m] b_ahead = 1 when d_ahead <= this
    acc_max_range: float = 100.0  # [m] track_ahead range; d_ahead when nobody is ahead
    acc_lateral_margin: float = 0.3  # [m] corridor widening each side
    # MaxJerk / MaxLateralAccel
    history_s: float = 1.0  # [s] past ego history used by MaxJerk
    jerk_thresholds: tuple[float, ...] = _grid(0.0, 10.0, 0.5)  # [m/s^3] 21 flags
    jerk_cap: float = 100.0  # [m/s^3] cap of the raw j_max
    lat_accel_thresholds: tuple[float, ...] = _grid(0.0, 5.0, 0.2)  # [m/s^2] 26 flags
    lat_accel_cap: float = 20.0  # [m/s^2] cap of the raw a_lat_max
    # PastCoupling: past ego states at past_times, the proposal at t = 0 and at coupling_times
    past_times: tuple[float, ...] = _grid(-1.0, -0.2, 0.2)  # [s]
    coupling_times: tuple[float, ...] = _grid(0.2, 1.0, 0.2) + _grid(2.0, 6.0, 1.0)  # [s]
    # SpeedLimit
    speed_limit_floor: float = 1.0  # [m/s]
    default_speed_limit: float = 13.89  # [m/s] only when the route has no vertices

    def __post_init__(self):
        unknown = set(self.enabled) - set(FEATURE_NAMES)
        if unknown:
            raise ValueError(f"unknown features {sorted(unknown)}; known: {FEATURE_NAMES}")
        object.__setattr__(self, "enabled", tuple(n for n in FEATURE_NAMES if n in self.enabled))
        for name in ("ttc_times", "sample_times", "jerk_thresholds", "lat_accel_thresholds",
                     "past_times", "coupling_times"):
            object.__setattr__(self, name, tuple(float(x) for x in getattr(self, name)))
        if not self.enabled:
            raise ValueError("at least one feature must be enabled")

    @property
    def history_needed_s(self) -> float:
        """[s] of ego history the features read (MaxJerk's window, PastCoupling's oldest time)."""
        return round(max(self.history_s, -min(self.past_times, default=0.0)), 6)

    def without(self, name: str) -> "FeatureConfig":
        """The ablation "drop one feature"."""
        if name not in FEATURE_NAMES:
            raise ValueError(f"unknown feature {name!r}")
        return replace(self, enabled=tuple(n for n in self.enabled if n != name))

    def shapes(self) -> dict[str, tuple[int, int]]:
        """(L_i, D_i) of every enabled feature, in canonical order."""
        all_shapes = {
            "ttc": (len(self.ttc_times), 1),
            "acc_info": (len(self.sample_times), 5),
            "max_jerk": (1, len(self.jerk_thresholds) + 1),
            "max_lat_accel": (1, len(self.lat_accel_thresholds) + 1),
            "past_coupling": (len(self.past_times) + 1 + len(self.coupling_times), 5),
            "speed_limit": (len(self.sample_times), 2),
        }
        return {n: all_shapes[n] for n in self.enabled}

    def to_dict(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()}

    @staticmethod
    def from_dict(d: dict) -> "FeatureConfig":
        """From ``to_dict``'s output (a checkpoint's); keys of retired settings are dropped."""
        return FeatureConfig(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in d.items()
                                if k not in RETIRED_KEYS})


# ----------------------------------------------------------------------------- history


def _history(inp: PlannerInput, window_s: float):
    """Ego history within window_s before now, oldest first: rel t, x, y, yaw, v, a (H,)."""
    hist = [h for h in inp.ego_history if -window_s - 1e-3 <= h.t - inp.t < -1e-6]
    hist.sort(key=lambda h: h.t)
    if not hist:
        z = np.zeros(0)
        return z, z, z, z, z, z
    arr = np.array([[h.t - inp.t, h.x, h.y, h.yaw, h.v, h.a] for h in hist], float)
    return tuple(arr[:, i] for i in range(6))


def _past_states(inp: PlannerInput, times: np.ndarray) -> np.ndarray:
    """Ego (x, y, yaw, v, a) at the past times (K,), map frame; (K, 5)."""
    th, xh, yh, yawh, vh, ah = _history(inp, max(1.0, -float(np.min(times)) + 0.2))
    e = inp.ego
    tt = np.concatenate([th, [0.0]])
    xx = np.concatenate([xh, [e.x]])
    yy = np.concatenate([yh, [e.y]])
    yw = np.unwrap(np.concatenate([yawh, [e.yaw]]))
    vv = np.concatenate([vh, [e.v]])
    aa = np.concatenate([ah, [e.a]])
    out = np.stack([np.interp(times, tt, xx), np.interp(times, tt, yy), np.interp(times, tt, yw),
                    np.interp(times, tt, vv), np.interp(times, tt, aa)], axis=1)
    before = times < tt[0]
    if np.any(before):  # constant-velocity backward extrapolation from the oldest state
        dtb = times[before] - tt[0]
        out[before, 0] = xx[0] + vv[0] * dtb * math.cos(yw[0])
        out[before, 1] = yy[0] + vv[0] * dtb * math.sin(yw[0])
        out[before, 2] = yw[0]
        out[before, 3] = vv[0]
        out[before, 4] = aa[0]
    return out


# ----------------------------------------------------------------------------- main entry


def compute_features(
    proposals: ProposalSet,
    predicted: PredictedAgents,
    inp: PlannerInput,
    cfg: FeatureConfig | None = None,
) -> dict[str, np.ndarray]:
    """The enabled features of every proposal: name -> float32 array (P, L_i, D_i) (numpy, so
    the planner needs no torch; ``ScoringNetwork`` takes arrays as they are)."""
    cfg = cfg or FeatureConfig()
    en = set(cfg.enabled)
    t = np.asarray(proposals.t, float)
    P, T = proposals.yaw.shape
    ego = inp.ego
    feats: dict[str, np.ndarray] = {}

    samp = np.asarray(cfg.sample_times, float)
    need_end = 0.0
    if "ttc" in en:
        # one search step more, so that the strided search grid still covers the window
        need_end = max(need_end, max(cfg.ttc_times) + cfg.ttc_saturation + cfg.ttc_search_dt)
    if en & {"acc_info", "speed_limit"}:
        need_end = max(need_end, float(samp.max()))
    if "past_coupling" in en:
        need_end = max(need_end, max(cfg.coupling_times))
    tg, e_xy, e_yaw, e_v, n_extra = extend(
        t, np.asarray(proposals.xy, float), np.asarray(proposals.yaw, float),
        np.asarray(proposals.v, float), need_end)
    e_a = np.asarray(proposals.a, float)
    if n_extra:
        e_a = np.concatenate([e_a, np.zeros((P, n_extra))], axis=1)
    e_s = np.asarray(proposals.s, float)
    e_s = e_s - e_s[:, :1]
    if n_extra:
        e_s = np.concatenate(
            [e_s, e_s[:, -1:] + proposals.v[:, -1:] * (tg[T:] - t[-1])[None, :]], axis=1)

    valid = np.asarray(predicted.valid, bool)
    if en & {"ttc", "acc_info"}:
        vi = np.flatnonzero(valid)
        if predicted.xy.shape[1] != T:
            raise ValueError(
                f"predictions have {predicted.xy.shape[1]} steps, proposals {T}: same grid needed")
        _, a_xy, a_yaw, a_v, _ = extend(
            t, np.asarray(predicted.xy, float)[vi], np.asarray(predicted.yaw, float)[vi],
            np.asarray(predicted.v, float)[vi], need_end) if vi.size else (
            tg, np.zeros((0, len(tg), 2)), np.zeros((0, len(tg))), np.zeros((0, len(tg))), 0)
        a_len = np.asarray(predicted.length, float)[vi]
        a_wid = np.asarray(predicted.width, float)[vi]

    if "ttc" in en:
        dt = grid_step(t)
        k = cfg.ttc_search_dt / dt
        st = int(round(k)) if k > 1.0 and abs(k - round(k)) < 1e-6 else 1
        ttc = ttc_seconds(tg[::st], e_xy[:, ::st], e_yaw[:, ::st], float(ego.length), float(ego.width),
                   a_xy[:, ::st], a_yaw[:, ::st], a_len, a_wid, cfg, yaw0=float(ego.yaw))
        feats["ttc"] = ttc[..., None]

    if en & {"acc_info", "speed_limit"}:
        i0, w = interp_weights(tg, samp)
        s_v = sample(e_v, i0, w)  # (P, L)

    if "acc_info" in en:
        s_xy = sample(e_xy, i0, w)
        s_yaw = sample(e_yaw, i0, w, angle=True)
        nv = a_xy.shape[0]
        ag = PredictedAgents(
            t=samp, xy=sample(a_xy, i0, w) if nv else np.zeros((0, len(samp), 2)),
            yaw=sample(a_yaw, i0, w, angle=True) if nv else np.zeros((0, len(samp))),
            v=sample(a_v, i0, w) if nv else np.zeros((0, len(samp))),
            length=a_len, width=a_wid,
            kind=np.asarray(predicted.kind)[valid], valid=np.ones(nv, bool))
        ah = track_ahead(s_xy, s_yaw, float(ego.length), float(ego.width), ag,
                         lateral_margin=cfg.acc_lateral_margin, max_range=cfg.acc_max_range)
        none = ~np.isfinite(ah.gap)
        d = np.where(none, cfg.acc_max_range, np.minimum(ah.gap, cfg.acc_max_range))
        b = (~none) & (d <= cfg.acc_ahead_range)
        v_ahead = np.where(none, s_v, ah.v)
        feats["acc_info"] = np.stack([d, b.astype(float), s_v, v_ahead, s_v - v_ahead], axis=-1)

    if "max_jerk" in en:
        th, _, _, _, _, ah_hist = _history(inp, cfg.history_s)
        tt = np.concatenate([th, t])
        aa = np.concatenate([np.broadcast_to(ah_hist, (P, th.size)), proposals.a], axis=1)
        if tt.size > 1:
            dtt = np.diff(tt)
            ok = dtt > 1e-3
            jerk = np.abs(np.diff(aa, axis=1)[:, ok] / dtt[ok])
            jmax = jerk.max(axis=1) if jerk.shape[1] else np.zeros(P)
        else:
            jmax = np.zeros(P)
        jmax = np.minimum(jmax, cfg.jerk_cap)
        thr = np.asarray(cfg.jerk_thresholds)
        flags = (jmax[:, None] < thr[None, :]).astype(float)
        feats["max_jerk"] = np.concatenate([flags, jmax[:, None]], axis=1)[:, None, :]

    if "max_lat_accel" in en:
        if T > 1:
            yaw_rate = wrap_angle(np.diff(proposals.yaw, axis=1)) / np.diff(t)[None, :]
            v_mid = 0.5 * (proposals.v[:, 1:] + proposals.v[:, :-1])
            alat = np.abs(v_mid * yaw_rate).max(axis=1)
        else:
            alat = np.zeros(P)
        alat = np.minimum(alat, cfg.lat_accel_cap)
        thr = np.asarray(cfg.lat_accel_thresholds)
        flags = (alat[:, None] < thr[None, :]).astype(float)
        feats["max_lat_accel"] = np.concatenate([flags, alat[:, None]], axis=1)[:, None, :]

    if "past_coupling" in en:
        past = _past_states(inp, np.asarray(cfg.past_times, float))  # (H, 5)
        ci0, cw = interp_weights(tg, np.concatenate([[0.0], cfg.coupling_times]))
        fut_xy = sample(e_xy, ci0, cw)  # (P, 1 + L, 2): now, then the coupling times
        fut_yaw = sample(e_yaw, ci0, cw, angle=True)
        fut_v = sample(e_v, ci0, cw)
        fut_a = sample(e_a, ci0, cw)
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)

        def to_ego(x, y, yaw):
            dx, dy = x - ego.x, y - ego.y
            return c * dx + s * dy, -s * dx + c * dy, wrap_angle(yaw - ego.yaw)

        px, py, pyaw = to_ego(past[:, 0], past[:, 1], past[:, 2])
        past_f = np.stack([px, py, pyaw, past[:, 3], past[:, 4]], axis=-1)  # (H, 5)
        fx, fy, fyaw = to_ego(fut_xy[..., 0], fut_xy[..., 1], fut_yaw)
        fut_f = np.stack([fx, fy, fyaw, fut_v, fut_a], axis=-1)  # (P, 1+L, 5)
        feats["past_coupling"] = np.concatenate(
            [np.broadcast_to(past_f, (P,) + past_f.shape), fut_f], axis=1)

    if "speed_limit" in en:
        route = inp.route
        s_prop = sample(e_s, i0, w)  # (P, L)
        M = len(route.s)
        if M >= 2:
            s0, _, _ = project_to_polyline(np.array([ego.x, ego.y]), route.centerline, route.s)
            k = np.clip(np.searchsorted(route.s, float(s0) + s_prop, side="right") - 1, 0, M - 1)
            vlim = np.asarray(route.speed_limit, float)[k]
        elif M == 1:
            vlim = np.full_like(s_prop, float(route.speed_limit[0]))
        else:
            vlim = np.full_like(s_prop, cfg.default_speed_limit)
        vlim = np.maximum(vlim, cfg.speed_limit_floor)
        feats["speed_limit"] = np.stack([(s_v - vlim) / vlim, (s_v > vlim).astype(float)], -1)

    return {n: np.ascontiguousarray(feats[n], dtype=np.float32) for n in cfg.enabled}

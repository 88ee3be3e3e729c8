"""DriveIRLPlanner: generate -> predict -> safety filter -> features -> score -> pick the best.

One planning step (``plan``):

1. ``generation.generate``: constant-acceleration profiles x Dubins paths back to the route.
2. ``prediction.predict``: IDM / constant-velocity forecasts of the road users within
   ``agent_range_m`` of the ego now (farther ones cannot matter within the horizon for the
   safety filter's braking world, nor within the TTC feature's 4 s window at city speeds).
3. ``safety.safety_filter`` (unless ``safety_filter=False``: then every proposal is eligible),
   then yielding at crosswalks in use (``crosswalk.py``, ours; ``crosswalk_yield=False`` turns
   it off): proposals that would enter a crosswalk a pedestrian is crossing are dropped, unless
   no proposal that passes the filter can stay out (too close to stop: the box checks decide).
   Then (ours) the **projected TTC check** (``ttc_check.py``; ``ttc_check=False`` turns it
   off): proposals reaching a state whose constant-velocity projection meets a road user
   within 1 s (nuPlan's TTC, the takeover rule) are dropped unless none is left.
   Then (ours) **route keeping**: proposals that stray more than ``route_margin_m`` beyond the
   ego's current offset from the route centreline are dropped (unless none stays): a Dubins
   rejoin path with a large radius at a tight turn (the strip's U-turns) can leave the road, and
   neither the filter nor the features see the drivable area. Training labels use the filter
   alone.
4. ``features.compute_features`` on the eligible proposals only, 5. the scoring network.
6. The eligible proposal with the highest score (first index on ties). When nothing passes the
   filter: the least-violating proposal (ties: hardest braking), status SAFETY_FALLBACK, and
   no scoring. With no proposal at all (degenerate route): a stop along the current heading,
   status NO_SAFE_PROPOSAL.

The result carries every proposal's xy, the safe mask, the scores (-inf where filtered), the
chosen index, the status and per-stage wall times [ms] (generate, predict, filter, features,
score, total). Without a trained checkpoint the network is randomly initialised with a fixed
seed (deterministic); the planner then warns and sets ``info['untrained'] = True``.
"""
from __future__ import annotations

import time
import warnings
from pathlib import Path
from typing import Callable

import numpy as np

from driveirl.api import Agents, MapContext, PlannerConfigError, PlannerInput, PlanResult, PlanStatus, Route, Trajectory, as_config
from driveirl.planning import scoring as _scoring
from driveirl.planning.checkpoint import default_checkpoint_path, read_checkpoint
from driveirl.planning.crosswalk import CrosswalkConfig, blocked_crosswalks, enters_blocked, route_crossings
from driveirl.planning.generation import ProposalConfig, generate
from driveirl.geometry import guess_segment_distance, project_near, project_to_polyline
from driveirl.planning.prediction import LanePathCache, PredictionConfig, predict
from driveirl.planning.proposals import ProposalSet
from driveirl.planning.safety import SafetyConfig, safety_filter, select_fallback
from driveirl.planning.ttc_check import TTCCheckConfig, ttc_violations

Scorer = Callable[[dict, ProposalSet], np.ndarray]


def subset_agents(agents: Agents, idx: np.ndarray) -> Agents:
    """The agent slots idx (compacted, all still carrying their valid flag)."""
    return Agents(
        ids=tuple(agents.ids[i] for i in idx),
        kind=agents.kind[idx], xy=agents.xy[idx], yaw=agents.yaw[idx], v=agents.v[idx],
        a=agents.a[idx], length=agents.length[idx], width=agents.width[idx],
        lane=agents.lane[idx], lane_s=agents.lane_s[idx], valid=agents.valid[idx])


def _subset_proposals(p: ProposalSet, idx: np.ndarray) -> ProposalSet:
    return ProposalSet(t=p.t, xy=p.xy[idx], yaw=p.yaw[idx], v=p.v[idx], a=p.a[idx], s=p.s[idx],
                       accel=p.accel[idx], radius=p.radius[idx])


def _narrow(safe: np.ndarray, ok: np.ndarray) -> int:
    """safe &= ok in place, unless that leaves nothing: the rules after the filter only choose
    among safe proposals, they never leave the planner without one. Returns how many dropped."""
    keep = safe & ok
    if not keep.any():
        return 0
    n = int(safe.sum() - keep.sum())
    safe &= keep
    return n


class DriveIRLPlanner:
    """The DriveIRL planner behind the ``Planner`` protocol of ``driveirl.api``."""

    name = "driveirl"

    def __init__(
        self,
        checkpoint: str | Path | None = None,
        safety_filter: bool = True,
        proposal_cfg: ProposalConfig | None = None,
        prediction_cfg: PredictionConfig | None = None,
        safety_cfg: SafetyConfig | None = None,
        crosswalk_yield: bool = True,
        crosswalk_cfg: CrosswalkConfig | None = None,
        route_margin_m: float | None = 1.0,
        ttc_check: bool = True,
        ttc_check_cfg: TTCCheckConfig | None = None,
        feature_cfg=None,
        scorer: Scorer | None = None,
        agent_range_m: float = 120.0,
        seed: int = 0,
        tune_allocator: bool = True,
        torch_threads: int | None = 1,
    ):
        if tune_allocator:  # see driveirl/planning/alloc.py: keeps numpy temporaries off mmap
            from driveirl.planning.alloc import tune_allocator as _tune

            _tune()
        self.torch_threads = torch_threads
        self.use_safety_filter = bool(safety_filter)
        self.proposal_cfg = as_config(ProposalConfig, proposal_cfg, "proposal_cfg")
        self.prediction_cfg = as_config(PredictionConfig, prediction_cfg, "prediction_cfg")
        self.safety_cfg = as_config(SafetyConfig, safety_cfg, "safety_cfg")
        self.crosswalk_cfg = as_config(CrosswalkConfig, crosswalk_cfg, "crosswalk_cfg") if crosswalk_yield else None
        self.route_margin_m = None if route_margin_m is None else float(route_margin_m)  # [m]
        self.ttc_check_cfg = as_config(TTCCheckConfig, ttc_check_cfg, "ttc_check_cfg") if ttc_check else None
        self.agent_range_m = float(agent_range_m)  # [m] road users farther than this are ignored
        self.scorer = scorer
        self._model = None  # the torch network, built only where numpy cannot score (``model``)
        self.checkpoint_path: Path | None = None
        self.untrained = False
        self.meta: dict = {}
        from driveirl.planning import features as _features

        self._features = _features
        self.feature_cfg = feature_cfg
        self._numpy_scorer = None  # the network's numpy inference (scoring.py), weights as loaded
        if scorer is None:
            path = Path(checkpoint) if checkpoint is not None else default_checkpoint_path()
            if path is not None:
                self._load_checkpoint(path)
            else:  # random weights: torch's initialisation, for its fixed seed
                from driveirl.planning.model import set_torch_threads, untrained_model

                set_torch_threads(torch_threads)
                self._model = untrained_model(seed=seed, feature_cfg=feature_cfg)
                self.untrained = True
                self._numpy_scorer = _scoring.NumpyScorer.from_model(self._model)
            # the features must be the ones the network was built for
            model_fcfg = self.meta.get("feature_config", self._model.feature_cfg if self._model else None)
            if feature_cfg is not None and feature_cfg != model_fcfg:
                warnings.warn("DriveIRLPlanner: feature_cfg differs from the checkpoint's; "
                              "using the checkpoint's", UserWarning, stacklevel=2)
            self.feature_cfg = model_fcfg
            if torch_threads and self._numpy_scorer is not None:
                _scoring.limit_blas_threads(int(torch_threads))
            if self.untrained:
                warnings.warn(
                    "DriveIRLPlanner: the scoring network is UNTRAINED "
                    f"({'checkpoint marked untrained' if self.checkpoint_path else 'no checkpoint found; random weights, seed %d' % seed})"
                    " - its choices are arbitrary among the safe proposals.",
                    UserWarning, stacklevel=2)
        if self.feature_cfg is None:
            self.feature_cfg = _features.FeatureConfig()
        self.map: MapContext | None = None
        self.route: Route | None = None
        self._lane_cache = LanePathCache()
        self._s_hint: float | None = None
        self._crossings = None  # (route, crosswalks, route_crossings of them): per route

    def _load_checkpoint(self, path: Path) -> None:
        """Read the checkpoint without torch; base networks score in numpy, others in torch."""
        if not path.is_file():
            raise FileNotFoundError(f"checkpoint not found: {path}")
        ck = read_checkpoint(path)
        self.checkpoint_path, self.untrained = path, not ck.trained
        self.meta = {**ck.meta, "trained": ck.trained, "model_config": ck.model_config,
                     "feature_config": ck.feature_config}
        if not _scoring.supports(ck.model_config):
            self.model  # noqa: B018 - loads the torch network now, so a bad file fails here
            return
        try:
            self._numpy_scorer = _scoring.NumpyScorer(ck.model_config, ck.feature_config, ck.state)
        except ValueError as err:  # a parameter missing or of another shape
            raise PlannerConfigError(f"checkpoint {path}: not a readable DriveIRL checkpoint ({err})") from None

    @property
    def model(self):
        """The torch ``ScoringNetwork`` of the checkpoint, loaded on first use (the planner
        scores base networks in numpy and never needs it; training and the FC ablations do)."""
        if self._model is None and self.checkpoint_path is not None:
            from driveirl.planning.model import load_checkpoint, set_torch_threads

            set_torch_threads(self.torch_threads)
            self._model, _ = load_checkpoint(self.checkpoint_path)
        return self._model

    @property
    def history_s(self) -> float:
        """[s] of past the features read (``api.history_of``: what the harness keeps)."""
        return self.feature_cfg.history_needed_s

    # -------------------------------------------------------------------------- protocol
    def reset(self, map: MapContext, route: Route) -> None:
        self.map, self.route = map, route
        self._lane_cache = LanePathCache()
        self._s_hint = None

    def plan(self, inp: PlannerInput) -> PlanResult:
        t_start = time.perf_counter()
        timing: dict[str, float] = {}
        ego = inp.ego
        route = inp.route if inp.route is not None else self.route
        map_ = inp.map if inp.map is not None else self.map
        if route is not self.route:  # a new route object: forget the tracked position
            self.route, self._s_hint = route, None

        # 1. proposals
        t0 = time.perf_counter()
        proposals = None
        if route is not None and len(route.s) >= 2:
            s_hint = self._track_route(route, ego)
            proposals = generate(ego, route, self.proposal_cfg, s_hint=s_hint)
        timing["generate"] = (time.perf_counter() - t0) * 1e3
        if proposals is None or proposals.n == 0:
            return self._emergency_stop(inp, timing, t_start)
        P = proposals.n

        # 2. prediction of the road users near the ego
        t0 = time.perf_counter()
        agents = inp.agents
        d = np.hypot(agents.xy[:, 0] - ego.x, agents.xy[:, 1] - ego.y)
        keep = np.flatnonzero(np.asarray(agents.valid, bool) & (d <= self.agent_range_m))
        agents_near = subset_agents(agents, keep)
        predicted = predict(agents_near, map_, proposals.t, self.prediction_cfg, ego=ego,
                            cache=self._lane_cache)
        timing["predict"] = (time.perf_counter() - t0) * 1e3

        # 3. safety filter
        t0 = time.perf_counter()
        sres = None
        if self.use_safety_filter:
            sres = safety_filter(proposals, predicted, ego.length, ego.width, self.safety_cfg)
            safe = sres.safe.copy()
            n_blocked, yielded = self._yield_at_crosswalks(inp, map_, route, sres, safe)
            n_ttc = 0
            if self.ttc_check_cfg is not None and safe.any():
                n_ttc = _narrow(safe, ~ttc_violations(proposals, predicted, keep.size, ego.length,
                                                       ego.width, self.ttc_check_cfg, rows=safe))
            n_strays = self._keep_to_route(route, proposals, s_hint, safe)
        else:
            safe = np.ones(P, bool)
            n_blocked, yielded, n_ttc, n_strays = 0, False, 0, 0
        timing["filter"] = (time.perf_counter() - t0) * 1e3

        # 4./5. features and scores of the eligible proposals
        scores = np.full(P, -np.inf)
        eligible = np.flatnonzero(safe)
        t0 = time.perf_counter()
        feats = None
        if eligible.size:
            sub = proposals if eligible.size == P else _subset_proposals(proposals, eligible)
            feats = self._features.compute_features(sub, predicted, inp, self.feature_cfg)
        timing["features"] = (time.perf_counter() - t0) * 1e3
        t0 = time.perf_counter()
        if feats is not None:
            sub_scores = self._score(feats, sub)
            scores[eligible] = sub_scores
        timing["score"] = (time.perf_counter() - t0) * 1e3

        # 6. pick
        if eligible.size:
            chosen = int(eligible[np.argmax(scores[eligible])])
            status = PlanStatus.NOMINAL
        else:
            chosen = select_fallback(sres, proposals)
            status = PlanStatus.SAFETY_FALLBACK
        traj = Trajectory(
            t=inp.t + proposals.t, x=proposals.xy[chosen, :, 0].copy(),
            y=proposals.xy[chosen, :, 1].copy(), yaw=proposals.yaw[chosen].copy(),
            v=proposals.v[chosen].copy(), a=proposals.a[chosen].copy())
        timing["total"] = (time.perf_counter() - t_start) * 1e3
        info: dict[str, object] = {
            "untrained": self.untrained,
            "n_proposals": P,
            "n_safe": int(safe.sum()),
            "n_agents": int(keep.size),
            "chosen_accel": float(proposals.accel[chosen]),
            "chosen_radius": float(proposals.radius[chosen]),
            "safety_filter": self.use_safety_filter,
            "crosswalks_blocked": n_blocked,
            "crosswalk_yield": yielded,
            "ttc_dropped": n_ttc,
            "route_strays_dropped": n_strays,
            "checkpoint": str(self.checkpoint_path) if self.checkpoint_path else None,
        }
        if sres is not None:
            info["min_gap"] = float(sres.min_gap[chosen])
            info["violation"] = float(sres.violation[chosen])
        return PlanResult(trajectory=traj, status=status, proposals_xy=proposals.xy,
                          safe_mask=safe, scores=scores, chosen=chosen, timing_ms=timing,
                          info=info)

    # -------------------------------------------------------------------------- helpers
    def _yield_at_crosswalks(self, inp: PlannerInput, map_, route, sres, safe: np.ndarray):
        """Drop (in place) the safe proposals that enter a crosswalk in use, when some safe
        proposal stays out. Returns (blocked crosswalks, whether the rule narrowed the set)."""
        if self.crosswalk_cfg is None or map_ is None or not map_.crosswalks or not safe.any():
            return 0, False
        if self._crossings is None or self._crossings[0] is not route or self._crossings[1] is not map_.crosswalks:
            self._crossings = (route, map_.crosswalks, route_crossings(map_.crosswalks, route))
        blocked = blocked_crosswalks(map_.crosswalks, route, inp.agents, inp.ego.width, self.crosswalk_cfg,
                                     crossings=self._crossings[2])
        if not blocked:
            return 0, False
        mod = sres.modified
        enters = enters_blocked(blocked, mod.xy, mod.yaw, mod.v, mod.a, inp.ego.length, inp.ego.width,
                                self.safety_cfg.stopped_speed, self.crosswalk_cfg.committed_m)
        return len(blocked), _narrow(safe, ~enters) > 0

    def _keep_to_route(self, route: Route, proposals: ProposalSet, s_hint: float, safe: np.ndarray) -> int:
        """Drop (in place) the safe proposals whose path strays more than ``route_margin_m``
        beyond the ego's offset from the route centreline now (every 0.5 s of the horizon), when
        some safe proposal stays. Returns how many were dropped."""
        if self.route_margin_m is None or not safe.any():
            return 0
        step = max(int(round(0.5 / float(proposals.t[1] - proposals.t[0]))), 1) if len(proposals.t) > 1 else 1
        xy, guess = proposals.xy[:, ::step], s_hint + proposals.s[:, ::step]  # (P, C, 2), (P, C)
        c, s = route.centerline, route.s
        lat0 = np.abs(project_near(xy[:, 0], c, s, guess[:, 0], 8.0)[1])  # (P,) [m] now
        limit = lat0 + self.route_margin_m
        # |lateral| <= the distance to the route segment at the guess: only points that bound
        # does not clear need the projection (the same verdicts, without projecting most points)
        rows, cols = np.nonzero(guess_segment_distance(xy[:, 1:], c, s, guess[:, 1:]) > limit[:, None] - 1e-6)
        ok = lat0 <= limit
        if rows.size:
            _, lat, _ = project_near(xy[rows, cols + 1], c, s, guess[rows, cols + 1], 8.0)
            ok[rows[np.abs(lat) > limit[rows]]] = False
        return _narrow(safe, ok)

    def _score(self, feats: dict, proposals: ProposalSet) -> np.ndarray:
        if self.scorer is not None:
            out = self.scorer(feats, proposals)
            if hasattr(out, "detach"):  # a torch tensor
                out = out.detach().double().numpy()
            return np.asarray(out, float).reshape(-1)
        if self._numpy_scorer is not None:
            return self._numpy_scorer(feats)
        return self.model.score(feats)  # architectures scoring.py does not run: torch

    def _track_route(self, route: Route, ego) -> float:
        """The ego's arc position on the route, searched near the previous one."""
        xy = np.array([ego.x, ego.y])
        s = lat = None
        if self._s_hint is not None:
            s, lat, _ = project_near(xy, route.centerline, route.s, np.asarray(self._s_hint), 30.0)
        if s is None or abs(float(lat)) > 5.0:  # first call, or the ego jumped: search it all
            s, _, _ = project_to_polyline(xy, route.centerline, route.s)
        self._s_hint = float(s)
        return self._s_hint

    def _emergency_stop(self, inp: PlannerInput, timing, t_start) -> PlanResult:
        cfg = self.proposal_cfg
        t = cfg.t
        e = inp.ego
        decel = 2.5  # [m/s^2]
        v = np.maximum(e.v - decel * t, 0.0)
        ts = np.minimum(t, e.v / decel if e.v > 0 else 0.0)
        s = e.v * ts - 0.5 * decel * ts ** 2
        traj = Trajectory(t=inp.t + t, x=e.x + s * np.cos(e.yaw), y=e.y + s * np.sin(e.yaw),
                          yaw=np.full_like(t, e.yaw), v=v, a=np.where(v > 0, -decel, 0.0))
        timing.setdefault("total", (time.perf_counter() - t_start) * 1e3)
        return PlanResult(trajectory=traj, status=PlanStatus.NO_SAFE_PROPOSAL,
                          timing_ms=timing, info={"untrained": self.untrained})

"""`cosim record CONFIG.yaml`: expert demonstrations from SUMO (source 'sumo_expert').

Runs scenario families on a network with the ego driven by SUMO's expert driver type
(``simulate(sc, 'expert')``), each family varied by seed, traffic density, ego route and event
parameters, and saves every run's ``RunLog`` under the dataset folder (default
``results/cache/demos/sumo_expert/``):

    logs/<run_id>.npz      the RunLog of one run (run_id = scenario_id = the split key)
    map_<network>.npz      the network's MapContext (driveirl.learning.data.mapio), so that training
                           rebuilds scenes without SUMO
    index.json             runs (id, family, network, seed, density, route, events, steps, end
                           reason, window count, tag counts, log sha256), totals, config

Configs live in ``scenarios/record/`` (``record_default.yaml``, ``record_tiny.yaml`` on the strip;
``record_freeway.yaml``, ``record_freeway_tiny.yaml`` on the freeway). A config holds the base
scenario (traffic mix, network, durations) and a list of families whose values (ego, events,
extra flows, density, duration) may be distributions (cosim/scenarios/variation.py); run i of a
family draws its variation from ``numpy.random.default_rng([config seed, family index, i])``,
so the output is deterministic per seed and independent of the number of workers. Runs are
spread over ``--workers`` spawn processes (libsumo: one SUMO per process). A run whose log and
spec hash already exist is reused (resumable).

Pickup/drop-off traffic: background flows on the network's ``hotel_routes`` stop at their
bay (``Flow.stop_at``, a parkingArea of the network's additional file) for the run's drawn
dwell time, then merge back.
"""
from __future__ import annotations

import copy
import hashlib
import json
import multiprocessing as mp
import time
from pathlib import Path

import numpy as np
from pydantic import ValidationError

from cosim.scenarios.schema import RecordConfig, format_validation_error
from driveirl.yamlfile import read_yaml
from cosim.scenarios.variation import resolve

DEFAULT_OUT = Path("results/cache/demos/sumo_expert")
RECORD_FORMAT = 1


class RecordConfigError(ValueError):
    pass


# ------------------------------------------------------------------------------ config

def load_config(path: str | Path) -> dict:
    """The record config as a dict, checked against ``RecordConfig`` (one-line errors)."""
    path = Path(path)
    cfg = read_yaml(path, RecordConfigError)
    if not isinstance(cfg, dict):
        raise RecordConfigError(f"{path}: expected a mapping with 'base' and 'families'")
    try:
        RecordConfig.model_validate(cfg)
    except ValidationError as err:
        raise RecordConfigError(format_validation_error(path, err)) from None
    cfg.setdefault("seed", 0)
    cfg.setdefault("stride_s", 0.5)
    cfg.setdefault("bay_stop_s", [20.0, 60.0])
    return cfg


def run_specs(cfg: dict) -> list[dict]:
    """Every run of the config: id, family, scenario dict (validated later), meta."""
    from cosim.sumo.networks import network_files

    specs = []
    base = cfg["base"]
    hotel_bays = network_files(base["network"]).meta.get("hotel_routes", {})
    for fi, fam in enumerate(cfg["families"]):
        n = int(fam.get("runs", 1))
        for i in range(n):
            rng = np.random.default_rng([int(cfg["seed"]), fi, i])
            sc = copy.deepcopy(base)
            density = float(resolve(fam.get("density", cfg.get("density", 1.0)), rng))
            seed = int(rng.integers(0, 2 ** 31 - 1))
            ego = resolve(fam.get("ego", {}), rng)
            sc["ego"] = {**sc.get("ego", {}), **ego}
            sc["name"] = f"{fam['name']}_{i:03d}"
            sc["seed"] = seed
            if "duration_s" in fam:
                sc["duration_s"] = float(resolve(fam["duration_s"], rng))
            flows = [dict(f) for f in sc.get("traffic", {}).get("flows", [])]
            flows += [dict(f) for f in resolve(fam.get("extra_flows", []), rng)]
            for f in flows:
                f["vehs_per_hour"] = round(max(float(f["vehs_per_hour"]) * density, 1.0), 1)
            traffic = dict(sc.get("traffic", {}))
            traffic["flows"] = flows
            if "pedestrians_per_hour" in fam:
                pph = float(resolve(fam["pedestrians_per_hour"], rng))
                traffic["pedestrians"] = {"enabled": pph > 0, "persons_per_hour": pph}
            sc["traffic"] = traffic
            sc["events"] = resolve(fam.get("events", []), rng)
            sc["planner"] = {"name": "expert"}
            sc["outputs"] = {"expert_reference": False}
            bay_stop_s = float(rng.uniform(*cfg["bay_stop_s"]))
            for f in flows:  # hotel traffic stops at its bay, then merges back
                if isinstance(f.get("route"), str) and f["route"] in hotel_bays:
                    f.update(stop_at=hotel_bays[f["route"]], stop_duration_s=round(bay_stop_s, 1))
            specs.append({"run_id": sc["name"], "family": fam["name"], "density": density,
                          "scenario": sc, "bay_stop_s": bay_stop_s})
    return specs


def spec_hash(spec: dict) -> str:
    from cosim.closed_loop.runner import LOG_VERSION

    d = dict(spec, _log_version=LOG_VERSION)
    return hashlib.sha256(json.dumps(d, sort_keys=True).encode()).hexdigest()[:16]


# ------------------------------------------------------------------------------ one run

def _intersections(meta: dict) -> list[str]:
    return [str(x.get("junction", x.get("name"))) for x in meta.get("intersections", [])]


def record_one(args) -> dict:
    """Worker: run one spec (or reuse its log), return its index entry."""
    spec, out_dir, stride_s = args
    from cosim.closed_loop import runner
    from cosim.sumo.networks import network_files
    from cosim.scenarios.schema import parse_scenario
    from cosim.sumo.mapping import load_net_map
    from driveirl.learning.data.demos import tag_counts, window_starts, window_tags
    from driveirl.runlog import RunLog

    out_dir = Path(out_dir)
    log_path = out_dir / "logs" / f"{spec['run_id']}.npz"
    meta_path = out_dir / "logs" / f"{spec['run_id']}.json"
    h = spec_hash(spec)
    sc = parse_scenario(spec["scenario"], f"{spec['run_id']} (record)")
    files = network_files(sc.network)
    ctx = load_net_map(str(files.net)).context
    entry = None
    if log_path.exists() and meta_path.exists():
        old = json.loads(meta_path.read_text())
        if old.get("spec_hash") == h:
            entry = old
            log = RunLog.load(log_path)
    if entry is None:
        t0 = time.perf_counter()
        for attempt in range(4):  # a blocked insertion point: move the start 25 m on
            try:
                out = runner.simulate(sc, runner.EXPERT, run_dir=out_dir / "tmp" / spec["run_id"])
                break
            except RuntimeError as err:
                if "could not insert" not in str(err) or attempt == 3:
                    raise
                ego = sc.ego.model_copy(update={"start_pos_m": sc.ego.start_pos_m + 25.0})
                sc = sc.model_copy(update={"ego": ego})
        log = out.log
        log_path.parent.mkdir(parents=True, exist_ok=True)
        tmp = log_path.with_name(log_path.stem + ".tmp.npz")
        log.save(tmp)
        tmp.replace(log_path)
        entry = {"run_id": spec["run_id"], "family": spec["family"], "seed": sc.seed,
                 "density": spec["density"], "route": sc.ego.route, "start_lane": sc.ego.start_lane,
                 "start_pos_m": sc.ego.start_pos_m, "speed_mps": sc.ego.speed_mps,
                 "events": [e.model_dump(mode="json") for e in sc.events],
                 "duration_s": sc.duration_s, "steps": log.n_steps, "end_reason": out.end_reason,
                 "teleports": out.teleports, "spec_hash": h, "wall_s": round(time.perf_counter() - t0, 2),
                 "log_sha256": hashlib.sha256(log_path.read_bytes()).hexdigest()}
    ks = window_starts(log, stride_s)
    tags = window_tags(log, ctx, ks, set(_intersections(files.meta)))
    entry = dict(entry, network=sc.network, stride_s=stride_s, windows=len(ks), tags=tag_counts(tags))
    meta_path.write_text(json.dumps(entry, indent=1, sort_keys=True))
    return entry


# ------------------------------------------------------------------------------ driver

def record(config_path: str | Path, out: str | Path | None = None, workers: int | None = None,
           progress: bool = True) -> dict:
    cfg = load_config(config_path)
    out_dir = Path(out) if out else Path(cfg.get("out", DEFAULT_OUT))
    workers = int(workers or cfg.get("workers", 2))
    specs = run_specs(cfg)
    from cosim.sumo.networks import network_files
    from cosim.scenarios.schema import parse_scenario
    from cosim.sumo.mapping import build_route, load_net_map, route_edges
    from driveirl.learning.data.mapio import save_map

    # validate every scenario and its lane chain up front (one-line errors, before any run)
    for s in specs:
        sc = parse_scenario(s["scenario"], f"{config_path}: run {s['run_id']}")
        files = network_files(sc.network)
        nm = load_net_map(str(files.net))
        build_route(nm, route_edges(sc.ego.route, files.meta, f"{config_path}: {s['run_id']} ego.route"),
                    sc.ego.start_lane)
    networks = sorted({s["scenario"]["network"] for s in specs})
    out_dir.mkdir(parents=True, exist_ok=True)
    for net in networks:
        files = network_files(net)
        save_map(load_net_map(str(files.net)).context, out_dir / f"map_{net}.npz")
    t0 = time.perf_counter()
    jobs = [(s, str(out_dir), float(cfg["stride_s"])) for s in specs]
    entries = []
    if workers <= 1:
        it = map(record_one, jobs)
        for i, e in enumerate(it):
            entries.append(e)
            _bar(i + 1, len(jobs), t0, progress)
    else:
        ctxm = mp.get_context("spawn")
        with ctxm.Pool(workers) as pool:
            for i, e in enumerate(pool.imap(record_one, jobs)):
                entries.append(e)
                _bar(i + 1, len(jobs), t0, progress)
    if progress:
        print()
    from driveirl.learning.data.demos import TAGS

    tot = {t: sum(e["tags"][t] for e in entries) for t in TAGS}
    index = {
        "format": RECORD_FORMAT, "source": "sumo_expert", "config": cfg,
        "config_file": str(config_path), "networks": networks,
        "intersections": {net: _intersections(network_files(net).meta) for net in networks},
        "runs": sorted(entries, key=lambda e: e["run_id"]),
        "total_runs": len(entries), "total_steps": int(sum(e["steps"] for e in entries)),
        "total_windows": int(sum(e["windows"] for e in entries)), "tag_counts": tot,
        "wall_s": round(time.perf_counter() - t0, 1), "workers": workers,
    }
    (out_dir / "index.json").write_text(json.dumps(index, indent=1, sort_keys=True))
    return index


def _bar(i, n, t0, on):
    if not on:
        return
    w = 30
    f = int(w * i / max(n, 1))
    el = time.perf_counter() - t0
    eta = el / i * (n - i) if i else 0.0
    print(f"\rrecord [{'#' * f}{'.' * (w - f)}] {i}/{n} runs {el:6.0f}s eta {eta:5.0f}s",
          end="", flush=True)

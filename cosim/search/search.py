"""The falsification loop: optuna's ask-and-tell over a scenario's randomizable parameters, each
batch of trials run in parallel on the suite's workers (cosim/suite.py: local processes or
Ray), every trial one suite-style record in results.jsonl.

Trial n: the sampler proposes values (space.py); the scenario with them fixed is written to
``trials/t<n>.yaml`` (the planner and its options set in it, so the file alone reproduces the
run); ``cosim.suite.run_task`` runs it in a worker into ``runs/t<n>/``; the record gets the
trial's values, objective value and failure (objective.py) and is appended durably. A batch of
K trials is asked at once (the sampler sees the batch's earlier trials as running: TPE's
constant liar) and told back in trial order when all K have finished, so the search depends
only on the seed, the batch sizes and the (deterministic) runs: same seed and same K give the
same trials in the same order, whichever worker finishes first.

Resume: the recorded trials are replayed in order, batch by batch as they were run: the sampler
is asked again (it draws the same values, which is checked) and told the recorded values, so
the state it continues from is the one an uninterrupted search had. A trial whose record is an
infrastructure error (its worker died, it timed out) is run again.
"""
from __future__ import annotations

import importlib.util
import json
import os
import time
import warnings
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import yaml

from cosim.reports.suite_summary import load_records
from cosim.scenarios.schema import ScenarioError, load_scenario
from cosim.search.dedupe import THRESHOLD, dedupe, trial_id
from cosim.search.objective import OBJECTIVES, evaluate
from cosim.search.space import Space, SpaceError, fixed_tree, space_of
from cosim.suite import LOCK, RESULTS, FolderLock, ResultLog, SuiteError, WorkerPool, is_retried, run_ray
from driveirl.registry import make_planner
from driveirl.yamlfile import read_yaml

SAMPLERS = ("tpe", "cmaes", "random")
CONFIG = "search.yaml"
SUMMARY = "search.json"
BASELINE = "baseline_random"  # the random baseline's search folder, inside the search's
STARTUP_TRIALS = 5  # random trials before TPE / CMA-ES model anything (fixed: not a function of the budget, so a resumed search with a larger budget continues the same one)
RUN_TIMEOUT_S = 900.0


class SearchError(SuiteError):
    """Bad search input; ``str(e)`` is one line naming the file or option (exit code 2)."""


@dataclass(frozen=True)
class SearchConfig:
    """What fixes a search's trials (``search.yaml``; a --resume must give the same): the
    scenario (its file and raw tree), the planner, the objective, the sampler and its seed."""

    scenario: str
    tree: dict
    planner: str
    planner_options: dict
    objective: str
    sampler: str
    seed: int
    startup_trials: int = STARTUP_TRIALS
    optuna: str = field(default="", compare=False)
    # whether each trial also runs the expert reference: only the nuplan objective and planners
    # that follow the expert's run (set_reference) need it; without it a trial costs one run, not two
    expert_reference: bool = field(default=True, compare=False)

    def as_dict(self) -> dict:
        return asdict(self)

    @property
    def name(self) -> str:
        return str(self.tree.get("name", Path(self.scenario).stem))


def make_config(scenario: str | Path, planner: str | None, planner_options: dict | None, objective: str,
                sampler: str, seed: int, startup_trials: int = STARTUP_TRIALS) -> tuple[SearchConfig, Space]:
    """The checked configuration and search space (every check before any run)."""
    import optuna

    path = Path(scenario)
    if objective not in OBJECTIVES:
        raise SearchError(f"--objective {objective!r}: expected one of {', '.join(OBJECTIVES)}")
    if sampler not in SAMPLERS:
        raise SearchError(f"--sampler {sampler!r}: expected one of {', '.join(SAMPLERS)}")
    if sampler == "cmaes" and importlib.util.find_spec("cmaes") is None:
        raise SearchError("--sampler cmaes needs the cmaes package: pip install cmaes")
    sc = load_scenario(path)  # a bad file: ScenarioError, one line
    tree = read_yaml(path, ScenarioError)
    try:
        space = space_of(tree, path)
    except SpaceError as err:
        raise SearchError(str(err)) from None
    planner = planner or sc.planner.name
    if planner == "expert":
        raise SearchError("--planner expert: the expert is the reference every run is scored against, not a planner to search")
    options = dict(sc.planner.options) if planner == sc.planner.name else {}  # as cosim run merges them
    options.update(planner_options or {})
    built = make_planner(planner, options)  # an unknown planner or option: PlannerLoadError now, not per trial
    cfg = SearchConfig(str(path.resolve()), tree, planner, options, objective, sampler, int(seed), int(startup_trials),
                       optuna.__version__, expert_reference=objective == "nuplan" or hasattr(built, "set_reference"))
    return cfg, space


def make_sampler(name: str, seed: int, startup_trials: int = STARTUP_TRIALS):
    """The seeded optuna sampler: TPE (multivariate, constant liar for the batch's running
    trials), CMA-ES (choices and a single float go to a seeded random sampler: CMA-ES models two
    or more floats) or random."""
    import optuna

    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if name == "tpe":
        return optuna.samplers.TPESampler(seed=seed, n_startup_trials=startup_trials, multivariate=True,
                                          constant_liar=True)
    if name == "cmaes":
        return optuna.samplers.CmaEsSampler(seed=seed, n_startup_trials=startup_trials, warn_independent_sampling=False,
                                            independent_sampler=optuna.samplers.RandomSampler(seed=seed))
    raise SearchError(f"--sampler {name!r}: expected one of {', '.join(SAMPLERS)}")


def default_out(cfg: SearchConfig) -> Path:
    safe = cfg.planner.replace(":", "_").replace("/", "_")
    return Path("results/searches") / cfg.name / f"{safe}_{cfg.objective}_{cfg.sampler}_seed{cfg.seed}"


# ---- records --------------------------------------------------------------------------------
def trial_records(path: Path) -> list[dict]:
    """The trial records of a results.jsonl in trial order (the last line of each trial)."""
    return sorted((r for r in load_records(path) if isinstance(r.get("trial"), int)), key=lambda r: r["trial"])


def trial_yaml(cfg: SearchConfig, space: Space, values: dict, trial: int) -> str:
    """The scenario of one trial: the original tree with the drawn values fixed and the planner
    set (its other fields kept), with a header saying where it came from."""
    tree = fixed_tree(cfg.tree, space, values)
    tree["planner"] = {**(tree.get("planner") or {}), "name": cfg.planner, "options": dict(cfg.planner_options)}
    head = (f"# cosim search trial {trial} of {cfg.scenario} ({cfg.sampler}, seed {cfg.seed}, objective {cfg.objective}):\n"
            f"# its randomizable parameters fixed to the trial's values, the planner set. Rerun it with\n"
            f"#   cosim run THIS_FILE --planner {cfg.planner}\n")
    return head + yaml.safe_dump(tree, sort_keys=False)


def _task(cfg: SearchConfig, out: Path, trial: int, keep_logs: bool) -> dict:
    """A suite-style run task (cosim.suite.run_task) of one trial."""
    tid = trial_id(trial)
    overrides = {} if cfg.expert_reference else {"outputs": {"expert_reference": False}}
    return dict(kind="run", run_id=f"{cfg.name}/{tid}/{cfg.planner}", family=cfg.name, variant=None,
                scenario=str((out / "trials" / f"{tid}.yaml").resolve()), overrides=overrides, suite_seed=0,
                suite_dir=str(out.resolve()), cwd=os.getcwd(), keep_logs=keep_logs, planner=cfg.planner,
                planner_name=cfg.planner, planner_options=dict(cfg.planner_options), run_dir=f"runs/{tid}")


# ---- the search ---------------------------------------------------------------------------------
def run_search(scenario: str | Path, budget: int, planner: str | None = None, planner_options: dict | None = None,
               objective: str = "takeover", sampler: str = "tpe", seed: int = 0, workers: int = 1,
               backend: str = "local", address: str | None = None, out: Path | None = None, resume: bool = False,
               run_timeout_s: float = RUN_TIMEOUT_S, keep_logs: bool = False, startup_trials: int = STARTUP_TRIALS,
               threshold: float = THRESHOLD, baseline_random: bool = False, against: Path | None = None,
               progress: bool = True, report: bool = True) -> dict:
    """Run (or resume) a search, write search.json, the found scenarios and the report; returns
    the summary. ``baseline_random``: then the same budget with the random sampler and the same
    seed in ``OUT/baseline_random``, shown beside it; ``against``: another search folder to show."""
    if budget < 1:
        raise SearchError(f"--budget {budget}: expected an integer >= 1")
    if workers < 1:
        raise SearchError(f"--workers {workers}: expected an integer >= 1")
    if backend not in ("local", "ray"):
        raise SearchError(f"--backend {backend!r}: expected local or ray")
    cfg, space = make_config(scenario, planner, planner_options, objective, sampler, seed, startup_trials)
    others = []
    if against is not None:  # before any run: a bad folder must not cost the search its report
        others.append((f"against: {Path(against).name}", load_summary(Path(against), "--against")))
    out = Path(out) if out else default_out(cfg)
    summary = _locked(cfg, space, out, budget, workers, backend, address, resume, run_timeout_s, keep_logs,
                      threshold, progress)
    if baseline_random:
        base_cfg = replace(cfg, sampler="random")
        if progress:
            print(f"random baseline: {budget} trials, seed {seed}, in {out / BASELINE}", flush=True)
        base = _locked(base_cfg, space, out / BASELINE, budget, workers, backend, address, resume,
                       run_timeout_s, keep_logs, threshold, progress)
        if report:
            _report(out / BASELINE, base, [])
        others.insert(0, ("random baseline", base))
    if report:
        _report(out, summary, others)
    return dict(summary, folder=str(out))  # the folder is not in search.json: the file depends on the trials only


def load_summary(folder: Path, option: str) -> dict:
    path = folder / SUMMARY
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        raise SearchError(f"{option} {folder}: no {SUMMARY} (not a folder written by cosim search)") from None
    except (OSError, json.JSONDecodeError) as err:
        raise SearchError(f"{option} {path}: cannot read it ({err})") from None
    if not isinstance(data, dict) or "failure_curve" not in data:
        raise SearchError(f"{option} {path}: not a cosim search summary")
    return data


def _report(out: Path, summary: dict, others: list[tuple[str, dict]]) -> None:
    from cosim.search.report import write_search_report

    write_search_report(out, summary, trial_records(out / RESULTS), others)


def _locked(cfg: SearchConfig, space: Space, out: Path, budget: int, workers: int, backend: str,
            address: str | None, resume: bool, run_timeout_s: float, keep_logs: bool, threshold: float,
            progress: bool) -> dict:
    """One search with its folder locked (the suite's lock: one search or suite per folder)."""
    try:
        lock = FolderLock(out, holder="a search or suite")
    except SuiteError as err:
        raise SearchError(str(err)) from None
    try:
        return _search(cfg, space, out, budget, workers, backend, address, resume, run_timeout_s, keep_logs,
                       threshold, progress)
    finally:
        lock.release()


def _check_folder(cfg: SearchConfig, out: Path, resume: bool) -> None:
    """A fresh search needs an empty folder; a resumed one the same configuration."""
    held = sorted(p.name for p in out.iterdir() if p.name != LOCK)
    if held and not resume:
        raise SearchError(f"{out}: is not empty ({', '.join(held[:3])}{', ...' if len(held) > 3 else ''}); "
                          f"pass --resume to continue the search there, or --out elsewhere")
    saved = out / CONFIG
    if resume and saved.exists():
        before = yaml.safe_load(saved.read_text()) or {}
        keys = ("tree", "planner", "planner_options", "objective", "sampler", "seed", "startup_trials")
        diff = [k for k in keys if before.get(k) != cfg.as_dict()[k]]
        if diff:
            raise SearchError(f"{out}: was started with another {', '.join(diff)}; --resume needs the same scenario, "
                              f"planner, objective, sampler and seed")


def _search(cfg: SearchConfig, space: Space, out: Path, budget: int, workers: int, backend: str,
            address: str | None, resume: bool, run_timeout_s: float, keep_logs: bool, threshold: float,
            progress: bool) -> dict:
    import optuna

    _check_folder(cfg, out, resume)
    (out / CONFIG).write_text(yaml.safe_dump(cfg.as_dict(), sort_keys=False))
    (out / "trials").mkdir(exist_ok=True)
    previous = trial_records(out / RESULTS)
    if previous and previous[-1]["trial"] >= budget:
        raise SearchError(f"--budget {budget}: {out} holds {previous[-1]['trial'] + 1} trials already; "
                          f"pass that many or more")
    batches = {r["batch_start"]: r["batch_size"] for r in previous}
    recorded = {r["trial"]: r for r in previous if not is_retried(r)}
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(direction="minimize", sampler=make_sampler(cfg.sampler, cfg.seed, cfg.startup_trials))
    dists = space.optuna_distributions()
    log = ResultLog(out / RESULTS)
    t0 = time.monotonic()
    state = {"done": len(recorded)}
    if progress and recorded:
        print(f"resuming: replaying {len(recorded)} recorded trial(s)", flush=True)
    pool = WorkerPool(workers)  # one set of workers for every batch (started on the first run)
    try:
        n = 0
        while n < budget:
            size = min(batches.get(n, workers), budget - n)
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
                asked = [study.ask(dists) for _ in range(size)]
            results: dict[int, dict] = {}
            tasks, by_run = [], {}
            for i, trial in enumerate(asked):
                k = n + i
                x = {name: trial.params[name] for name in space.names}
                if k in recorded:
                    if recorded[k].get("x") != x:
                        raise SearchError(f"{out / RESULTS}: trial {k} was drawn with other values than the sampler "
                                          f"draws now (another optuna version?); start the search again in a new folder")
                    results[k] = recorded[k]
                    continue
                values = space.decode(x)
                (out / "trials" / f"{trial_id(k)}.yaml").write_text(trial_yaml(cfg, space, values, k))
                task = _task(cfg, out, k, keep_logs)
                tasks.append(task)
                by_run[task["run_id"]] = (k, x, values)

            def record(rec: dict) -> None:
                k, x, values = by_run[rec["run_id"]]
                outcome = evaluate(cfg.objective, rec)
                rec.update(trial=k, batch_start=n, batch_size=size, sampler=cfg.sampler, objective=cfg.objective,
                           params=values, x=x, value=outcome.value, margin=outcome.margin, failed=outcome.failed,
                           failure_reason=outcome.reason,
                           takeover_reasons=(rec.get("metrics") or {}).get("takeover_reasons", {}))
                log.append(rec)
                results[k] = rec
                state["done"] += 1
                if progress:
                    print(progress_line(rec, state["done"], budget, time.monotonic() - t0), flush=True)

            if tasks:
                if backend == "ray":
                    run_ray(tasks, workers, run_timeout_s, record, address)
                else:
                    pool.run(tasks, run_timeout_s, record)
            for i, trial in enumerate(asked):  # told in trial order, whichever finished first
                value = results[n + i].get("value")
                if value is None:
                    study.tell(trial, state=optuna.trial.TrialState.FAIL)
                else:
                    study.tell(trial, float(value))
            n += size
    finally:
        pool.close()
        log.close()
    records = [r for r in trial_records(out / RESULTS) if r["trial"] < budget]
    summary = summarize(cfg, space, records, budget, threshold)
    _write_found(out, summary)
    (out / SUMMARY).write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def progress_line(rec: dict, done: int, total: int, elapsed_s: float) -> str:
    """``[done/total] t0003 ok value -2.100 FAILED (ttc) in 4.1 s (15 s elapsed)``."""
    value = "-" if rec.get("value") is None else f"{rec['value']:.3f}"
    tail = f" FAILED ({rec['failure_reason']})" if rec.get("failed") else ""
    if rec.get("status") == "error":
        tail += f" ERROR {rec.get('error')}"
    return (f"[{done}/{total}] {trial_id(rec['trial'])} value {value}{tail} in {rec.get('wall_s', 0.0):.1f} s "
            f"({elapsed_s:.0f} s elapsed)")


# ---- summary and found scenarios -------------------------------------------------------------
def summarize(cfg: SearchConfig, space: Space, records: list[dict], budget: int, threshold: float = THRESHOLD) -> dict:
    """search.json: a function of the configuration and the records only (no wall times), so
    the same search, uninterrupted or resumed, gives the same file."""
    records = sorted(records, key=lambda r: r["trial"])
    failed = [r for r in records if r.get("failed")]
    distinct = dedupe(space, [(r["trial"], r["failure_reason"], r["params"]) for r in failed], threshold)
    group_of = {m: d.id for d in distinct for m in d.members}
    by_trial = {r["trial"]: r for r in records}
    fail_curve, distinct_curve, seen = [], [], set()
    for r in records:
        fail_curve.append((fail_curve[-1] if fail_curve else 0) + bool(r.get("failed")))
        if r.get("failed"):
            seen.add(group_of[r["trial"]])
        distinct_curve.append(len(seen))
    told = [r for r in records if r.get("value") is not None]
    best = min(told, key=lambda r: (r["value"], r["trial"])) if told else None
    return {
        "scenario": cfg.name, "scenario_file": cfg.scenario, "planner": cfg.planner,
        "planner_options": cfg.planner_options, "objective": cfg.objective, "sampler": cfg.sampler,
        "seed": cfg.seed, "startup_trials": cfg.startup_trials, "optuna": cfg.optuna,
        "parameters": [_param_entry(p) for p in space.params],
        "budget": budget, "trials": len(records),
        "errors": sum(r.get("value") is None for r in records),
        "failures": len(failed), "distinct_failures": len(distinct), "dedupe_threshold": threshold,
        "failure_reasons": {k: sum(r["failure_reason"] == k for r in failed) for k in sorted({r["failure_reason"] for r in failed})},
        "best": None if best is None else {"trial": best["trial"], "value": best["value"], "failed": best["failed"],
                                           "params": best["params"]},
        "failure_curve": fail_curve, "distinct_curve": distinct_curve,
        "distinct": [{"id": d.id, "trial": d.trial, "reason": d.reason, "value": by_trial[d.trial]["value"],
                      "members": list(d.members), "params": by_trial[d.trial]["params"],
                      "yaml": f"found/{d.id}.yaml"} for d in distinct],
        "failed_trials": [{"trial": r["trial"], "reason": r["failure_reason"], "value": r["value"],
                           "distinct": group_of[r["trial"]], "yaml": f"found/{trial_id(r['trial'])}.yaml"} for r in failed],
    }


def _param_entry(p) -> dict:
    entry = {"name": p.name, "kind": p.kind, "bounds": p.bounds_text()}
    return dict(entry, options=list(p.options)) if p.categorical else dict(entry, low=p.low, high=p.high)


def _write_found(out: Path, summary: dict) -> None:
    """``found/t<n>.yaml`` for every failed trial: its trial scenario (what ran), under a line
    saying how it failed."""
    found = out / "found"
    found.mkdir(exist_ok=True)
    distinct = {d["trial"]: d["id"] for d in summary["distinct"]}
    for f in summary["failed_trials"]:
        tid = trial_id(f["trial"])
        rep = "its distinct failure's representative" if f["trial"] in distinct else f"the same failure as {f['distinct']}"
        text = (out / "trials" / f"{tid}.yaml").read_text()
        dest = found / f"{tid}.yaml"
        tmp = dest.with_suffix(".tmp")
        tmp.write_text(f"# failure: {f['reason']} (objective value {f['value']}); {rep}\n" + text)
        tmp.replace(dest)

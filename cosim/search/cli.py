"""The ``cosim search`` sub-command (added to cosim's parser by ``add_search_parser``)."""
from __future__ import annotations

import argparse
from pathlib import Path

from driveirl.argtypes import int_at_least, json_object

OBJECTIVE_CHOICES = ("min_ttc", "min_gap", "max_decel", "nuplan", "takeover")  # cosim.search.objective.OBJECTIVES
SAMPLER_CHOICES = ("tpe", "cmaes", "random")  # cosim.search.search.SAMPLERS (not imported: optuna loads late)


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = None
    if value is None or not value > 0:
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}")
    return value


def add_search_parser(sub) -> None:
    s = sub.add_parser("search", help="falsification search: the scenario's randomizable parameters where a planner fails")
    s.add_argument("scenario", help="scenario YAML with randomizable parameters ({uniform|normal|choice} values)")
    s.add_argument("--planner", help="the planner searched (default: the scenario's)")
    s.add_argument("--planner-options", type=json_object, metavar="JSON", help="planner options as a JSON object")
    s.add_argument("--budget", type=int_at_least(1), required=True, help="number of trials (runs)")
    s.add_argument("--objective", choices=OBJECTIVE_CHOICES, default="takeover",
                   help="the robustness margin minimized (default takeover; see docs/search.md)")
    s.add_argument("--sampler", choices=SAMPLER_CHOICES, default="tpe", help="optuna sampler (default tpe)")
    s.add_argument("--seed", type=int, default=0, help="sampler seed (default 0)")
    s.add_argument("--startup-trials", type=int_at_least(1), default=5,
                   help="random trials before TPE / CMA-ES model the results (default 5)")
    s.add_argument("--workers", type=int_at_least(1), default=1,
                   help="trials run in parallel: the batch size of the ask-and-tell loop (default 1)")
    s.add_argument("--backend", choices=("local", "ray"), default="local", help="local worker processes (default) or Ray")
    s.add_argument("--address", help="Ray cluster address (with --backend ray; default: a local Ray)")
    s.add_argument("--out", help="search folder (default results/searches/<scenario>/<planner>_<objective>_<sampler>_seed<S>)")
    s.add_argument("--resume", action="store_true", help="continue the search in --out: replay its recorded trials, then go on")
    s.add_argument("--baseline-random", action="store_true",
                   help="then run the same budget with the random sampler and the same seed (OUT/baseline_random), shown beside it")
    s.add_argument("--against", help="another search folder to show beside this one in the report")
    s.add_argument("--dedupe-distance", type=_positive_float, default=0.1,
                   help="normalised parameter distance below which failures of one reason are the same (default 0.1)")
    s.add_argument("--run-timeout", type=_positive_float, default=900.0, help="wall seconds of one run (default 900)")
    s.add_argument("--keep-logs", action="store_true", help="keep each trial's log.npz (runs/<trial>/)")
    s.set_defaults(func=_cmd_search)


def _cmd_search(args) -> int:
    from cosim.cli import check_writable_dir
    from cosim.search.search import run_search

    out = Path(args.out) if args.out else None
    if out is not None:
        check_writable_dir(out, "--out")
    summary = run_search(args.scenario, args.budget, planner=args.planner, planner_options=args.planner_options,
                         objective=args.objective, sampler=args.sampler, seed=args.seed, workers=args.workers,
                         backend=args.backend, address=args.address, out=out, resume=args.resume,
                         run_timeout_s=args.run_timeout, keep_logs=args.keep_logs, startup_trials=args.startup_trials, threshold=args.dedupe_distance,
                         baseline_random=args.baseline_random, against=Path(args.against) if args.against else None)
    print(summary_text(summary))
    return 0


def summary_text(summary: dict) -> str:
    """The closing lines: trials, failures, distinct failures, best value, the found scenarios."""
    best = summary.get("best") or {}
    lines = [f"{summary['trials']} trials of {summary['scenario']} x {summary['planner']} ({summary['sampler']}, "
             f"seed {summary['seed']}, objective {summary['objective']}): {summary['failures']} failure(s), "
             f"{summary['distinct_failures']} distinct; best value {best.get('value', '-')} (trial {best.get('trial', '-')})"]
    lines += [f"  {d['id']}  {d['reason']:<16} x{len(d['members'])}  {d['yaml']}" for d in summary["distinct"]]
    if summary.get("folder"):
        lines.append(f"wrote {summary['folder']}")
    return "\n".join(lines)

"""`cosim` command line. Exit codes: 0 run completed (takeovers are results), 2 bad input
(one line naming the file and field), 1 internal failure."""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

from driveirl.argtypes import OneLineParser, int_at_least, json_object
from driveirl.registry import BUILTIN


class UsageError(Exception):
    pass


def check_writable_dir(path: Path, what: str) -> None:
    """``path`` is, or can be made, a folder this process can write into (probed with a
    temporary file, so a read-only mount or folder is found before any simulation); no folder
    is created here."""
    if path.exists() and not path.is_dir():
        raise UsageError(f"{what} {path}: is a file, expected a folder")
    probe = path
    while not probe.exists():
        probe = probe.parent
    if not probe.is_dir():
        raise UsageError(f"{what} {path}: {probe} is a file, expected a folder")
    try:
        tempfile.TemporaryFile(dir=probe).close()
    except OSError as err:
        raise UsageError(f"{what} {path}: cannot write into {probe} ({err.strerror})") from None


def check_display() -> None:
    """sumo-gui needs a display: on Linux without DISPLAY or WAYLAND_DISPLAY, fail now instead
    of sumo-gui's socket retries (16 s of warnings, then exit 1)."""
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise UsageError("--gui: no display (DISPLAY and WAYLAND_DISPLAY are unset); on a headless machine "
                         "run it under xvfb-run -a")


def _cmd_run(args) -> int:
    from cosim.run import ProgressLine, default_out_dir, run_scenario, summary_table
    from cosim.scenarios.schema import load_scenario

    overrides = {}
    if args.seed is not None:
        overrides["seed"] = args.seed
    if args.duration is not None:
        overrides["duration_s"] = args.duration
    if args.no_replay:
        overrides["outputs"] = {"replay": False}
    if args.gui:
        check_display()
    sc = load_scenario(args.scenario, overrides, variant=args.variant)
    planner = args.planner or sc.planner.name
    options = dict(sc.planner.options) if planner == sc.planner.name else {}
    options.update(args.planner_options or {})
    if args.no_safety_filter:
        if planner != "driveirl":
            raise UsageError("--no-safety-filter applies to --planner driveirl only")
        options["safety_filter"] = False
    out_dir = Path(args.out) if args.out else (Path(sc.outputs.dir) if sc.outputs.dir else default_out_dir(sc, planner))
    check_writable_dir(out_dir, "--out" if args.out else "the run folder")
    segments = None
    if args.segments or any(v is not None for v in (args.segment_length, args.segment_spacing, args.max_segments)):
        from cosim.segments import SegmentError, SegmentOptions, segment_starts

        given = {"length_s": args.segment_length, "spacing_s": args.segment_spacing,
                 "max_segments": args.max_segments}
        segments = SegmentOptions(**{k: v for k, v in given.items() if v is not None})
        try:
            segment_starts(sc.duration_s, segments)
        except SegmentError as err:
            raise UsageError(f"--segments: {err}") from None
    record = run_scenario(sc, planner, options, out_dir, gui=args.gui, progress=ProgressLine(), segments=segments)
    print(summary_table(record))
    print(f"wrote {out_dir}")
    return 0


def _cmd_record(args) -> int:
    from cosim.record import record

    index = record(args.config, out=args.out, workers=args.workers)
    print(f"recorded {index['total_runs']} runs, {index['total_windows']} windows "
          f"({index['wall_s']} s); tags {index['tag_counts']}")
    return 0


def _cmd_report(args) -> int:
    from cosim.reports.run_report import ReportInputError, regenerate

    run_dir = Path(args.run_dir)
    for name in ("metrics.json", "log.npz"):
        if not (run_dir / name).exists():
            raise UsageError(f"{run_dir}: no {name} (not a run folder written by cosim run)")
    try:
        files = regenerate(run_dir, replay=not args.no_replay)
    except ReportInputError as err:
        raise UsageError(str(err)) from None
    print(f"wrote {files['html']}")
    return 0


def _cmd_export(args) -> int:
    from cosim.export import ExportError, parquet_module, read_log, write_tables

    run_dir = Path(args.run_dir)
    out = Path(args.out) if args.out else run_dir / "export"
    try:
        if args.format == "parquet":
            parquet_module()
        log = read_log(run_dir)
        check_writable_dir(out, "--out" if args.out else "the export folder")
        paths = write_tables(log, args.format, out)
    except ExportError as err:
        raise UsageError(str(err)) from None
    print(f"wrote {', '.join(p.name for p in paths.values())} into {out}")
    return 0


def _cmd_suite(args) -> int:
    from cosim.suite import run_suite

    summary = run_suite(args.suite, out=Path(args.out) if args.out else None, workers=args.workers,
                        backend=args.backend, address=args.address, resume=args.resume,
                        previous=Path(args.compare) if args.compare else None)
    print(suite_table(summary))
    errors = summary.get("errors", [])
    if errors and args.fail_on_error:
        print(f"cosim: {len(errors)} run(s) ended in an error", file=sys.stderr)
        return 1
    return 0


def _cmd_bench_suite(args) -> int:
    import json
    import tempfile

    from cosim.suite import bench_suite

    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="cosim_bench_suite_"))
    rows = bench_suite(args.suite, args.workers, out)
    for r in rows:
        print(json.dumps(r))
    return 0


def suite_table(summary: dict) -> str:
    """The per-planner table of the suite report (same quantities, same labels: docs/suite_report.md)."""
    rows = [("planner", "runs", "errors", "autonomous km", "takeovers", "per 100 km", "collision rate", "nuPlan")]
    planners = summary.get("planners", {})
    for name in summary.get("ranking") or sorted(planners):  # safest first (takeover rate, then collisions)
        g = planners[name]
        rows.append((name, str(g.get("runs")), str(g.get("error_runs")), f"{g.get('autonomous_km') or 0:.2f}",
                     str(g.get("takeovers")), _num((g.get("takeovers_per_100km") or {}).get("value")),
                     _num((g.get("collision_rate") or {}).get("value")), _num(g.get("mean_nuplan_score"))))
    w = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return "\n".join("  ".join(c.ljust(w[i]) for i, c in enumerate(r)) for r in rows)


def _num(v) -> str:
    return "-" if v is None else f"{v:.3g}"


def _cmd_networks(args) -> int:
    from cosim.sumo.networks import build_all

    for path in build_all():
        print(f"built {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="cosim", description="closed-loop SUMO co-simulation for the DriveIRL planner")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run one scenario in closed loop and print its metrics")
    r.add_argument("scenario", help="scenario YAML file")
    r.add_argument("--planner", help=f"{' | '.join((*BUILTIN, 'expert'))} | module:Class (default: the scenario's)")
    r.add_argument("--planner-options", type=json_object, metavar="JSON",
                   help="planner options as a JSON object, e.g. '{\"safety_filter\": false}' (merged over the "
                        "scenario's options when the planner is the scenario's)")
    r.add_argument("--variant", type=int_at_least(0), help="draw the randomizable parameters of variant N (default: their defaults)")
    r.add_argument("--seed", type=int, help="override the scenario seed")
    r.add_argument("--duration", type=float, help="override duration_s [s]")
    r.add_argument("--no-safety-filter", action="store_true", help="DriveIRL without its safety filter")
    r.add_argument("--out", help="output folder (default results/runs/<scenario>/<timestamp>_<planner>_seed<N>)")
    r.add_argument("--gui", action="store_true", help="show the run in sumo-gui (socket TraCI)")
    r.add_argument("--no-replay", action="store_true", help="skip the report's interactive replay (the page without its map and plots)")
    r.add_argument("--segments", action="store_true",
                   help="also the segment L2 (nuPlan's 15 s closed-loop segments from the expert's states): "
                        "segments.json, the figure printed (docs/metrics.md)")
    r.add_argument("--segment-length", type=float, metavar="S", help="segment length [s] (default 15; implies --segments)")
    r.add_argument("--segment-spacing", type=float, metavar="S",
                   help="between segment starts [s] (default 15; implies --segments)")
    r.add_argument("--max-segments", type=int, metavar="N",
                   help="at most N segments, evenly spread over the run (default all; implies --segments)")
    r.set_defaults(func=_cmd_run)
    rc = sub.add_parser("record", help="record SUMO-expert demonstrations (scenarios/record/*.yaml)")
    rc.add_argument("config", help="record config YAML, e.g. scenarios/record/record_default.yaml")
    rc.add_argument("--out", help="dataset folder (default: the config's out, results/cache/demos/sumo_expert)")
    rc.add_argument("--workers", type=int_at_least(1), help="parallel SUMO processes (default: the config's, 2)")
    rc.set_defaults(func=_cmd_record)
    rp = sub.add_parser("report", help="(re)write the report of a run folder: report.md, report.html (interactive replay), figures")
    rp.add_argument("run_dir", help="a folder written by cosim run")
    rp.add_argument("--no-replay", action="store_true", help="skip the interactive replay")
    rp.set_defaults(func=_cmd_report)
    ex = sub.add_parser("export", help="a run folder's per-step log as CSV or Parquet tables (ego, agents, plan, ...)")
    ex.add_argument("run_dir", help="a folder written by cosim run (with its log.npz)")
    ex.add_argument("--format", choices=("csv", "parquet"), default="csv", help="csv (default) or parquet (needs pyarrow)")
    ex.add_argument("--out", help="output folder (default RUN_DIR/export)")
    ex.set_defaults(func=_cmd_export)
    su = sub.add_parser("suite", help="run a stress suite (scenarios/suites/*.yaml) and write its takeover-rate report")
    su.add_argument("suite", help="suite YAML, e.g. scenarios/suites/smoke.yaml")
    su.add_argument("--out", help="suite folder (default results/suites/<name>)")
    su.add_argument("--workers", type=int_at_least(1), help="parallel runs (default: the suite's)")
    su.add_argument("--backend", choices=("local", "ray"), default="local", help="local worker processes (default) or Ray")
    su.add_argument("--address", help="Ray cluster address (with --backend ray; default: a local Ray)")
    su.add_argument("--resume", action="store_true", help="finish an interrupted suite: skip the runs already in results.jsonl")
    su.add_argument("--compare", help="a previous suite's summary.json: flag significant regressions")
    su.add_argument("--fail-on-error", action="store_true", help="exit 1 when any run ended in an error (CI)")
    su.set_defaults(func=_cmd_suite)
    bs = sub.add_parser("bench-suite", help="suite throughput (simulated s per wall s) with 1 and 2 workers")
    bs.add_argument("suite", help="suite YAML, e.g. scenarios/suites/smoke.yaml")
    bs.add_argument("--workers", type=int_at_least(1), nargs="+", default=[1, 2], help="worker counts to time (default: 1 2)")
    bs.add_argument("--out", help="scratch folder (default: a new temporary folder)")
    bs.set_defaults(func=_cmd_bench_suite)
    n = sub.add_parser("networks", help="network tools")
    nsub = n.add_subparsers(dest="networks_command", required=True)
    b = nsub.add_parser("build", help="rebuild every network from its plain-XML sources")
    b.set_defaults(func=_cmd_networks)
    from cosim.calibration import add_calibrate_parser

    add_calibrate_parser(sub)
    from cosim.search.cli import add_search_parser

    add_search_parser(sub)
    from cosim.highway_cf import add_highway_cf_parser

    add_highway_cf_parser(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    from cosim.scenarios.schema import ScenarioError
    from cosim.sumo.backend import SimulatorStartError
    from cosim.sumo.mapping import RouteError
    from cosim.record import RecordConfigError
    from cosim.suite import SuiteError
    from driveirl.registry import PlannerLoadError

    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (ScenarioError, SuiteError) as err:
        print(f"cosim: error: {err}", file=sys.stderr)
        return 2
    except (RouteError, PlannerLoadError, UsageError, RecordConfigError) as err:
        where = f"{args.scenario}: " if getattr(args, "scenario", None) else ""
        print(f"cosim: error: {where}{err}", file=sys.stderr)
        return 2
    except SimulatorStartError as err:
        print(f"cosim: error: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())

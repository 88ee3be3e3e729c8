"""The paper's evaluation tables, rerun in closed loop (``driveirl experiment NAME``, issue 7).

An experiment file (``driveirl/evaluation/experiments/NAME.yaml``) lists the rows of one table. A row is

* a trained variant: ``train`` = overrides of the experiment's base training config
  (``driveirl train`` in-process; the checkpoint is cached under
  ``results/experiments/models/<config hash>.pt``, so rows shared by several tables, e.g. the
  ablation base, train once), evaluated as the ``driveirl`` planner with that checkpoint;
* a given checkpoint: ``checkpoint`` (``default`` = the shipped model);
* another planner: ``planner: {name: idm | constant_speed | expert | module:Class}``;

plus planner ``options`` (e.g. ``safety_filter: false``). Every row's planner runs the
experiment's closed-loop test ``suite`` (families x variants of strip scenarios, its planners
replaced by the row's) through ``cosim suite`` in a subprocess - this package never imports
SUMO - into ``results/experiments/evals/<suite>/<planner hash>/``, shared by every table that
evaluates the same planner on the same suite; the expert references are shared too. With
``eval_cf`` the row is also replayed on NGSIM pairs (:mod:`driveirl.evaluation.carfollow`).

Columns (the paper's): Safety, Comfort, Progress (means of the per-run category scores),
L2 with yaw [m] (mean over runs of the run's average L2 + 2.5 |yaw error| to the expert run),
Collision and Tailgate (fraction of runs), plus takeovers per 100 km (95 % Poisson interval)
and the nuPlan score, and, where the suite says ``segments: true``, the segment L2 with yaw
(mean over runs of nuPlan's 15 s segment L2, docs/metrics.md); trained rows add val NLL /
top-1 and the open-loop test L2 with yaw of the chosen candidate. ``kind: per_tag`` tables report the open-loop test L2 with yaw per scenario
tag; ``kind: trajectory_set`` the appendix A.1 check (expert, its projection, the model).

Outputs: ``results/experiments/NAME/table.json`` and ``table.md``, and
``results/paper_tables.md`` rebuilt from every table present (with the paper's numbers, the
commands, seeds and the CPU time each row took).
"""
from __future__ import annotations

import hashlib
import json
import resource
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from driveirl.yamlfile import read_mapping

EXPERIMENTS_DIR = Path(__file__).resolve().parent / "experiments"
RESULTS = Path("results/experiments")
TABLES_MD = Path("results/paper_tables.md")
COLUMNS = ("Safety", "Comfort", "Progress", "L2 (w/ yaw) [m]", "Collision", "Tailgate")
SEGMENT_L2 = "Segment L2 (w/ yaw) [m]"  # nuPlan's 15 s segments from the expert's states (suites with segments: true)
KINDS = ("closed_loop", "per_tag", "trajectory_set")
TAG_COLUMNS = ("all", "straight", "right", "left", "stopped", "slow", "intersection", "close", "asv")


class ExperimentError(ValueError):
    """A bad experiment file; the message is one line naming the file and field."""


@dataclass(frozen=True)
class Row:
    label: str
    train: dict | None = None  # overrides of the base training config (a trained row)
    checkpoint: str | None = None  # 'default' | a path
    planner: dict | None = None  # {name, options} of a non-DriveIRL planner
    options: dict = field(default_factory=dict)  # planner options (merged)


@dataclass(frozen=True)
class Experiment:
    name: str
    title: str
    path: Path
    kind: str = "closed_loop"
    train_config: str | None = None  # base training config of the trained rows
    suite: str | None = None  # closed-loop test suite
    eval_cf: dict | None = None  # {split, limit} of the NGSIM replay
    rows: tuple[Row, ...] = ()
    paper: dict = field(default_factory=dict)  # label -> the paper's numbers (its own columns)
    paper_columns: tuple[str, ...] = COLUMNS
    notes: str = ""


def experiment_path(name: str) -> Path:
    p = Path(name)
    if p.suffix in (".yaml", ".yml"):
        return p
    return EXPERIMENTS_DIR / f"{name}.yaml"


def load_experiment(name: str) -> Experiment:
    path = experiment_path(name)
    d = read_mapping(path, ExperimentError, missing_hint=f" (experiments: {', '.join(list_experiments())})")
    known = {"name", "title", "kind", "train_config", "suite", "eval_cf", "rows", "paper", "paper_columns", "notes"}
    bad = sorted(set(d) - known)
    if bad:
        raise ExperimentError(f"{path}: field '{bad[0]}': unknown key")
    kind = d.get("kind", "closed_loop")
    if kind not in KINDS:
        raise ExperimentError(f"{path}: field 'kind': expected one of {list(KINDS)}, got {kind!r}")
    rows = []
    if not isinstance(d.get("rows"), list) or not d["rows"]:
        raise ExperimentError(f"{path}: field 'rows': expected a non-empty list")
    for i, r in enumerate(d["rows"]):
        if not isinstance(r, dict) or "label" not in r:
            raise ExperimentError(f"{path}: field 'rows.{i}': expected a mapping with a 'label'")
        extra = sorted(set(r) - {"label", "train", "checkpoint", "planner", "options"})
        if extra:
            raise ExperimentError(f"{path}: field 'rows.{i}.{extra[0]}': unknown key")
        if sum(k in r for k in ("train", "checkpoint", "planner")) != 1:
            raise ExperimentError(f"{path}: field 'rows.{i}': give exactly one of train, checkpoint, planner")
        if "train" in r and not d.get("train_config"):
            raise ExperimentError(f"{path}: field 'train_config': required by the trained row {r['label']!r}")
        if "planner" in r and not (isinstance(r["planner"], dict) and "name" in r["planner"]):
            raise ExperimentError(f"{path}: field 'rows.{i}.planner': expected {{name: ..., options: {{..}}}}")
        rows.append(Row(label=str(r["label"]), train=(r.get("train") or {}) if "train" in r else None,
                        checkpoint=r.get("checkpoint"), planner=r.get("planner"), options=dict(r.get("options") or {})))
    if kind == "closed_loop" and not d.get("suite"):
        raise ExperimentError(f"{path}: field 'suite': required for a closed_loop table")
    if kind != "closed_loop" and any(r.train is None for r in rows):
        raise ExperimentError(f"{path}: field 'rows': a {kind} table has trained rows only")
    return Experiment(name=str(d.get("name", path.stem)), title=str(d.get("title", path.stem)), path=path,
                      kind=kind, train_config=d.get("train_config"), suite=d.get("suite"), eval_cf=d.get("eval_cf"),
                      rows=tuple(rows), paper=dict(d.get("paper") or {}),
                      paper_columns=tuple(d.get("paper_columns") or COLUMNS), notes=str(d.get("notes", "")).strip())


def list_experiments() -> list[str]:
    return sorted(p.stem for p in EXPERIMENTS_DIR.glob("*.yaml"))


def _hash(obj) -> str:
    return hashlib.sha256(json.dumps(obj, sort_keys=True, default=str).encode()).hexdigest()[:12]


def _file_sha(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _cpu_children() -> float:
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def _cpu_self() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


# ---- training ---------------------------------------------------------------------------------
def train_row(exp: Experiment, row: Row, root: Path = RESULTS, log=print) -> tuple[Path, dict]:
    """The row's checkpoint (trained unless cached) and its training costs."""
    from driveirl.learning.config import TrainConfig
    from driveirl.learning.train import train

    cfg = TrainConfig.load(exp.train_config, {**row.train, "out": ""})
    key = {k: v for k, v in json.loads(json.dumps(cfg.__dict__, default=str)).items()
           if k not in ("out", "progress", "note", "name", "workers", "cache_dir")}
    out = root / "models" / f"{_hash(key)}.pt"
    info_p = out.with_suffix(".json")
    if out.exists() and info_p.exists():
        return out, json.loads(info_p.read_text())
    log(f"[{exp.name}] training {row.label!r} -> {out}")
    wall0, cpu0, cpuc0 = time.perf_counter(), _cpu_self(), _cpu_children()
    res = train(TrainConfig.load(exp.train_config, {**row.train, "out": str(out), "progress": False,
                                                    "name": row.label}), log=lambda *a: None)
    info = {"label": row.label, "train_config": exp.train_config, "overrides": row.train,
            "config_hash": out.stem, "wall_s": round(time.perf_counter() - wall0, 1),
            "cpu_s": round(_cpu_self() - cpu0 + _cpu_children() - cpuc0, 1),
            "timings": res["timings"], "val": res["metrics"][-1], "test": res["test"],
            "dataset": {k: v for k, v in res["stats"].items() if k != "per_source"}}
    info_p.write_text(json.dumps(info, indent=1, default=float))
    return out, info


# ---- closed-loop evaluation -------------------------------------------------------------------
def row_planner(row: Row, checkpoint: Path | None) -> tuple[str, dict]:
    if row.planner is not None:
        return str(row.planner["name"]), {**dict(row.planner.get("options") or {}), **row.options}
    opts = dict(row.options)
    if checkpoint is not None:
        opts["checkpoint"] = str(checkpoint)
    return "driveirl", opts


def _planner_key(name: str, options: dict) -> str:
    opts = dict(options)
    if "checkpoint" in opts:  # the same weights under another path are the same planner
        opts["checkpoint"] = _file_sha(Path(opts["checkpoint"]))
    return f"{name.replace(':', '_')}_{_hash([name, opts])}"


def _cosim() -> list[str]:
    return [sys.executable, "-m", "cosim.cli"]


def evaluate_suite(exp: Experiment, name: str, options: dict, root: Path = RESULTS, log=print) -> tuple[dict, dict]:
    """(the planner's summary.json block, eval costs) on the experiment's test suite."""
    suite_p = Path(exp.suite)
    suite = yaml.safe_load(suite_p.read_text())
    folder = root / "evals" / suite_p.stem / _planner_key(name, options)
    summary_p, cost_p = folder / "summary.json", folder / "cost.json"
    if summary_p.exists() and cost_p.exists():
        return _planner_block(json.loads(summary_p.read_text())), json.loads(cost_p.read_text())
    for fam in suite["families"]:  # absolute scenario paths: the suite file moves
        p = Path(fam["scenario"])
        fam["scenario"] = str((suite_p.parent / p).resolve() if (suite_p.parent / p).exists() else p.resolve())
    suite["planners"] = [{"name": name, "label": "row", "options": options}]
    suite["name"] = f"{suite.get('name', suite_p.stem)}_{folder.name}"
    folder.mkdir(parents=True, exist_ok=True)
    own = folder / "row_suite.yaml"  # (cosim suite writes its resolved copy to suite.yaml)
    text = yaml.safe_dump(suite, sort_keys=True)
    resume = own.exists() and own.read_text() == text and (folder / "results.jsonl").exists()
    own.write_text(text)
    shared = root / "evals" / suite_p.stem / "_expert_cache"
    shared.mkdir(parents=True, exist_ok=True)
    link = folder / "cache" / "expert"
    if not link.exists():
        link.parent.mkdir(parents=True, exist_ok=True)
        link.symlink_to(shared.resolve())
    resumed = len((folder / "results.jsonl").read_text().splitlines()) if resume else 0
    cmd = _cosim() + ["suite", str(own), "--out", str(folder)] + (["--resume"] if resume else [])
    log(f"[{exp.name}] evaluating {name} {options} on {suite_p.name} -> {folder}")
    wall0, cpu0 = time.perf_counter(), _cpu_children()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    (folder / "suite_stdout.txt").write_text(proc.stdout)
    if proc.returncode not in (0,) or not summary_p.exists():
        raise RuntimeError(f"cosim suite failed for {name} (exit {proc.returncode}): "
                           f"{proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else ''}; see {folder}/suite_stdout.txt")
    cost = {"wall_s": round(time.perf_counter() - wall0, 1), "cpu_s": round(_cpu_children() - cpu0, 1),
            "resumed_runs": resumed, "command": " ".join(cmd[2:])}  # runs an interrupted pass did: not timed
    cost_p.write_text(json.dumps(cost))
    return _planner_block(json.loads(summary_p.read_text())), cost


def _planner_block(summary: dict) -> dict:
    g = summary["planners"]["row"]
    v = lambda x: x.get("value") if isinstance(x, dict) else x
    return {"Safety": g["mean_safety"], "Comfort": g["mean_comfort"], "Progress": g["mean_progress"],
            "L2 (w/ yaw) [m]": g["mean_l2_yaw_m"], SEGMENT_L2: g.get("mean_segment_l2_yaw_m"),
            "Collision": v(g["collision_rate"]),
            "Tailgate": v(g["tailgate_rate"]), "takeovers": g["takeovers"], "autonomous_km": g["autonomous_km"],
            "takeovers_per_100km": g["takeovers_per_100km"], "nuplan": g["mean_nuplan_score"],
            "runs": g["runs"], "error_runs": g["error_runs"], "takeover_reasons": g["takeover_reasons"],
            "families": {f: {"L2 (w/ yaw) [m]": fg["mean_l2_yaw_m"], SEGMENT_L2: fg.get("mean_segment_l2_yaw_m"),
                             "takeovers": fg["takeovers"],
                             "Safety": fg["mean_safety"]} for f, fg in summary["families"]["row"].items()}}


def evaluate_cf(exp: Experiment, name: str, options: dict, root: Path = RESULTS) -> dict:
    from driveirl.evaluation.carfollow import evaluate
    from driveirl.learning.data.ngsim import load_pairs, select_split

    cfg = exp.eval_cf or {}
    folder = root / "evals" / f"cf_{cfg.get('split', 'irl-val')}_{cfg.get('limit')}"
    out = folder / f"{_planner_key(name, options)}.json"
    if out.exists():
        return json.loads(out.read_text())
    pairs = select_split(load_pairs(None), cfg.get("split", "irl-val"), seed=int(cfg.get("split_seed", 0)))
    if cfg.get("limit"):
        pairs = pairs[: int(cfg["limit"])]
    t0, c0 = time.perf_counter(), _cpu_self() + _cpu_children()
    s = evaluate(pairs, name, options, workers=int(cfg.get("workers", 2)))
    res = {k: s[k] for k in ("n_pairs", "spacing_rmse_mean_m", "speed_rmse_mean_mps", "collision_free_frac", "min_gap_m")}
    res.update(wall_s=round(time.perf_counter() - t0, 1), cpu_s=round(_cpu_self() + _cpu_children() - c0, 1),
               split=cfg.get("split", "irl-val"))
    folder.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res))
    return res


# ---- one experiment ---------------------------------------------------------------------------
def row_checkpoint(row: Row) -> Path:
    """The checkpoint of a ``checkpoint:`` row ("default": the shipped one)."""
    from driveirl.planning.checkpoint import default_checkpoint_path

    return default_checkpoint_path() if row.checkpoint == "default" else Path(row.checkpoint)


def check_rows(exp: Experiment) -> None:
    """The base training config, every row's overrides and every row's planner with its options,
    before any work: ``ExperimentError`` naming the file and row, not a traceback after the rows
    before it were trained and run."""
    from driveirl.registry import PlannerLoadError, make_planner
    from driveirl.learning.config import ConfigError, TrainConfig

    if exp.train_config:
        try:
            TrainConfig.load(exp.train_config)
        except ConfigError as err:
            raise ExperimentError(f"{exp.path}: field 'train_config': {err}") from None
    for i, row in enumerate(exp.rows):
        try:
            if row.train is not None:
                TrainConfig.load(exp.train_config, row.train)
            name, opts = row_planner(row, row_checkpoint(row) if row.checkpoint is not None else None)
            if exp.kind == "closed_loop" and name != "expert":
                make_planner(name, opts)  # a trained row: its options, with the shipped weights
        except (ConfigError, PlannerLoadError) as err:
            raise ExperimentError(f"{exp.path}: field 'rows.{i}': {err}") from None


def run_experiment(name: str, root: Path = RESULTS, tables: Path = TABLES_MD, log=print) -> dict:
    exp = load_experiment(name)
    check_rows(exp)
    rows = []
    for row in exp.rows:
        rec: dict = {"label": row.label}
        ckpt = None
        if row.train is not None:
            ckpt, info = train_row(exp, row, root, log)
            rec["train"] = {"overrides": row.train, "checkpoint": str(ckpt), "wall_s": info["wall_s"],
                            "cpu_s": info["cpu_s"], "val_nll": info["val"]["val_nll"],
                            "val_top1": info["val"]["val_top1"], "test": info["test"],
                            "train_windows": info["dataset"].get("train_windows"),
                            "train_samples": info["dataset"].get("train_samples"),
                            "test_proj_l2_m": info["dataset"].get("test_proj_l2_m"),
                            "test_proj_l2_yaw": info["dataset"].get("test_proj_l2_yaw")}
        elif row.checkpoint is not None:
            ckpt = row_checkpoint(row)
            rec["checkpoint"] = str(ckpt)
        if exp.kind == "closed_loop":
            pname, opts = row_planner(row, ckpt)
            rec["planner"], rec["options"] = pname, opts
            rec["metrics"], rec["eval"] = evaluate_suite(exp, pname, opts, root, log)
            if exp.eval_cf and pname != "expert":
                rec["eval_cf"] = evaluate_cf(exp, pname, opts, root)
        rows.append(rec)
        log(f"[{exp.name}] {row.label}: done")
    table = {"name": exp.name, "title": exp.title, "kind": exp.kind, "experiment": str(exp.path),
             "train_config": exp.train_config, "suite": exp.suite, "eval_cf": exp.eval_cf,
             "suite_spec": yaml.safe_load(Path(exp.suite).read_text()) if exp.suite else None,
             "rows": rows, "paper": exp.paper, "paper_columns": list(exp.paper_columns), "notes": exp.notes,
             "command": "driveirl experiment " + (exp.name if exp.path == experiment_path(exp.name) else _rel(str(exp.path)))}
    folder = root / exp.name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "table.json").write_text(json.dumps(table, indent=1, default=float))
    (folder / "table.md").write_text(render_table(table))
    write_paper_tables(root, tables)
    return table


# ---- rendering --------------------------------------------------------------------------------
def _f(x, nd=3) -> str:
    if x is None or (isinstance(x, float) and x != x):
        return "-"
    if isinstance(x, float):
        return f"{x:.{nd}f}"
    return str(x)


def _rate(iv) -> str:
    if not isinstance(iv, dict) or iv.get("value") is None:
        return "-"
    hi = "inf" if iv.get("hi") is None else f"{iv['hi']:.0f}"
    return f"{iv['value']:.0f} [{iv['lo']:.0f}, {hi}]"


def _rel(path: str) -> str:
    """``path`` relative to the working directory when it lies below it (tables name repository paths)."""
    try:
        return str(Path(path).resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def _md(head: list[str], body: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)] + ["| " + " | ".join(r) + " |" for r in body]


def render_table(t: dict) -> str:
    lines = [f"### {t['title']}", ""]
    if t["kind"] == "closed_loop":
        head = ["row", *COLUMNS, "takeovers / 100 km [95% CI]", "takeovers", "nuPlan"]
        segs = bool((t.get("suite_spec") or {}).get("segments")) or any(
            r["metrics"].get(SEGMENT_L2) is not None for r in t["rows"])
        if segs:
            head.append(SEGMENT_L2)
        has_train = any("train" in r for r in t["rows"])
        if has_train:
            head += ["val NLL", "val top-1", "open-loop L2 yaw [m]"]
        if t.get("eval_cf"):
            head += ["eval-cf spacing RMSE [m]", "collision-free"]
        body = []
        for r in t["rows"]:
            m = r["metrics"]
            cells = [r["label"], *[_f(m[c]) for c in COLUMNS], _rate(m["takeovers_per_100km"]), str(m["takeovers"]),
                     _f(m["nuplan"])]
            if segs:
                cells.append(_f(m.get(SEGMENT_L2)))
            if has_train:
                tr = r.get("train") or {}
                cells += [_f(tr.get("val_nll")), _f(tr.get("val_top1")), _f((tr.get("test") or {}).get("ol_l2_yaw"))]
            if t.get("eval_cf"):
                cf = r.get("eval_cf") or {}
                cells += [_f(cf.get("spacing_rmse_mean_m"), 2), _f(cf.get("collision_free_frac"), 2)]
            body.append(cells)
        lines += _md(head, body)
    elif t["kind"] == "per_tag":
        head = ["row"] + [c.capitalize() for c in TAG_COLUMNS]
        body, counts = [], None
        for r in t["rows"]:
            by = (r["train"]["test"] or {}).get("ol_l2_yaw_by_tag", {})
            body.append([r["label"]] + [_f(by.get(c, [None])[0], 2) for c in TAG_COLUMNS])
            counts = counts or [str(by.get(c, [None, 0])[1]) for c in TAG_COLUMNS]
        body.append(["(test samples)"] + (counts or []))
        lines += _md(head, body)
    else:  # trajectory_set
        head = ["row", "open-loop L2 (w/ yaw) [m]", "open-loop L2 [m]", "top-1 vs projection"]
        body = [["Expert", "0.000", "0.000", "-"]]
        for r in t["rows"]:
            tr = r["train"]
            body.append([f"Expert projection (safe set; {r['label']})", _f(tr["test_proj_l2_yaw"]),
                         _f(tr["test_proj_l2_m"]), "1.000"])
            body.append([r["label"], _f(tr["test"].get("ol_l2_yaw")), _f(tr["test"].get("ol_l2_m")),
                         _f(tr["test"].get("top1"))])
        lines += _md(head, body)
    if t.get("paper"):
        cols = t.get("paper_columns") or list(COLUMNS)
        lines += ["", "The paper's numbers (its Table, real Las Vegas data, log replay):", ""]
        lines += _md(["row", *cols], [[k, *[_f(x) for x in v]] for k, v in t["paper"].items()])
    cost = []
    for r in t["rows"]:
        parts = []
        if "train" in r:
            parts.append(f"train {r['train']['cpu_s'] / 60:.1f} CPU min ({r['train']['wall_s'] / 60:.1f} wall)")
        if "eval" in r:
            k = r["eval"].get("resumed_runs", 0)
            parts.append(f"suite {r['eval']['cpu_s'] / 60:.1f} CPU min ({r['eval']['wall_s'] / 60:.1f} wall"
                         + (f"; {k} run{'s' if k != 1 else ''} of an interrupted earlier pass not counted)" if k else ")"))
        if "eval_cf" in r:
            parts.append(f"eval-cf {r['eval_cf']['cpu_s'] / 60:.1f} CPU min")
        if parts:
            cost.append(f"{r['label']}: " + ", ".join(parts))
    lines += ["", f"Command: `{t['command']}` ({_rel(t['experiment'])}; base training config "
                  f"`{t['train_config'] or '-'}`; test suite `{t['suite'] or '-'}`"
                  + (f", suite seed {t['suite_spec'].get('seed')}" if t.get("suite_spec") else "") + ")."]
    if cost:
        lines += ["", "CPU time (first computation; cached rows are reused by later tables): " + "; ".join(cost) + "."]
    if t.get("notes"):
        lines += ["", t["notes"]]
    return "\n".join(lines) + "\n"


ORDER = ("baselines", "features", "augmentation", "architecture", "loss", "balancing", "per_tag", "trajectory_set",
         "trajectory_set_open_loop")


def write_paper_tables(root: Path = RESULTS, path: Path = TABLES_MD) -> Path:
    """results/paper_tables.md: the preamble file plus every table present, in the paper's order."""
    tables = {}
    for p in root.glob("*/table.json"):
        t = json.loads(p.read_text())
        tables[t["name"]] = t
    names = [n for n in ORDER if n in tables] + sorted(set(tables) - set(ORDER))
    pre = EXPERIMENTS_DIR / "PREAMBLE.md"
    parts = [pre.read_text().rstrip() + "\n"] if pre.exists() else ["# The paper's tables, rerun\n"]
    missing = [n for n in list_experiments() if n not in tables]
    if missing:  # said, not hidden: the tables of this file that have not been computed yet
        parts.append("Not computed yet: " + ", ".join(f"`driveirl experiment {n}`" for n in missing) + ".\n")
    parts += [render_table(tables[n]) for n in names]
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(parts))
    return path


def main(args) -> int:
    if args.list:
        for n in list_experiments():
            print(f"{n:16s} {load_experiment(n).title}")
        return 0
    if args.tables_only:
        print(f"wrote {write_paper_tables(Path(args.out), Path(args.tables))}")
        return 0
    if not args.names:
        print("driveirl experiment: error: give an experiment name (--list shows them)", file=sys.stderr)
        return 2
    names = list_experiments() if args.names == ["all"] else args.names
    try:
        exps = [load_experiment(n) for n in names]  # every file is checked before any work
        for e in exps:
            check_rows(e)
    except ExperimentError as err:
        print(f"driveirl experiment: error: {err}", file=sys.stderr)
        return 2
    for e in exps:
        t = run_experiment(str(e.path), Path(args.out), Path(args.tables))
        print(render_table(t))
    print(f"wrote {args.tables}")
    return 0


def add_parser(sub) -> None:
    p = sub.add_parser("experiment", help="train and evaluate the rows of a paper table (driveirl/evaluation/experiments/)")
    p.add_argument("names", nargs="*", help="experiment names (driveirl/evaluation/experiments/NAME.yaml), a YAML path, or 'all'")
    p.add_argument("--list", action="store_true", help="list the experiments")
    p.add_argument("--tables-only", dest="tables_only", action="store_true",
                   help="only rebuild results/paper_tables.md from the tables already computed")
    p.add_argument("--out", default=str(RESULTS), help=f"models, evaluations and tables (default {RESULTS})")
    p.add_argument("--tables", default=str(TABLES_MD), help=f"the combined tables file (default {TABLES_MD})")
    p.set_defaults(func=main)

"""`cosim suite SUITE.yaml`: many randomized variants of the scenario families, for several
planners, in parallel, durable and resumable.

A suite names scenario families (scenario files), how many variants of each, the planners to
compare and a suite seed; variant v of a family is ``load_scenario(file, variant=v,
suite_seed=seed)``, so the runs are fixed by the suite file alone. Every run is one task:

1. the expert references of all variants are run first (one per variant, cached under
   ``cache/expert/``: every planner of a variant is scored against the same expert run);
2. then every (family, variant, planner) run, each in a worker process (libsumo allows one SUMO
   per process) under a wall-clock timeout. A Python error, a SUMO error, a planner exception
   (the takeover monitor's planner_error: the run finishes under the expert, but it is a bug, so
   the record is an error that keeps its metrics), a worker that dies (SUMO crashing takes its
   process with it) or a timeout make that run an ``error`` record with a one-line message, and
   the suite goes on;
3. each finished record is appended to ``results.jsonl`` as one line written with a single
   ``write`` and fsync'd, so a killed suite keeps every finished run; ``--resume`` skips the
   run ids already there;
4. the summary and the takeover-rate report (cosim/reports/suite_report.py) are written from the
   records: summary.json depends only on the set of records, so 1 or N workers, the local processes or
   the Ray backend, and an interrupted-then-resumed suite all give the same summary.

Folder layout (``--out``, default ``results/suites/<name>``): ``suite.yaml`` (the resolved suite),
``results.jsonl``, ``runs/<family>/<variant>/<planner>/`` (metrics.json, log.npz, ...),
``cache/expert/``, ``summary.json``, ``report.md``, ``report.html``.
"""
from __future__ import annotations

import fcntl
import json
import math
import multiprocessing as mp
import os
import signal
import sys
import tempfile
import time
from collections import deque
from contextlib import contextmanager
from multiprocessing.connection import wait as mp_wait
from pathlib import Path
from typing import Callable, Iterable, Literal

import yaml
from pydantic import ValidationError

from cosim.scenarios.schema import ScenarioError, Suite, deep_merge, format_validation_error, load_scenario
from cosim.segments import SUITE_SEGMENTS, SegmentError, segment_starts
from driveirl.registry import PlannerLoadError, make_planner
from driveirl.yamlfile import read_yaml

RESULTS = "results.jsonl"
LOCK = "suite.lock"  # held (flock) by the process running the suite in this folder
POLL_S = 0.2  # [s] scheduler poll period
KILL_GRACE_S = 5.0  # [s] a timed-out worker gets this long to terminate before it is killed
RELAYED_LINES = 5  # console lines (SUMO warnings) relayed per run; the rest are counted (all are in its sumo.log)


class SuiteError(ValueError):
    """Bad suite input; ``str(e)`` is one line naming the file and field."""


def load_suite(path: str | Path) -> tuple[Suite, list[Path]]:
    """The validated suite and its scenario files (resolved, checked to load)."""
    path = Path(path)
    data = read_yaml(path, SuiteError)
    if not isinstance(data, dict):
        raise SuiteError(f"{path}: expected a mapping at the top level")
    try:
        suite = Suite.model_validate(data)
    except ValidationError as err:
        raise SuiteError(format_validation_error(path, err)) from None
    files = []
    for i, fam in enumerate(suite.families):
        cands = [path.parent / fam.scenario, Path(fam.scenario)]
        found = next((c for c in cands if c.is_file()), None)
        if found is None:
            raise SuiteError(f"{path}: field 'families.{i}.scenario': no file {fam.scenario}")
        try:  # fail now, not in run 417
            sc = load_scenario(found, _merge(suite.overrides, fam.overrides))
            if suite.segments:
                segment_starts(sc.duration_s, SUITE_SEGMENTS)
        except (ScenarioError, SegmentError) as err:
            raise SuiteError(f"{path}: field 'families.{i}': {err}") from None
        files.append(found.resolve())
    for i, p in enumerate(suite.planners):  # an unknown planner or option: one line now, not an error per run
        if p.name != "expert":
            try:
                make_planner(p.name, p.options)
            except PlannerLoadError as err:
                raise SuiteError(f"{path}: field 'planners.{i}': {err}") from None
    return suite, files


def _merge(*dicts: dict) -> dict:
    out: dict = {}
    for d in dicts:
        out = deep_merge(out, d)
    return out


# ---- tasks ----------------------------------------------------------------------------------
def run_id(family: str, variant: int, planner: str) -> str:
    return f"{family}/{variant:03d}/{planner}"


def make_tasks(suite: Suite, files: list[Path], out: Path) -> tuple[list[dict], list[dict]]:
    """(expert reference tasks, run tasks), both in a fixed order."""
    experts, runs = [], []
    common = dict(suite_seed=suite.seed, suite_dir=str(out.resolve()), cwd=os.getcwd(),
                  keep_logs=suite.keep_logs, segments=suite.segments)
    for fam, path in zip(suite.families, files):
        overrides = _merge(suite.overrides, fam.overrides)
        for v in range(fam.variants):
            base = dict(common, family=fam.family, scenario=str(path), variant=v, overrides=overrides)
            if any(p.name != "expert" for p in suite.planners):
                experts.append(dict(base, kind="expert", run_id=run_id(fam.family, v, "_expert")))
            for p in suite.planners:
                rid = run_id(fam.family, v, p.key)
                runs.append(dict(base, kind="run", run_id=rid, planner=p.key, planner_name=p.name,
                                 planner_options=p.options, run_dir=f"runs/{rid}"))
    return experts, runs


METRIC_KEYS_DROPPED = ("versions", "resolved_scenario", "planner_info", "events", "takeovers", "planner_options",
                       "scenario", "planner", "seed", "checkpoint")


def run_task(task: dict) -> dict:
    """Run one task in this process; returns its record (errors become error records). What
    SUMO writes to the console meanwhile (its warnings) comes out after it, each line prefixed
    with the run id."""
    where = f" in {task['run_dir']}/sumo.log" if task["kind"] == "run" else ""
    with relayed_stderr(task["run_id"], where):
        return _run_task(task)


@contextmanager
def relayed_stderr(run: str, where: str = "", limit: int = RELAYED_LINES):
    """Capture this process's stderr (file descriptor 2: libsumo writes SUMO's warnings there)
    while the block runs, then write it to stderr with each line prefixed ``[run] ``, at most
    ``limit`` lines and a count of the rest (``where`` says where they are). Parallel workers'
    warnings would otherwise interleave without saying whose they are."""
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as tmp:
        os.dup2(tmp.fileno(), 2)
        try:
            yield
        finally:
            sys.stderr.flush()
            os.dup2(saved, 2)
            os.close(saved)
            tmp.seek(0)
            lines = [ln for ln in tmp.read().decode(errors="replace").splitlines() if ln.strip()]
            for ln in lines[:limit]:
                print(f"[{run}] {ln}", file=sys.stderr)
            if len(lines) > limit:
                print(f"[{run}] ... and {len(lines) - limit} more line(s){where}", file=sys.stderr)
            sys.stderr.flush()


def _run_task(task: dict) -> dict:
    os.chdir(task["cwd"])
    t0 = time.perf_counter()
    base = {k: task[k] for k in ("run_id", "family", "variant")}
    if task["kind"] == "run":
        base.update(planner=task["planner"], run_dir=task["run_dir"])
    try:
        from cosim.run import run_scenario
        from cosim.closed_loop.runner import expert_reference

        sc = load_scenario(task["scenario"], task["overrides"], variant=task["variant"], suite_seed=task["suite_seed"])
        cache = Path(task["suite_dir"]) / "cache" / "expert"
        if task["kind"] == "expert":
            expert_reference(sc, cache)
            return dict(base, status="ok", error=None, wall_s=round(time.perf_counter() - t0, 3))
        # the report is drawn afterwards for the worst runs only, from their logs
        outputs = {"report": False} if task["keep_logs"] else {"report": False, "log": False}
        sc = sc.model_copy(update={"outputs": sc.outputs.model_copy(update=outputs)})
        rec = run_scenario(sc, task["planner_name"], dict(task["planner_options"]),
                           Path(task["suite_dir"]) / task["run_dir"], expert_cache=cache,
                           segments=SUITE_SEGMENTS if task.get("segments") else None)
        metrics = {k: v for k, v in rec.items() if k not in METRIC_KEYS_DROPPED and not isinstance(v, (list, dict))}
        metrics["takeover_reasons"] = rec.get("takeover_reasons", {})
        crashes = [t for t in rec.get("takeovers", []) if t["reason"] == "planner_error"]
        # a planner exception is a bug to fix, not driving: the run is an error (its metrics kept)
        # the detail says what happened: the exception, or "the planner returned no usable trajectory"
        error = f"planner error {len(crashes)} time(s), first at {crashes[0]['t_s']} s: {crashes[0]['detail']}"[:500] if crashes else None
        return dict(base, status="error" if crashes else "ok", error=error, seed=sc.seed,
                    **({"error_kind": "planner"} if crashes else {}),
                    sim_s=round(rec["steps"] * sc.step_s, 3), metrics=metrics, takeovers=rec.get("takeovers", []),
                    events=rec.get("events", []), wall_s=round(time.perf_counter() - t0, 3))
    except Exception as err:  # the run is an error record; the suite goes on
        msg = " ".join(f"{type(err).__name__}: {err}".split())[:500]
        return dict(base, status="error", error=msg, error_kind="run", wall_s=round(time.perf_counter() - t0, 3))


# error_kind of an error record: 'planner' (the planner raised or returned no usable trajectory:
# a result, kept on --resume), 'run' (the harness or SUMO raised inside the run: deterministic,
# kept), 'infrastructure' (the worker died or the run timed out: redone by --resume)
INFRASTRUCTURE = "infrastructure"


def error_record(task: dict, message: str, wall_s: float, kind: str = INFRASTRUCTURE) -> dict:
    rec = {k: task[k] for k in ("run_id", "family", "variant")}
    if task["kind"] == "run":
        rec.update(planner=task["planner"], run_dir=task["run_dir"])
    return dict(rec, status="error", error=message, error_kind=kind, wall_s=round(wall_s, 3))


def death_message(exitcode: int | None) -> str:
    """What ended a worker process, by its exit code (negative: the signal that killed it)."""
    if exitcode is not None and exitcode < 0:
        try:
            name = signal.Signals(-exitcode).name
        except ValueError:
            name = f"signal {-exitcode}"
        how = f"killed by {name} (signal {-exitcode})"
    else:
        how = f"exit code {exitcode}"
    return f"worker process died ({how}): SUMO or the planner crashed"


def is_retried(rec: dict) -> bool:
    """--resume redoes this record's run: an infrastructure error (records written before the
    error kinds are told by their message)."""
    if rec.get("status") != "error":
        return False
    kind = rec.get("error_kind")
    if kind is None:
        err = str(rec.get("error") or "")
        return err.startswith(("worker process died", "timed out after", "WorkerCrashedError"))
    return kind == INFRASTRUCTURE


# ---- durable results ---------------------------------------------------------------------------
class ResultLog:
    """results.jsonl: one record per line, appended with one write and fsync'd."""

    def __init__(self, path: Path):
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        if path.stat().st_size and not path.read_bytes().endswith(b"\n"):
            os.write(self._fd, b"\n")  # a killed suite's cut-off last line stays on its own
    def append(self, record: dict) -> None:
        os.write(self._fd, (json.dumps(record, sort_keys=True) + "\n").encode())
        os.fsync(self._fd)

    def close(self) -> None:
        os.close(self._fd)


# ---- backends ----------------------------------------------------------------------------------
def _worker_main(conn) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the suite's to handle: it ends the workers
    # torch, SUMO and the rest load once per worker, before its first run's clock starts (on a
    # busy machine they took most of a short run's timeout)
    import cosim.run  # noqa: F401
    import driveirl.planning.planner  # noqa: F401
    import libsumo  # noqa: F401

    conn.send("ready")
    while True:
        task = conn.recv()
        if task is None:
            return
        conn.send(run_task(task))


class _Worker:
    def __init__(self, ctx):
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_worker_main, args=(child,), daemon=True)
        self.proc.start()
        child.close()
        self.ready = False  # it has said "ready": its imports are done
        self.task: dict | None = None
        self.t0 = 0.0

    def give(self, task: dict) -> None:
        self.task, self.t0 = task, time.monotonic()
        self.conn.send(task)

    def stop(self, kill: bool = False) -> None:
        if kill:
            self.proc.terminate()
            self.proc.join(KILL_GRACE_S)
            if self.proc.is_alive():
                self.proc.kill()
        else:
            try:
                self.conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        self.proc.join(KILL_GRACE_S)


class WorkerPool:
    """Spawned worker processes that outlive one batch of tasks: a search runs batch after batch
    on the same workers (each worker's start-up, 1-3 s of imports, paid once). A dead or
    timed-out worker is replaced; ``close`` (or leaving the ``with`` block) ends them all."""

    def __init__(self, workers: int):
        self.ctx = mp.get_context("spawn")
        self.size = int(workers)
        self.pool: list[_Worker] = []

    def __enter__(self) -> "WorkerPool":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def run(self, tasks: Iterable[dict], timeout_s: float, on_record: Callable[[dict], None]) -> None:
        """Run the tasks, at most ``workers`` at once; returns when all have a record. A run's
        timeout counts from when a started worker (imports done) takes it."""
        pending = deque(tasks)
        for i, w in enumerate(self.pool):  # one that died between batches is replaced
            if not w.proc.is_alive():
                w.stop(kill=True)
                self.pool[i] = _Worker(self.ctx)
        pool = self.pool
        while len(pool) < min(self.size, len(pending)):  # started on first need, then kept
            pool.append(_Worker(self.ctx))
        while pending or any(w.task for w in pool):
            for w in pool:
                if w.ready and w.task is None and pending:
                    w.give(pending.popleft())
            watched = [w for w in pool if w.task or not w.ready]
            ready = set(mp_wait([w.conn for w in watched] + [w.proc.sentinel for w in watched], timeout=POLL_S))
            for w in pool:
                if not w.ready and w.conn in ready:
                    try:
                        w.ready = w.conn.recv() == "ready"
                    except (EOFError, OSError):
                        pass
                if not w.ready and not w.proc.is_alive():
                    raise RuntimeError(f"a suite worker failed to start: {death_message(w.proc.exitcode)}")
            for i, w in enumerate(pool):
                if not w.task:
                    continue
                elapsed = time.monotonic() - w.t0
                if w.conn in ready:
                    try:
                        rec = w.conn.recv()
                    except (EOFError, OSError):
                        rec = None
                    if rec is not None:
                        w.task = None
                        on_record(rec)
                        continue
                if w.proc.sentinel in ready or not w.proc.is_alive():
                    w.proc.join(KILL_GRACE_S)
                    code = w.proc.exitcode
                    on_record(error_record(w.task, death_message(code), elapsed))
                    w.stop(kill=True)
                    pool[i] = _Worker(self.ctx)
                elif elapsed > timeout_s:
                    on_record(error_record(w.task, f"timed out after {timeout_s:g} s", elapsed))
                    w.stop(kill=True)
                    pool[i] = _Worker(self.ctx)

    def close(self) -> None:
        for w in self.pool:
            w.stop(kill=bool(w.task))
        self.pool = []


def run_processes(tasks: Iterable[dict], workers: int, timeout_s: float, on_record: Callable[[dict], None]) -> None:
    """Run tasks on ``workers`` spawned processes, started for these tasks and ended after them."""
    with WorkerPool(workers) as pool:
        pool.run(tasks, timeout_s, on_record)


def run_ray(tasks: Iterable[dict], workers: int, timeout_s: float, on_record: Callable[[dict], None],
            address: str | None = None) -> None:
    """Run tasks as Ray tasks (one CPU each) on a cluster (``address``) or a local Ray with
    ``workers`` CPUs; at most as many in flight as the cluster has CPUs, so a task's timeout
    counts from about its start."""
    import ray

    if not ray.is_initialized():
        kw = dict(include_dashboard=False, log_to_driver=False, configure_logging=False)
        if address:
            ray.init(address=address, **kw)
        else:
            ray.init(num_cpus=workers, **kw)
    slots = max(1, int(ray.cluster_resources().get("CPU", workers)))
    remote = ray.remote(num_cpus=1, max_retries=0)(run_task)
    pending = deque(tasks)
    flying: dict = {}
    while pending or flying:
        while pending and len(flying) < slots:
            t = pending.popleft()
            flying[remote.remote(t)] = (t, time.monotonic())
        ready, _ = ray.wait(list(flying), num_returns=1, timeout=POLL_S)
        for ref in ready:
            task, t0 = flying.pop(ref)
            try:
                on_record(ray.get(ref))
            except Exception as err:  # the worker died (WorkerCrashedError) or the task failed
                on_record(error_record(task, " ".join(f"{type(err).__name__}: {err}".split())[:500], time.monotonic() - t0))
        now = time.monotonic()
        for ref, (task, t0) in list(flying.items()):
            if now - t0 > timeout_s:
                ray.cancel(ref, force=True)
                flying.pop(ref)
                on_record(error_record(task, f"timed out after {timeout_s:g} s", now - t0))


# ---- the suite ---------------------------------------------------------------------------------
class FolderLock:
    """An exclusive lock on a suite folder for the suite's life (``flock`` on ``suite.lock``,
    which holds the owner's pid): a second suite, fresh or ``--resume``, on the same folder is a
    ``SuiteError`` instead of running every run again beside the first. The kernel releases it
    when the owner exits, killed or not."""

    def __init__(self, out: Path, holder: str = "a suite"):
        """``holder``: who may hold the folder, for the message (a search shares the lock)."""
        out.mkdir(parents=True, exist_ok=True)
        self.fd = os.open(out / LOCK, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(self.fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            owner = os.pread(self.fd, 32, 0).decode(errors="replace").strip() or "?"
            os.close(self.fd)
            raise SuiteError(f"{out}: {holder} is running in this folder (pid {owner}); wait for it "
                             f"to finish, or use --out elsewhere") from None
        os.ftruncate(self.fd, 0)
        os.pwrite(self.fd, str(os.getpid()).encode(), 0)

    def release(self) -> None:
        os.close(self.fd)  # closing the only descriptor drops the flock


def default_out(suite: Suite) -> Path:
    return Path("results/suites") / suite.name


def run_suite(path: str | Path, out: Path | None = None, workers: int | None = None,
              backend: Literal["local", "ray"] = "local", address: str | None = None,
              resume: bool = False, previous: Path | None = None, progress: bool = True) -> dict:
    """Run (or resume) a suite and write its report; returns the summary. ``--resume`` skips the
    runs already recorded, except those that ended in an infrastructure error (redone)."""
    from cosim.reports.suite_summary import SummaryError, load_summary

    suite, files = load_suite(path)
    try:  # before any run: a bad --compare file must not cost the suite its report
        prev = load_summary(previous) if previous else None
    except SummaryError as err:
        raise SuiteError(f"--compare {err}") from None
    out = Path(out) if out else default_out(suite)
    lock = FolderLock(out)
    try:
        return _run_locked(suite, files, out, workers, backend, address, resume, prev, progress)
    finally:
        lock.release()


def _run_locked(suite: Suite, files: list[Path], out: Path, workers: int | None, backend: str,
                address: str | None, resume: bool, prev: dict | None, progress: bool) -> dict:
    """run_suite's work, with the folder locked."""
    from cosim.reports.suite_report import write_suite_report
    from cosim.reports.suite_summary import load_records, summarize

    results = out / RESULTS
    if results.exists() and not resume:
        raise SuiteError(f"{out}: holds a suite already ({RESULTS}); pass --resume to finish it, or --out elsewhere")
    resolved = suite.model_dump(mode="json")
    if resume and (out / "suite.yaml").exists() and yaml.safe_load((out / "suite.yaml").read_text()) != resolved:
        raise SuiteError(f"{out}: was started from a different suite; --resume needs the same suite file")
    (out / "suite.yaml").write_text(yaml.safe_dump(resolved, sort_keys=False))
    experts, runs = make_tasks(suite, files, out)
    previous_records = load_records(results)
    done = {r["run_id"] for r in previous_records if not is_retried(r)}
    retried = sum(is_retried(r) for r in previous_records)
    if retried and progress:
        print(f"retrying {retried} run(s) that ended in an infrastructure error (worker died, timed out)", flush=True)
    todo = [t for t in runs if t["run_id"] not in done]
    needed = {(t["family"], t["variant"]) for t in todo}
    experts = [t for t in experts if (t["family"], t["variant"]) in needed]
    n = workers or suite.workers
    log = ResultLog(results)
    state = {"done": len(runs) - len(todo), "errors": 0, "t0": time.monotonic()}

    def record(rec: dict) -> None:
        log.append(rec)
        state["done"] += 1
        state["errors"] += rec["status"] == "error"
        if progress:
            print(progress_line(rec, state["done"], len(runs), time.monotonic() - state["t0"]), flush=True)

    pool = WorkerPool(n) if backend != "ray" else None  # the experts' workers run the runs too
    runner = (lambda ts, cb: run_ray(ts, n, suite.run_timeout_s, cb, address)) if pool is None else \
        (lambda ts, cb: pool.run(ts, suite.run_timeout_s, cb))
    try:
        if experts:
            if progress:
                print(f"expert references: {len(experts)} variants", flush=True)
            runner(experts, lambda rec: None)  # a failed expert fails again, visibly, in its runs
        runner(todo, record)
    finally:
        if pool is not None:
            pool.close()
        log.close()
    records = load_records(results)
    summary = summarize(records, resolved)
    _worst_reports(out, records, suite)
    write_suite_report(out, records, summary, prev)
    return summary


def progress_line(rec: dict, done: int, total: int, elapsed_s: float) -> str:
    """``[done/total] run_id status in <the run's wall s> (<suite's wall s so far> elapsed)``."""
    tail = f" ERROR {rec['error']}" if rec["status"] == "error" else ""
    return (f"[{done}/{total}] {rec['run_id']} {rec['status']} in {rec.get('wall_s', 0.0):.1f} s "
            f"({elapsed_s:.0f} s elapsed){tail}")


def _worst_reports(out: Path, records: list[dict], suite: Suite) -> None:
    """Full per-run reports (with replay) for each planner's worst runs, drawn from their logs."""
    from cosim.reports.run_report import regenerate

    if not suite.keep_logs or suite.worst_reports == 0:
        return
    ok = [r for r in records if r["status"] == "ok"]
    for planner in sorted({r["planner"] for r in ok}):
        mine = sorted((r for r in ok if r["planner"] == planner),
                      key=lambda r: (-r["metrics"].get("takeover_count", 0), r["metrics"].get("nuplan_score", 1.0), r["run_id"]))
        for r in mine[:suite.worst_reports]:
            run_dir = out / r["run_dir"]
            if (run_dir / "log.npz").exists() and not (run_dir / "report.html").exists():
                regenerate(run_dir)


def throughput(records: list[dict], wall_s: float) -> float:
    """Simulated seconds per wall second of a set of finished runs."""
    sim = sum(r.get("sim_s", 0.0) for r in records if r["status"] == "ok")
    return sim / wall_s if wall_s > 0 else math.nan


def bench_suite(path: str | Path, worker_counts: Iterable[int], out: Path) -> list[dict]:
    """Suite throughput [simulated s per wall s] for each planner and worker count (local backend).

    The expert references are computed once, untimed, and shared. Then each planner's runs
    alone (each planner measured on its own), for each worker count, from scratch (worker
    start-up included) into ``out/<planner>/w<N>``. Simulated time counts from the ego's entry
    (the warmup's wall time is in, its simulated time is not); runs write no report.
    ``per_worker`` = sim_s_per_wall_s / workers; ``speedup`` is against the planner's first count.
    """
    suite, files = load_suite(path)
    out = Path(out)
    experts, runs = make_tasks(suite, files, out / "shared")
    run_processes(experts, max(worker_counts), suite.run_timeout_s, lambda rec: None)
    rows = []
    for planner in dict.fromkeys(t["planner"] for t in runs):
        mine = []
        for n in worker_counts:
            folder = out / planner / f"w{n}"
            folder.mkdir(parents=True, exist_ok=True)
            (folder / "cache").mkdir(exist_ok=True)
            link = folder / "cache" / "expert"
            if not link.exists():
                link.symlink_to((out / "shared" / "cache" / "expert").resolve())
            tasks = [t for t in make_tasks(suite, files, folder)[1] if t["planner"] == planner]
            records: list[dict] = []
            t0 = time.perf_counter()
            run_processes(tasks, n, suite.run_timeout_s, records.append)
            wall = time.perf_counter() - t0
            rate = throughput(records, wall)
            mine.append({"planner": planner, "workers": n, "runs": len(records),
                         "errors": sum(r["status"] == "error" for r in records),
                         "sim_s": round(sum(r.get("sim_s", 0.0) for r in records if r["status"] == "ok"), 1),
                         "wall_s": round(wall, 2), "sim_s_per_wall_s": round(rate, 2),
                         "per_worker": round(rate / n, 2)})
        base = mine[0]["sim_s_per_wall_s"]
        for r in mine:
            r["speedup"] = round(r["sim_s_per_wall_s"] / base, 2) if base else None
        rows += mine
    return rows

"""`cosim export RUN_DIR --format csv|parquet [--out DIR]`: a run folder's per-step log
(``log.npz``) as flat tables that pandas, R or a spreadsheet read without this project's code.

Long format, one file per table (columns and units: docs/export.md):

  ego        one row per step
  agents     one row per valid agent per step (the road users read around the ego)
  plan       one row per plan point per planning step
  proposals  one row per proposal point per logged planning step (only planners that rank
             proposals log them; no file otherwise)
  route      one row per vertex of the ego's route centreline

CSV needs nothing beyond the standard library (NaN is an empty cell, booleans are true/false);
Parquet needs pyarrow (``pip install -e '.[export]'``) and keeps the dtypes.
"""
from __future__ import annotations

import csv
import zipfile
from pathlib import Path

import numpy as np

from driveirl.api import AgentKind
from driveirl.runlog import MODE_EXPERT, MODE_PLANNER, PLAN_T_S, PROPOSAL_T_S, RunLog

FORMATS = ("csv", "parquet")
MODES = {MODE_PLANNER: "planner", MODE_EXPERT: "expert"}
KINDS = {int(k): k.name.lower() for k in AgentKind}

Table = dict[str, np.ndarray]  # column name -> values, all of one length


class ExportError(ValueError):
    """Bad export input; ``str(e)`` is one line naming the file or option."""


def tables(log: RunLog) -> dict[str, Table]:
    """The log's tables by name (see the module docstring); column names carry their units."""
    steps = np.arange(log.n_steps)
    out = {"ego": {
        "step": steps, "t_s": log.t, "x_m": log.ego_xy[:, 0], "y_m": log.ego_xy[:, 1], "yaw_rad": log.ego_yaw,
        "v_mps": log.ego_v, "a_mps2": log.ego_a, "steer_rad": log.ego_steer,
        "mode": _names(log.ego_mode, MODES), "offroad_m": log.offroad_m, "speed_limit_mps": log.speed_limit,
        "plan_ms": log.plan_ms, "plan_status": log.plan_status,
        "length_m": np.full(log.n_steps, log.ego_length), "width_m": np.full(log.n_steps, log.ego_width)}}
    k, i = np.nonzero(log.agents_valid)
    out["agents"] = {
        "step": k, "t_s": log.t[k], "agent_id": log.agent_names[log.agents_uid[k, i]],
        "kind": _names(log.agents_kind[k, i], KINDS), "x_m": log.agents_xy[k, i, 0], "y_m": log.agents_xy[k, i, 1],
        "yaw_rad": log.agents_yaw[k, i], "v_mps": log.agents_v[k, i], "a_mps2": log.agents_a[k, i],
        "length_m": log.agents_length[k, i], "width_m": log.agents_width[k, i]}
    k, j = np.nonzero(np.isfinite(log.plan_xy).all(-1))
    out["plan"] = {"step": k, "t_s": log.t[k], "point": j, "dt_s": j * PLAN_T_S,
                   "x_m": log.plan_xy[k, j, 0], "y_m": log.plan_xy[k, j, 1]}
    if len(log.proposal_step):
        r, p, j = np.nonzero(np.isfinite(log.proposals_xy).all(-1))
        k = log.proposal_step[r]
        out["proposals"] = {"step": k, "t_s": log.t[k], "proposal": p, "point": j, "dt_s": j * PROPOSAL_T_S,
                            "x_m": log.proposals_xy[r, p, j, 0], "y_m": log.proposals_xy[r, p, j, 1],
                            "safe": log.proposals_safe[r, p], "chosen": log.proposals_chosen[r] == p}
    out["route"] = {"s_m": log.route_s, "x_m": log.route_xy[:, 0], "y_m": log.route_xy[:, 1],
                    "speed_limit_mps": log.route_speed_limit}
    return out


def _names(codes: np.ndarray, names: dict[int, str]) -> np.ndarray:
    return np.array([names.get(int(c), str(int(c))) for c in codes], dtype=str)


def read_log(run_dir: Path) -> RunLog:
    """The run folder's log.npz, or an ExportError naming what is wrong with it."""
    path = run_dir / "log.npz"
    if not run_dir.is_dir():
        raise ExportError(f"{run_dir}: not a folder (expected a run folder written by cosim run)")
    if not path.is_file():
        raise ExportError(f"{path}: not found (a run folder written by cosim run keeps it unless outputs.log is false)")
    if not zipfile.is_zipfile(path):
        raise ExportError(f"{path}: not a run log (expected an .npz archive written by cosim run)")
    try:
        return RunLog.load(path)
    except Exception as err:  # not a zip, a missing array, a truncated file
        msg = " ".join(f"{type(err).__name__}: {err}".split())[:200]
        raise ExportError(f"{path}: not a readable run log ({msg})") from None


def parquet_module():
    """pyarrow.parquet, or an ExportError saying how to install it."""
    try:
        import pyarrow.parquet as pq
    except ImportError:
        raise ExportError("--format parquet: needs pyarrow (pip install -e '.[export]')") from None
    return pq


def write_csv(table: Table, path: Path) -> None:
    """One header row, then one row per entry; NaN as an empty cell, booleans as true/false."""
    cols = [_csv_cells(v) for v in table.values()]
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(table)
        w.writerows(zip(*cols))


def _csv_cells(col: np.ndarray) -> list:
    if col.dtype == bool:
        return ["true" if v else "false" for v in col.tolist()]
    if col.dtype == np.float32:  # the shortest text that reads back to the same float32
        return [str(v) if v == v else "" for v in col]
    if col.dtype.kind == "f":
        return [repr(v) if v == v else "" for v in col.tolist()]
    return col.tolist()


def write_parquet(table: Table, path: Path) -> None:
    import pyarrow as pa

    parquet_module().write_table(pa.table({k: pa.array(v) for k, v in table.items()}), path)


def write_tables(log: RunLog, fmt: str, out: Path) -> dict[str, Path]:
    """Write the tables of ``log`` into the folder ``out`` as ``<table>.<fmt>``; returns their
    paths by table name."""
    if fmt not in FORMATS:
        raise ExportError(f"--format: expected one of {', '.join(FORMATS)}, got {fmt!r}")
    write = write_csv if fmt == "csv" else write_parquet
    out.mkdir(parents=True, exist_ok=True)
    paths = {}
    for name, table in tables(log).items():
        paths[name] = out / f"{name}.{fmt}"
        write(table, paths[name])
    return paths


def export_run(run_dir: str | Path, fmt: str = "csv", out: str | Path | None = None) -> dict[str, Path]:
    """Export ``run_dir/log.npz`` into ``out`` (default ``run_dir/export``); a missing pyarrow
    for Parquet fails before the log is read."""
    if fmt == "parquet":
        parquet_module()
    log = read_log(Path(run_dir))
    return write_tables(log, fmt, Path(out) if out is not None else Path(run_dir) / "export")

"""The NGSIM I-80 pairs: vendored SI copy, the loader of both formats, the split (no SUMO)."""
from __future__ import annotations

import csv
import random
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from driveirl.learning.data.ngsim import (COLUMNS, FT_M, NPZ_NAME, VENDORED_DIR, load_pairs, pair_id_from_filename,
                                 split_pairs)

SHARED = Path(__file__).resolve().parents[2] / "shared" / "data" / "ngsim_i80"
needs_shared = pytest.mark.skipif(not (SHARED / "manifest.csv").exists(), reason="shared NGSIM folder not present")

FT_COLUMNS = ["t", "x_follower", "v_follower", "a_follower", "x_leader", "v_leader", "a_leader",
              "leader_length", "spacing", "dv"]


def write_shared_format(folder: Path, pairs_ft: dict[str, dict[str, np.ndarray]]) -> Path:
    """A folder in the original format: manifest.csv + one CSV per pair, in feet."""
    (folder / "train").mkdir(parents=True, exist_ok=True)
    with open(folder / "manifest.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["follower", "leader", "lane", "units", "path"])
        for name, cols in pairs_ft.items():
            w.writerow([1, 2, 3.0, "ft", f"train/{name}.csv"])
            with open(folder / "train" / f"{name}.csv", "w", newline="") as g:
                wc = csv.writer(g)
                wc.writerow(FT_COLUMNS)
                n = len(cols["t"])
                for k in range(n):
                    row = [cols[c][k] for c in COLUMNS]
                    sp = cols["x_leader"][k] - cols["x_follower"][k] - cols["leader_length"][k]
                    wc.writerow([repr(float(v)) for v in row] + [repr(float(sp)), 0.0])
    return folder


def test_vendored_copy_is_small_and_complete():
    size = (VENDORED_DIR / NPZ_NAME).stat().st_size
    assert size < 3e6
    pairs = load_pairs()
    assert len(pairs) == 100
    with open(VENDORED_DIR / "manifest.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["pair_id"] for r in rows] == [p.pair_id for p in pairs]
    for r, p in zip(rows, pairs):
        assert int(r["n_points"]) == p.n
        assert abs(float(r["mean_speed_mps"]) - p.v_follower.mean()) < 1e-3
        assert abs(float(r["min_net_gap_m"]) - p.net_gap.min()) < 1e-3
    assert (VENDORED_DIR / "README.md").read_text().count("0.3048") >= 1


def test_pairs_are_si_and_physical():
    for p in load_pairs():
        assert p.t.dtype == np.float64 and p.x_follower.flags.writeable is False
        assert np.allclose(np.diff(p.t), 0.1, atol=1e-6)
        assert p.dt == 0.1
        assert 2.5 < p.leader_length[0] < 25.0  # [m] cars to tractor-trailers
        assert p.v_follower.max() < 20.0 and p.v_leader.min() >= 0.0  # [m/s] stop-and-go
        assert (p.net_gap > 0.0).all()  # the human never collides
        assert p.follower_length == 4.5
        assert p.pair_id.startswith("i80_")


@needs_shared
def test_units_against_the_raw_csv_in_feet():
    with open(SHARED / "manifest.csv", newline="") as f:
        row = next(csv.DictReader(f))
    with open(SHARED / row["path"], newline="") as f:
        raw = list(csv.DictReader(f))
    pid = pair_id_from_filename(row["path"])
    pair = {p.pair_id: p for p in load_pairs()}[pid]
    k = 37
    assert abs(pair.x_follower[k] - float(raw[k]["x_follower"]) * 0.3048) < 1e-3
    assert abs(pair.x_follower[k] / 0.3048 - float(raw[k]["x_follower"])) < 1e-3 / 0.3048
    assert abs(pair.v_leader[k] - float(raw[k]["v_leader"]) * 0.3048) < 1e-4
    assert abs(pair.a_follower[k] - float(raw[k]["a_follower"]) * 0.3048) < 1e-4
    assert abs(pair.leader_length[k] - float(raw[k]["leader_length"]) * 0.3048) < 1e-5
    assert pair.t[k] == float(raw[k]["t"])
    # the original 'spacing' column is the net gap (see driveirl/learning/data/ngsim.py)
    assert abs(pair.net_gap[k] - float(raw[k]["spacing"]) * 0.3048) < 1e-3


@needs_shared
def test_both_formats_give_the_same_arrays():
    vend = load_pairs()
    shared = load_pairs(SHARED)
    assert [p.pair_id for p in vend] == [p.pair_id for p in shared]
    for a, b in zip(vend, shared):
        assert a.lane == b.lane and a.source == b.source
        assert np.array_equal(a.t, b.t)
        for c in COLUMNS[1:]:
            assert np.abs(getattr(a, c) - getattr(b, c)).max() < 1e-4  # float32 storage


@needs_shared
def test_vendor_script_is_deterministic_and_reproduces_the_copy(tmp_path):
    from driveirl.learning.data.vendor_ngsim import vendor

    vendor(SHARED, tmp_path / "a")
    vendor(SHARED, tmp_path / "b")
    for name in (NPZ_NAME, "manifest.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
        assert (tmp_path / "a" / name).read_bytes() == (VENDORED_DIR / name).read_bytes()


def test_shared_format_folder_is_converted_from_feet(tmp_path):
    t = 100.0 + 0.1 * np.arange(30)
    cols = dict(t=t, x_follower=30.0 + 20.0 * (t - t[0]), v_follower=np.full(30, 20.0), a_follower=np.zeros(30),
                x_leader=100.0 + 20.0 * (t - t[0]), v_leader=np.full(30, 20.0), a_leader=np.zeros(30),
                leader_length=np.full(30, 15.0))
    name = "ngsim_final_I80_trajectories-0400pm-0415pm_runfinal_I80_trajectories-0400pm-0415pm_f7_l5_00001"
    folder = write_shared_format(tmp_path / "ft", {name: cols})
    (p,) = load_pairs(folder)
    assert p.pair_id == "i80_0400pm_f7_l5"
    assert np.allclose(p.x_follower, cols["x_follower"] * FT_M)
    assert np.allclose(p.v_leader, 20.0 * 0.3048)
    assert np.allclose(p.leader_length, 15.0 * 0.3048)
    assert np.allclose(p.spacing, 70.0 * 0.3048)
    assert p.lane == 3


def test_load_pairs_rejects_unknown_paths(tmp_path):
    with pytest.raises(FileNotFoundError):
        load_pairs(tmp_path)


def test_split_is_deterministic_disjoint_and_order_free():
    pairs = load_pairs()
    train, val = split_pairs(pairs, seed=0, val_frac=0.2)
    assert len(val) == 20 and len(train) == 80
    ids_t, ids_v = {p.pair_id for p in train}, {p.pair_id for p in val}
    assert not ids_t & ids_v and ids_t | ids_v == {p.pair_id for p in pairs}
    again = split_pairs(pairs, seed=0, val_frac=0.2)
    assert [p.pair_id for p in again[1]] == [p.pair_id for p in val]
    shuffled = list(pairs)
    random.Random(3).shuffle(shuffled)
    _, val_s = split_pairs(shuffled, seed=0, val_frac=0.2)
    assert {p.pair_id for p in val_s} == ids_v
    _, val_other = split_pairs(pairs, seed=1, val_frac=0.2)
    assert {p.pair_id for p in val_other} != ids_v


def test_driveirl_data_never_imports_sumo_or_cosim():
    code = ("import sys, driveirl.learning.data.ngsim, driveirl.evaluation.carfollow, driveirl.learning.data.vendor_ngsim\n"
            "bad = [m for m in sys.modules if m.split('.')[0] in ('libsumo', 'traci', 'sumolib', 'cosim')]\n"
            "assert not bad, bad\n")
    subprocess.run([sys.executable, "-c", code], check=True)


def test_irl_splits_are_the_trainers_and_partition_the_pairs():
    from driveirl.learning.data.ngsim import load_pairs, select_split
    from driveirl.learning.data.split import split_of

    pairs = load_pairs()
    parts = {s: select_split(pairs, f"irl-{s}") for s in ("train", "val", "test")}
    ids = [q.pair_id for part in parts.values() for q in part]
    assert sorted(ids) == sorted(q.pair_id for q in pairs)  # disjoint and complete
    for s, part in parts.items():
        assert part and all(split_of(q.pair_id, 0) == s for q in part)

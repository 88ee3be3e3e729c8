"""NGSIM I-80 car-following pairs: one follower behind one leader, same lane, 10 Hz, SI units.

Two on-disk formats are read by :func:`load_pairs`:

- the vendored copy (default): ``driveirl/learning/data/ngsim_i80/pairs.npz`` (SI, written by
  ``python -m driveirl.learning.data.vendor_ngsim``), or any folder holding a ``pairs.npz``, or the
  ``.npz`` file itself;
- a folder in the original shared format: ``manifest.csv`` (a ``path`` column naming one CSV
  per pair, a ``units`` column) + CSVs with the columns ``t, x_follower, v_follower,
  a_follower, x_leader, v_leader, a_leader, leader_length`` in feet (ft, ft/s, ft/s^2); they
  are converted with 1 ft = 0.3048 m.

Conventions (checked against the data): ``x_*`` are front-bumper positions along the road [m];
``spacing = x_leader - x_follower`` is front-to-front; the net (bumper-to-bumper) gap is
``spacing - leader_length``. The original CSVs also carry a ``spacing`` column, which is in
fact that net gap (``x_leader - x_follower - leader_length``, checked on all 100 pairs), and a
``dv`` column; both are derived and not kept. The follower's length is not in the data: 4.5 m
is assumed (:data:`FOLLOWER_LENGTH_M`).
"""
from __future__ import annotations

import csv
import hashlib
import io
import re
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

FT_M = 0.3048  # [m] per international foot
FOLLOWER_LENGTH_M = 4.5  # [m] assumed: the pairs do not record the follower's length
VENDORED_DIR = Path(__file__).resolve().parent / "ngsim_i80"
NPZ_NAME = "pairs.npz"

# per-sample columns of a pair, with the factor that converts the original units to SI
COLUMNS = ("t", "x_follower", "v_follower", "a_follower", "x_leader", "v_leader", "a_leader", "leader_length")
_TO_SI_FROM_FT = {"t": 1.0, **{c: FT_M for c in COLUMNS[1:]}}
FLOAT32_COLUMNS = COLUMNS[1:]  # stored as float32; t stays float64 (the 10 Hz time stamps)
_ZIP_DATE = (1980, 1, 1, 0, 0, 0)


@dataclass(frozen=True, eq=False)
class Pair:
    """One car-following pair. Arrays (n,) float64, read-only, SI units."""

    pair_id: str  # stable id, e.g. 'i80_0400pm_f1032_l1025' (period, follower id, leader id)
    t: np.ndarray  # [s] NGSIM time of day offset, 0.1 s steps
    x_follower: np.ndarray  # [m] follower front bumper along the road
    v_follower: np.ndarray  # [m/s]
    a_follower: np.ndarray  # [m/s^2]
    x_leader: np.ndarray  # [m] leader front bumper along the road
    v_leader: np.ndarray  # [m/s]
    a_leader: np.ndarray  # [m/s^2]
    leader_length: np.ndarray  # [m]
    lane: int = 0  # NGSIM lane number (1 = leftmost)
    source: str = ""  # original CSV file name
    follower_length: float = FOLLOWER_LENGTH_M  # [m] assumed

    @property
    def n(self) -> int:
        return int(self.t.shape[0])

    @property
    def dt(self) -> float:
        """[s] sample step (0.1 s)."""
        return float(np.round(np.median(np.diff(self.t)), 6)) if self.n > 1 else 0.1

    @property
    def duration_s(self) -> float:
        return float(self.t[-1] - self.t[0])

    @property
    def spacing(self) -> np.ndarray:
        """[m] front-to-front spacing x_leader - x_follower."""
        return self.x_leader - self.x_follower

    @property
    def net_gap(self) -> np.ndarray:
        """[m] bumper-to-bumper gap: spacing - leader_length."""
        return self.spacing - self.leader_length


def pair_id_from_filename(name: str) -> str:
    """'ngsim_final_I80_trajectories-0400pm-0415pm_run..._f1032_l1025_00046.csv' ->
    'i80_0400pm_f1032_l1025' (the period start, follower and leader vehicle ids)."""
    stem = Path(name).stem
    m = re.search(r"trajectories-(\d{4}[ap]m)-\d{4}[ap]m.*_f(\d+)_l(\d+)_\d+$", stem)
    if not m:
        return stem
    return f"i80_{m.group(1)}_f{m.group(2)}_l{m.group(3)}"


def _make_pair(pair_id: str, cols: dict[str, np.ndarray], lane: int, source: str) -> Pair:
    arrays = {}
    for c in COLUMNS:
        a = np.array(cols[c], dtype=np.float64)
        a.setflags(write=False)
        arrays[c] = a
    return Pair(pair_id=pair_id, lane=int(lane), source=source, **arrays)


def _load_npz(path: Path) -> list[Pair]:
    try:
        with np.load(path, allow_pickle=False) as z:
            ids = [str(s) for s in z["pair_id"]]
            off = z["offsets"]
            cols = {c: z[c] for c in COLUMNS}
            lane = z["lane"]
            source = [str(s) for s in z["source"]]
    except (OSError, ValueError, KeyError, EOFError) as err:  # not an npz, pickled, or other columns
        raise ValueError(f"{path}: not a pairs file of this format ({type(err).__name__}: "
                         f"{' '.join(str(err).split())[:80]})") from None
    out = []
    for i, pid in enumerate(ids):
        sl = slice(int(off[i]), int(off[i + 1]))
        out.append(_make_pair(pid, {c: cols[c][sl] for c in COLUMNS}, int(lane[i]), source[i]))
    return out


def _read_csv_columns(path: Path) -> dict[str, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    data = np.array(body, dtype=np.float64).reshape(len(body), len(header))
    return {h: data[:, j] for j, h in enumerate(header)}


def _load_shared_folder(folder: Path) -> list[Pair]:
    with open(folder / "manifest.csv", newline="") as f:
        manifest = list(csv.DictReader(f))
    out = []
    for row in manifest:
        units = (row.get("units") or "ft").strip().lower()
        if units in ("ft", "feet"):
            factor = _TO_SI_FROM_FT
        elif units in ("m", "si"):
            factor = {c: 1.0 for c in COLUMNS}
        else:
            raise ValueError(f"{folder / 'manifest.csv'}: unknown units '{units}' for {row['path']}")
        raw = _read_csv_columns(folder / row["path"])
        missing = [c for c in COLUMNS if c not in raw]
        if missing:
            raise ValueError(f"{folder / row['path']}: missing columns {missing}")
        cols = {c: raw[c] * factor[c] for c in COLUMNS}
        lane = int(float(row.get("lane") or 0))
        name = Path(row["path"]).name
        out.append(_make_pair(pair_id_from_filename(name), cols, lane, name))
    return out


def load_pairs(path: str | Path | None = None) -> list[Pair]:
    """The pairs in ``path``: the vendored SI copy by default, a folder or ``.npz`` of that
    format, or a folder in the original shared format (manifest.csv + CSVs in feet)."""
    p = Path(path) if path is not None else VENDORED_DIR
    if p.is_file() and p.suffix == ".npz":
        pairs = _load_npz(p)
    elif p.is_dir() and (p / NPZ_NAME).exists():
        pairs = _load_npz(p / NPZ_NAME)
    elif p.is_dir() and (p / "manifest.csv").exists():
        pairs = _load_shared_folder(p)
    else:
        raise FileNotFoundError(f"{p}: neither a {NPZ_NAME} nor a folder with manifest.csv")
    ids = [q.pair_id for q in pairs]
    if len(set(ids)) != len(ids):
        raise ValueError(f"{p}: duplicate pair ids")
    return pairs


def _split_key(pair_id: str, seed: int) -> bytes:
    return hashlib.sha256(f"ngsim-split:{seed}:{pair_id}".encode()).digest()


def split_pairs(pairs, seed: int = 0, val_frac: float = 0.2) -> tuple[list[Pair], list[Pair]]:
    """(train, val), deterministic by pair id: the pairs are ranked by a SHA-256 hash of
    (seed, pair id) and the first round(val_frac * n) form the validation split. The result
    does not depend on the order of ``pairs``; both lists keep the input order."""
    if not 0.0 <= val_frac <= 1.0:
        raise ValueError("val_frac must be in [0, 1]")
    pairs = list(pairs)
    n_val = int(round(val_frac * len(pairs)))
    ranked = sorted(pairs, key=lambda q: _split_key(q.pair_id, seed))
    val_ids = {q.pair_id for q in ranked[:n_val]}
    return [q for q in pairs if q.pair_id not in val_ids], [q for q in pairs if q.pair_id in val_ids]


IRL_SPLITS = ("irl-train", "irl-val", "irl-test")


def select_split(pairs, split: str = "all", seed: int = 0, val_frac: float = 0.2) -> list[Pair]:
    """'all', 'train' or 'val' of ``pairs`` (see :func:`split_pairs`), or 'irl-train',
    'irl-val', 'irl-test': the DriveIRL trainer's 3:1:1 split of the pairs
    (:func:`driveirl.learning.data.split.split_of`, split seed ``seed``), so that a trained model is
    evaluated on pairs it never trained on."""
    if split == "all":
        return list(pairs)
    if split in IRL_SPLITS:
        from driveirl.learning.data.split import split_of

        return [q for q in pairs if split_of(q.pair_id, seed) == split[4:]]
    train, val = split_pairs(pairs, seed=seed, val_frac=val_frac)
    if split == "train":
        return train
    if split == "val":
        return val
    raise ValueError(f"split must be all, train, val or one of {', '.join(IRL_SPLITS)}, not '{split}'")


def _write_npz(path: Path, arrays: dict[str, np.ndarray]) -> None:
    """Like np.savez_compressed, but with fixed zip metadata so the bytes are reproducible."""
    tmp = path.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", compression=zipfile.ZIP_DEFLATED, compresslevel=9) as zf:
        for name, arr in arrays.items():
            buf = io.BytesIO()
            np.lib.format.write_array(buf, np.ascontiguousarray(arr), allow_pickle=False)
            info = zipfile.ZipInfo(name + ".npy", date_time=_ZIP_DATE)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, buf.getvalue(), compresslevel=9)
    tmp.replace(path)


def save_pairs(pairs: list[Pair], path: str | Path) -> Path:
    """Write ``pairs`` as one ``pairs.npz`` that :func:`load_pairs` reads (samples concatenated
    with ``offsets``; columns but ``t`` in float32), byte-for-byte deterministic."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    offsets = np.zeros(len(pairs) + 1, np.int64)
    offsets[1:] = np.cumsum([p.n for p in pairs])
    arrays: dict[str, np.ndarray] = {
        "pair_id": np.array([p.pair_id for p in pairs], dtype="U"),
        "source": np.array([p.source for p in pairs], dtype="U"),
        "lane": np.array([p.lane for p in pairs], np.int16),
        "offsets": offsets,
        "t": np.concatenate([p.t for p in pairs]).astype(np.float64),
    }
    for c in FLOAT32_COLUMNS:
        arrays[c] = np.concatenate([getattr(p, c) for p in pairs]).astype(np.float32)
    _write_npz(path, arrays)
    return path

"""Regenerate the vendored SI copy of the NGSIM I-80 pairs from the shared original folder.

    python -m driveirl.learning.data.vendor_ngsim [--src ../shared/data/ngsim_i80] [--dst driveirl/learning/data/ngsim_i80]

Writes ``pairs.npz`` (every pair's samples concatenated, with ``offsets``) and ``manifest.csv``
(one SI row per pair). The output is byte-for-byte deterministic: fixed zip timestamps, fixed
member order, fixed float formatting. README.md in the destination is hand-written and kept.
"""
from __future__ import annotations

import argparse
import csv
import sys
from pathlib import Path

from driveirl.learning.data.ngsim import NPZ_NAME, VENDORED_DIR, load_pairs, save_pairs

DEFAULT_SRC = Path(__file__).resolve().parents[3].parent / "shared" / "data" / "ngsim_i80"


def vendor(src: Path, dst: Path) -> list:
    pairs = load_pairs(src)  # the shared format: feet converted to SI on load
    dst.mkdir(parents=True, exist_ok=True)
    save_pairs(pairs, dst / NPZ_NAME)

    fields = ["pair_id", "period", "follower_id", "leader_id", "lane", "t_start_s", "t_end_s",
              "duration_s", "n_points", "mean_speed_mps", "min_net_gap_m", "mean_net_gap_m",
              "max_net_gap_m", "leader_length_m", "source_file"]
    with open(dst / "manifest.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(fields)
        for p in pairs:
            _, period, fol, lead = p.pair_id.split("_")
            g = p.net_gap
            w.writerow([p.pair_id, period, fol[1:], lead[1:], p.lane, f"{p.t[0]:.1f}", f"{p.t[-1]:.1f}",
                        f"{p.duration_s:.1f}", p.n, f"{p.v_follower.mean():.4f}", f"{g.min():.4f}",
                        f"{g.mean():.4f}", f"{g.max():.4f}", f"{p.leader_length[0]:.4f}", p.source])
    return pairs


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m driveirl.learning.data.vendor_ngsim", description=__doc__.splitlines()[0])
    ap.add_argument("--src", type=Path, default=DEFAULT_SRC, help=f"shared folder (default {DEFAULT_SRC})")
    ap.add_argument("--dst", type=Path, default=VENDORED_DIR, help=f"output folder (default {VENDORED_DIR})")
    args = ap.parse_args(argv)
    pairs = vendor(args.src, args.dst)
    size = (args.dst / NPZ_NAME).stat().st_size
    print(f"wrote {len(pairs)} pairs, {sum(p.n for p in pairs)} samples: {args.dst / NPZ_NAME} ({size / 1e6:.2f} MB), "
          f"{args.dst / 'manifest.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

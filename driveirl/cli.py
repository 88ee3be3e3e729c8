"""``driveirl`` command line: bench, train, eval-cf, experiment."""
from __future__ import annotations

import argparse
import sys

from driveirl.argtypes import OneLineParser, int_at_least


def build_parser() -> argparse.ArgumentParser:
    ap = OneLineParser(prog="driveirl", description="DriveIRL planner tools")
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("bench", help="latency of one planning step on a synthetic scene")
    b.add_argument("--proposals", type=int_at_least(1), default=150, help="number of proposals (default 150)")
    b.add_argument("--agents", type=int_at_least(0), default=40, help="road users in the scene (default 40)")
    b.add_argument("--iters", type=int_at_least(1), default=200, help="timed plan() calls (default 200)")
    b.add_argument("--warmup", type=int_at_least(0), default=20, help="untimed warm-up calls (default 20)")
    b.add_argument("--threads", type=int_at_least(1), default=1, help="torch threads (default 1)")
    b.add_argument("--seed", type=int, default=0, help="scene seed (default 0)")
    b.add_argument("--no-safety-filter", action="store_true", help="skip the safety filter")
    b.add_argument("--planner", default="driveirl",
                   help="registered planner to time, e.g. pdm_closed or idm (default driveirl)")
    t = sub.add_parser("train", help="max-entropy IRL training of the scoring network")
    t.add_argument("config", help="training config YAML, e.g. driveirl/learning/configs/train_default.yaml")
    t.add_argument("--out", help="checkpoint path (default: the config's out)")
    t.add_argument("--epochs", type=int_at_least(0), help="override the number of epochs")
    t.add_argument("--workers", type=int_at_least(1), help="feature-cache worker processes (default: the config's)")
    t.add_argument("--cache-dir", dest="cache_dir", help="feature cache folder (default: the config's)")
    t.add_argument("--threads", type=int_at_least(1), help="torch threads for training (default: the config's)")
    from driveirl.evaluation.carfollow import add_eval_cf_parser

    add_eval_cf_parser(sub)
    from driveirl.evaluation.experiment import add_parser as add_experiment_parser

    add_experiment_parser(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == "bench":
        from driveirl.evaluation.bench import main as bench_main

        return bench_main(args)
    if args.command == "train":
        from driveirl.learning.train import main as train_main

        return train_main(args)
    if args.command in ("eval-cf", "experiment"):
        return args.func(args)
    return 2


if __name__ == "__main__":
    sys.exit(main())

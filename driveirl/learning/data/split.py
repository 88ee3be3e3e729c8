"""The project's 3:1:1 train / val / test split by scenario id (a recorded run, an NGSIM pair).

Shared by training and by evaluations that must stay on data the model never trained on.
"""
from __future__ import annotations

import hashlib


def split_of(scenario_id: str, split_seed: int = 0) -> str:
    """'train' | 'val' | 'test' (3:1:1) from a hash of the scenario id."""
    h = int(hashlib.sha256(f"{split_seed}:{scenario_id}".encode()).hexdigest()[:8], 16) % 5
    return "train" if h < 3 else ("val" if h == 3 else "test")

"""Allocator tuning for the planning hot path (glibc only; a no-op elsewhere).

The planner's vectorised stages create many short-lived numpy temporaries of 0.1 - 5 MB.
glibc serves allocations above its mmap threshold (128 KiB at start) with fresh mmap'ed
pages and unmaps them on free, so every such temporary pays page faults; in virtual machines
a page fault is expensive and this alone made a planning step several times slower (measured:
``a * b + a * b`` on 23k float64 went from 340 us to 20 us). Raising the mmap and trim
thresholds keeps those blocks in the heap for reuse. It changes process-wide malloc
behaviour (memory is returned to the OS less eagerly), hence opt-out in DriveIRLPlanner.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import sys

_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
_done = False


def tune_allocator(mmap_threshold: int = 64 << 20, trim_threshold: int = 256 << 20) -> bool:
    """Raise glibc's mmap / trim thresholds once per process; True when applied."""
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    ok = bool(mallopt(_M_MMAP_THRESHOLD, int(mmap_threshold))) and bool(
        mallopt(_M_TRIM_THRESHOLD, int(trim_threshold)))
    _done = ok
    return ok

"""Compiled kernels' common ground: numba's options, and a vectorisable float32 exp.

The planner's hot loops are small arrays (10^4-10^5 values) passed through many numpy calls,
each a full pass over memory with its own dispatch; numba fuses them into one pass (issue 19).
``kernel`` compiles with numba's on-disk cache (``cache=True``: a fresh process loads the
machine code instead of compiling, see docs/performance.md) and numpy's error model (no
ZeroDivisionError checks, which keep a loop from vectorising). No fast-math: a kernel computes
its formulas in IEEE arithmetic as written (no fused multiply-adds, no reassociation), so one
that follows the numpy code it replaces operation by operation gives the same bits, and the
elementwise loops still vectorise (measured: fast-math made ``exp_inplace`` 13 % faster).

numpy's float32 ``exp`` costs about 5-6 ns a value on the 2-core VM (no SIMD path is taken
there), a libm ``expf`` called from a loop about 11 ns; ``exp_inplace`` below vectorises and
costs about 1.7 ns, with a relative error below 2.5e-7 (float32 rounding is 6e-8).
"""
from __future__ import annotations

import math

import numba
import numpy as np



def kernel(*signatures: str):
    """numba.njit with these type signatures, compiled (or loaded from the on-disk cache) when
    the module is imported, never inside a timed plan call: a lazily compiled kernel made a
    fresh process's first plan take seconds, over the takeover monitor's planner timeout, so
    the same run differed with and without a warm cache. Arrays of layout "A" ([:, :]) accept
    any strides; the call sites pass the dtypes named here."""
    return numba.njit(list(signatures), cache=True, error_model="numpy")


_LOG2E = np.float32(1.4426950408889634)
_LN2_HI = np.float32(0.693145751953125)  # ln 2 split in two so that n * ln2_hi is exact
_LN2_LO = np.float32(1.4286068203094172e-06)
_ROUND = np.float32(12582912.0)  # 1.5 * 2^23: adding and subtracting it rounds to the nearest integer
_LIM = np.float32(87.0)  # exp(+-87) is still a normal float32


@kernel("void(float32[:, :, ::1])", "void(float64[:, :, ::1])")
def exp_inplace(x):
    """x[:] = exp(x) for a C-contiguous 3-D float32 array (clamped to exp(+-87)). exp(z) = 2^n exp(f), n = round(z / ln 2), |f| <= ln 2 / 2,
    exp(f) by its degree-7 Taylor polynomial, 2^n assembled in the exponent bits; two passes so
    that both vectorise (the bit pattern is read back through a float32 view)."""
    xf = x.reshape(x.size)  # a view (numba reshapes only contiguous arrays)
    if xf.itemsize != 4:  # float64 (the scorer's reference mode): libm, not the float32 trick
        for i in range(xf.size):
            xf[i] = math.exp(xf[i])
        return
    bf = np.empty(xf.size, np.int32)
    for i in range(xf.size):
        z = min(max(xf[i], -_LIM), _LIM)
        n = (z * _LOG2E + _ROUND) - _ROUND
        f = (z - n * _LN2_HI) - n * _LN2_LO
        xf[i] = np.float32(1.0) + f * (np.float32(1.0) + f * (np.float32(0.5) + f * (
            np.float32(1.0 / 6.0) + f * (np.float32(1.0 / 24.0) + f * (np.float32(1.0 / 120.0) + f * (
                np.float32(1.0 / 720.0) + f * np.float32(1.0 / 5040.0)))))))
        bf[i] = (np.int32(n) + np.int32(127)) << 23
    scale = bf.view(np.float32)
    for i in range(xf.size):
        xf[i] *= scale[i]

"""Comfort of a run: smoothed ego dynamics and the paper's six comfort bounds (pure numpy/scipy).

Split from :mod:`cosim.metrics` (which re-exports every name here); definitions in
docs/metrics.md, "Comfort".
"""
from __future__ import annotations

import math

import numpy as np

from driveirl.runlog import RunLog

COMFORT_BOUNDS = {  # name: (lower, upper) on the signal, strict inequalities
    "lon_accel": (-4.05, 2.40),  # [m/s^2]
    "lat_accel": (-4.89, 4.89),  # [m/s^2]
    "yaw_rate": (-0.95, 0.95),  # [rad/s]
    "yaw_accel": (-1.93, 1.93),  # [rad/s^2]
    "jerk_lon": (-4.13, 4.13),  # [m/s^3]
    "jerk": (-8.37, 8.37),  # [m/s^3] (magnitude, >= 0)
}
SAVGOL_WINDOW_S = 1.5  # [s] ~15 samples at 0.1 s
SAVGOL_POLYORDER = 2


# ---- signals ------------------------------------------------------------------------------
def savgol_window(n: int, dt: float, window_s: float = SAVGOL_WINDOW_S) -> int:
    """Odd Savitzky-Golay window [samples]: round(window_s / dt) made odd, at most n (odd)."""
    w = max(int(round(window_s / dt)), 3)
    if w % 2 == 0:
        w += 1
    w = min(w, n if n % 2 == 1 else n - 1)
    return w


def _savgol(y: np.ndarray, window: int, polyorder: int, deriv: int, dt: float) -> np.ndarray:
    """scipy.signal.savgol_filter(y, window, polyorder, deriv, delta=dt, mode="interp") in numpy.

    The least-squares polynomial of degree ``polyorder`` over each window of ``window`` samples,
    its ``deriv``-th derivative [units of y / s^deriv] evaluated at the window's centre; the
    first and last window//2 samples use the first and last full window's polynomial (scipy's
    "interp"). The same numbers as scipy to rounding (tests/test_metrics.py), without importing
    scipy.signal, which costs 0.8 s a process (and far more on a busy machine).
    """
    if window <= deriv or window < 3:  # too short to estimate a derivative
        return np.zeros_like(y) if deriv > 0 else y.copy()
    order = min(polyorder, window - 1)
    if deriv > order:
        return np.zeros_like(y)
    half, n = window // 2, y.size
    x = np.arange(-half, half + 1, dtype=float)
    fit = np.linalg.pinv(np.vander(x, order + 1, increasing=True))  # (order + 1, window): y -> coefficients
    coef = np.lib.stride_tricks.sliding_window_view(np.asarray(y, float), window) @ fit.T  # (n - window + 1, order + 1)
    i = np.arange(n)
    start = np.clip(i - half, 0, n - window)  # the window each sample is evaluated in
    at = (i - start - half).astype(float)  # [samples] from that window's centre
    k = np.arange(deriv, order + 1)
    falling = np.array([math.perm(int(j), deriv) for j in k], float)  # d^deriv/dx^deriv x^j = j!/(j-deriv)! x^(j-deriv)
    out = (coef[start][:, k] * falling * at[:, None] ** (k - deriv)).sum(axis=1)
    return out / dt ** deriv


def comfort_signals(log: RunLog, window_s: float = SAVGOL_WINDOW_S, polyorder: int = SAVGOL_POLYORDER,
                    steps: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Smoothed ego dynamics per step, each (T,):

    - lon_accel [m/s^2] = S'(v)          - jerk_lon [m/s^3] = S''(v)
    - yaw_rate [rad/s] = S'(unwrap(yaw))  - yaw_accel [rad/s^2] = S''(unwrap(yaw))
    - lat_accel [m/s^2] = S(v) * yaw_rate (centripetal, no side slip)
    - jerk_lat [m/s^3] = lon_accel * yaw_rate + S(v) * yaw_accel (= d lat_accel / dt)
    - jerk [m/s^3] = hypot(jerk_lon, jerk_lat) (norm of d/dt of (lon_accel, lat_accel))

    S^(k) is scipy.signal.savgol_filter (computed in numpy: :func:`_savgol`) with polyorder ``polyorder`` (2), deriv=k, delta=dt,
    mode="interp", window :func:`savgol_window` (15 samples at dt = 0.1 s; shrunk to the
    largest odd length <= T for short logs; all-zero derivatives for T < 3). Every signal is a
    single-stage derivative of a logged quantity, and the ends use the polynomial fitted to
    the last full window rather than padding, so the ends do not blow up. The logged ``ego_a``
    is not used (it may be a command); a_lon is derived from the logged speed.

    ``steps``: a (T,) bool mask (one driver's steps); each of its runs of consecutive steps is
    smoothed on its own, as a log of its own, so no window reaches across a handover into the
    other driver's motion; nan outside the mask.
    """
    dt = float(log.dt)
    v = np.asarray(log.ego_v, float)
    yaw = np.unwrap(np.asarray(log.ego_yaw, float))
    if steps is None:
        return _signals(v, yaw, dt, window_s, polyorder)
    out = {name: np.full(log.n_steps, np.nan) for name in SIGNALS}
    edges = np.flatnonzero(np.diff(np.concatenate([[0], np.asarray(steps, np.int8), [0]])))
    for a, b in zip(edges[::2], edges[1::2]):  # the runs [a, b) of consecutive steps
        for name, x in _signals(v[a:b], yaw[a:b], dt, window_s, polyorder).items():
            out[name][a:b] = x
    return out


SIGNALS = ("lon_accel", "lat_accel", "yaw_rate", "yaw_accel", "jerk_lon", "jerk_lat", "jerk")


def _signals(v: np.ndarray, yaw: np.ndarray, dt: float, window_s: float, polyorder: int) -> dict[str, np.ndarray]:
    """:func:`comfort_signals` of one stretch of speeds v [m/s] and unwrapped yaws [rad]."""
    w = savgol_window(v.size, dt, window_s)
    v_s = _savgol(v, w, polyorder, 0, dt)
    a_lon = _savgol(v, w, polyorder, 1, dt)
    j_lon = _savgol(v, w, polyorder, 2, dt)
    yr = _savgol(yaw, w, polyorder, 1, dt)
    ya = _savgol(yaw, w, polyorder, 2, dt)
    a_lat = v_s * yr
    j_lat = a_lon * yr + v_s * ya
    return dict(zip(SIGNALS, (a_lon, a_lat, yr, ya, j_lon, j_lat, np.hypot(j_lon, j_lat))))


def comfort_checks(signals: dict[str, np.ndarray]) -> dict[str, bool]:
    """Each of the six comfort bounds (COMFORT_BOUNDS, strict) holds at every step."""
    out = {}
    for name, (lo, hi) in COMFORT_BOUNDS.items():
        x = signals[name]
        out[name] = bool(x.size == 0 or (x.min() > lo and x.max() < hi))
    return out

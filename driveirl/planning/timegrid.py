"""Time-grid helpers of the features: proposals and forecasts sampled on one fixed step.

Trajectories are (B, T, ...) arrays on a uniform time grid t (T,) [s]; these extend them at
constant velocity and sample them (linearly, angles wrapped) at other times.
"""
from __future__ import annotations

import math

import numpy as np

from driveirl.geometry import wrap_angle


def grid_step(t: np.ndarray) -> float:
    return float(t[1] - t[0]) if len(t) > 1 else 0.1


def extend(t: np.ndarray, xy: np.ndarray, yaw: np.ndarray, v: np.ndarray, t_end: float):
    """Extend (B, T, ...) trajectories at constant velocity to cover t_end.

    Returns t_ext (T',), xy (B, T', 2), yaw (B, T'), v (B, T'), n_extra.
    """
    dt = grid_step(t)
    n_extra = max(0, int(math.ceil((t_end - float(t[-1])) / dt - 1e-6)))
    if n_extra == 0:
        return t, xy, yaw, v, 0
    k = np.arange(1, n_extra + 1) * dt  # (E,)
    last_xy, last_yaw, last_v = xy[:, -1], yaw[:, -1], v[:, -1]  # (B, 2), (B,), (B,)
    step = last_v[:, None] * k[None, :]  # (B, E)
    ext_xy = last_xy[:, None, :] + step[..., None] * np.stack(
        [np.cos(last_yaw), np.sin(last_yaw)], axis=-1)[:, None, :]
    t_ext = np.concatenate([t, float(t[-1]) + k])
    xy = np.concatenate([xy, ext_xy], axis=1)
    yaw = np.concatenate([yaw, np.repeat(last_yaw[:, None], n_extra, axis=1)], axis=1)
    v = np.concatenate([v, np.repeat(last_v[:, None], n_extra, axis=1)], axis=1)
    return t_ext, xy, yaw, v, n_extra


def interp_weights(t: np.ndarray, times: np.ndarray):
    """Indices i0 (K,) and weights w (K,) so that x(times) = (1 - w) x[i0] + w x[i0 + 1]."""
    dt = grid_step(t)
    u = (np.asarray(times, float) - float(t[0])) / dt
    ur = np.round(u)
    u = np.where(np.abs(u - ur) < 1e-6, ur, u)
    if len(t) == 1:
        return np.zeros(len(u), int), np.zeros(len(u))
    i0 = np.clip(np.floor(u).astype(int), 0, len(t) - 2)
    w = np.clip(u - i0, 0.0, 1.0)
    return i0, w


def sample(arr: np.ndarray, i0: np.ndarray, w: np.ndarray, angle: bool = False) -> np.ndarray:
    """Sample (B, T, ...) along axis 1 at the interpolation points (on grid points, w = 0, the
    samples themselves: a0 + 0 (a1 - a0) is a0 for finite values)."""
    if arr.shape[1] == 1:
        return np.repeat(arr, len(i0), axis=1)
    a0 = np.take(arr, i0, axis=1)
    if not w.any():
        return wrap_angle(a0) if angle else a0
    a1 = np.take(arr, i0 + 1, axis=1)
    ww = w.reshape((1, -1) + (1,) * (arr.ndim - 2))
    if angle:
        return wrap_angle(a0 + ww * wrap_angle(a1 - a0))
    return a0 + ww * (a1 - a0)



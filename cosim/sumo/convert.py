"""SUMO <-> planner frame: SUMO reports the front-bumper centre and a compass angle [deg]
(0 = north, clockwise); the planner frame uses the box centre and yaw [rad] CCW from +x."""
from __future__ import annotations

import math

import numpy as np


def angle_to_yaw(angle_deg):
    """SUMO compass angle [deg] -> yaw [rad] in [-pi, pi)."""
    yaw = np.radians(90.0 - np.asarray(angle_deg, dtype=float))
    return (yaw + np.pi) % (2.0 * np.pi) - np.pi


def yaw_to_angle(yaw: float) -> float:
    """yaw [rad] -> SUMO compass angle [deg] in [0, 360)."""
    return (90.0 - math.degrees(yaw)) % 360.0


def front_to_centre(front_xy, yaw, length):
    """Box centre from the front-bumper position (vectorised)."""
    front_xy = np.asarray(front_xy, dtype=float)
    half = np.asarray(length, dtype=float) / 2.0
    return front_xy - np.stack([np.cos(yaw) * half, np.sin(yaw) * half], axis=-1)


def centre_to_front(x: float, y: float, yaw: float, length: float) -> tuple[float, float]:
    return x + math.cos(yaw) * length / 2.0, y + math.sin(yaw) * length / 2.0

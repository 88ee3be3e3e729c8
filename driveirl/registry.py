"""Planner construction by name: built-ins, or ``module:Class`` for a user's own planner."""
from __future__ import annotations

import importlib
import os
import sys

from driveirl.api import Planner, PlannerConfigError

BUILTIN = ("driveirl", "idm", "idm_ngsim", "constant_speed", "pdm_closed", "expert_projection")

# IDM calibrated on the NGSIM I-80 pairs (reference/NOTES.md, "Car-following on real human
# data": pooled calibration, held-out spacing RMSE 3.18 m); the options given override these.
IDM_NGSIM = dict(target_speed_mps=35.0, headway_s=1.2, accel_mps2=1.30, decel_mps2=1.5,
                 min_gap_m=2.38, delta=4.0)


class PlannerLoadError(ValueError):
    """The planner name or options are unusable; the message is one line."""


def make_planner(name: str, options: dict | None = None) -> Planner:
    options = dict(options or {})
    try:
        if name == "idm":
            from driveirl.baselines.idm import IDMPlanner
            planner = IDMPlanner(**options)
        elif name == "idm_ngsim":
            from driveirl.baselines.idm import IDMPlanner
            planner = IDMPlanner(**{**IDM_NGSIM, **options})
            planner.name = "idm_ngsim"
        elif name == "constant_speed":
            from driveirl.baselines.constant_speed import ConstantSpeedPlanner
            planner = ConstantSpeedPlanner(**options)
        elif name == "pdm_closed":
            from driveirl.baselines.pdm_closed import PDMClosedPlanner
            planner = PDMClosedPlanner(**options)
        elif name == "driveirl":
            from driveirl.planning.planner import DriveIRLPlanner
            planner = DriveIRLPlanner(**options)
        elif name == "expert_projection":
            from driveirl.evaluation.oracle import ExpertProjectionPlanner
            planner = ExpertProjectionPlanner(**options)
        elif ":" in name:
            mod_name, _, cls_name = name.partition(":")
            if os.getcwd() not in sys.path:  # like `python -m`: the user's own modules in cwd
                sys.path.append(os.getcwd())
            try:
                cls = getattr(importlib.import_module(mod_name), cls_name)
            except (ImportError, AttributeError) as err:
                raise PlannerLoadError(f"cannot load planner '{name}': {err}") from None
            planner = cls(**options)
        else:
            raise PlannerLoadError(
                f"unknown planner '{name}' (expected one of {', '.join(BUILTIN)}, expert, or module:Class)")
    except PlannerLoadError:
        raise
    except TypeError as err:
        raise PlannerLoadError(f"planner '{name}': bad options {sorted(options)}: {err}") from None
    except (FileNotFoundError, PlannerConfigError) as err:  # options: {checkpoint: a missing or broken file}
        raise PlannerLoadError(f"planner '{name}': {err}") from None
    except Exception as err:  # a user's planner whose constructor raises: before any simulation
        msg = " ".join(f"{type(err).__name__}: {err}".split())[:300]
        raise PlannerLoadError(f"planner '{name}': its constructor raised {msg}") from None
    if not isinstance(planner, Planner):
        raise PlannerLoadError(f"planner '{name}' does not implement reset(map, route) and plan(inp)")
    return planner

"""Data sets for the DriveIRL planner (numpy only; nothing here imports SUMO or cosim).

- ``driveirl.learning.data.ngsim``: the NGSIM I-80 car-following pairs (real human drivers), vendored
  in SI units under ``driveirl/learning/data/ngsim_i80/`` (see its README.md for the provenance).
"""

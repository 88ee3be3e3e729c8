"""Evaluating planners without the harness, and the paper's tables.

- ``carfollow``   closed-loop car-following replay on NGSIM pairs (``driveirl eval-cf``);
- ``experiment``  the paper's tables rerun in closed loop (``driveirl experiment``; definitions
  in ``experiments/``);
- ``bench``       the ``plan()`` latency benchmark (``driveirl bench``);
- ``oracle``      the expert-projection planner of appendix A.1 (the trajectory set's ceiling).

Imports: anything in ``driveirl``; never SUMO (``experiment`` runs suites through the ``cosim``
command line in a subprocess).
"""

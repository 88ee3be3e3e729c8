"""The co-simulation harness: SUMO traffic around a planner-driven ego, the safety driver, the
metrics and the reports. The only package that imports SUMO (libsumo, traci, sumolib).

- ``cli``, ``run``, ``suite``, ``record``, ``calibration``, ``export``: the ``cosim`` commands
  (one run, a stress suite, recording demonstrations, fitting the expert's car-following
  parameters, a run log as CSV / Parquet tables);
- ``scenarios``: the scenario / suite / record file schema, randomized variants, scripted events;
- ``closed_loop``: one closed-loop run step by step: the runner, the ego's vehicle model and
  tracker, the takeover monitor, drivable-area checks;
- ``sumo``: SUMO itself: the simulation backend, frame conversion, network reading, the shipped
  networks;
- ``metrics`` (with ``route_metrics``, its route projections in bounded memory): the paper's and
  nuPlan's metrics as pure functions of a run log;
- ``segments``: the segment L2 (nuPlan's 15 s closed-loop segments, each from the expert's state);
- ``attribution``: who drove at each safety event (the planner or the takeover recovery) and
  the road user it involved;
- ``reports``: the per-run and suite reports (Markdown and self-contained HTML).

Imports: anything in ``driveirl`` (through its ``api``, ``registry`` and the run log).
"""
import time as _time

IMPORTED_AT = _time.perf_counter()  # [s] perf_counter when the harness was first imported (run start-up)

"""`cosim search`: falsification search over a scenario's randomizable parameters for the
variants where a planner fails (a takeover or an at-fault collision), with optuna's samplers.

Modules: ``space`` (the scenario's distributions as a search space, to and from optuna, and the
scenario with drawn values fixed), ``objective`` (the robustness margin to minimize and the
failure rule), ``dedupe`` (failures grouped into distinct ones), ``search`` (the ask-and-tell
loop on the suite's workers, durable and resumable; search.json and the found scenarios),
``report`` (report.md / report.html), ``cli`` (the ``cosim search`` sub-command).

Imports: ``cosim.scenarios`` (variation, schema), ``cosim.suite`` (workers, records, folder
lock), ``cosim.reports`` (records, document blocks), ``cosim.metrics`` (constants),
``driveirl.registry`` / ``argtypes`` / ``yamlfile``; optuna only where a search runs and
matplotlib only where a figure is drawn. Never the closed loop directly (runs go through
``cosim.suite.run_task``).
"""

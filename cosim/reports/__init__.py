"""What a user reads: ``run_report`` (one run's report.md / report.html and replay), ``suite_report``
(the takeover-rate report of a suite), both built from ``document``'s blocks (Markdown and
self-contained HTML).

Imports: ``driveirl.api`` / ``runlog`` / ``geometry``, ``cosim.metrics``, ``cosim.sumo`` (network
shapes for figures); never the closed loop.
"""

"""What a user reads: ``run_report`` (one run's report.md / report.html and replay),
``suite_summary`` (a suite's statistics: takeover rates with intervals, the comparison with an
earlier suite) and ``suite_report`` (its takeover-rate report), both reports built from
``document``'s blocks (Markdown and self-contained HTML).

Imports: ``driveirl.api`` / ``runlog`` / ``geometry``, ``cosim.metrics``, ``cosim.sumo`` (network
shapes for figures); never the closed loop.
"""

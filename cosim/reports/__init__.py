"""What a user reads: ``run_report`` (one run's report.md and self-contained report.html), with
``replay_data`` (the compact JSON of the page's interactive replay, drawn by ``viewer/replay.js``
and ``viewer/replay.css``, package data inlined into the page), ``criteria`` (the sub-checks
behind each verdict, with their first failure) and ``run_figures`` (report.md's still figures,
matplotlib); ``suite_summary`` (a suite's statistics: takeover rates with intervals, the
comparison with an earlier suite), ``paired`` (planners compared variant by variant: outcome
table, exact rate-ratio test, paired bootstrap) and ``suite_report`` (its takeover-rate report), both reports
built from ``document``'s blocks (Markdown and self-contained HTML); ``suite_page`` (the suite page's
sortable, filterable table of every run and each variant's planners overlaid, drawn by
``viewer/suite.js`` and ``viewer/suite.css``, inlined like the replay's).

Imports: ``driveirl.api`` / ``runlog`` / ``geometry``, ``cosim.metrics``, ``cosim.attribution``
(road users named), ``cosim.scenarios.schema`` (the takeover rules' default settings),
``cosim.sumo`` (network shapes for the map); never the closed loop.
"""

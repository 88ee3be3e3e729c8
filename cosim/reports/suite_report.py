"""The stress suite's takeover-rate report: ``summary.json``, ``report.md`` and a self-contained
``report.html`` (with figures) from the run records of ``results.jsonl``, written by
:func:`write_suite_report` from the summary of :mod:`cosim.reports.suite_summary`.

report.html also gets :mod:`cosim.reports.suite_page`'s interactive table of every run and the
overlays of each variant's planners; report.md a line pointing there.

Every number is defined in docs/suite_report.md. Drawing goes through ``matplotlib.figure.Figure``
with the Agg canvas (no pyplot), as cosim/reports/run_report.py.
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from matplotlib.figure import Figure

from cosim.reports import suite_page
from cosim.reports.document import html_page, markdown, png
from cosim.reports.suite_summary import (SummaryError, comparison_block, compare, dumps, load_records,
                                          load_summary, summarize)

FILES = {"summary": "summary.json", "markdown": "report.md", "html": "report.html",
         "takeover_rate": "takeover_rate.png", "scores": "scores.png"}


# ---- formatting -----------------------------------------------------------------------------------
def _f(x, nd: int = 3) -> str:
    """A number for a table: '-' for None, 3 significant digits (no exponent below 1e6)."""
    if x is None:
        return "-"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if x == 0:
        return "0"
    if abs(x) >= 10 ** nd:
        return f"{x:.0f}"
    digits = max(0, nd - 1 - math.floor(math.log10(abs(x))))
    return f"{x:.{digits}f}"


def _fi(iv: dict | None, inf_hi: bool = False) -> str:
    """'value [lo, hi]'; '-' when undefined; a None value or upper bound reads as infinity when
    ``inf_hi`` (km per takeover without a takeover)."""
    if not iv or (iv.get("value") is None and iv.get("lo") is None):
        return "-"
    g = lambda v: "∞" if v is None and inf_hi else _f(v)  # noqa: E731
    return f"{g(iv.get('value'))} [{_f(iv.get('lo'))}, {g(iv.get('hi'))}]"


def _fp(x) -> str:
    return "-" if x is None else f"{x:.3g}"


def _pct(iv: dict | None) -> str:
    if not iv or iv.get("value") is None:
        return "-"
    return f"{100 * iv['value']:.1f}% [{100 * iv['lo']:.1f}, {100 * iv['hi']:.1f}]"


def _pct0(iv: dict | None) -> str:
    return "-" if not iv or iv.get("value") is None else f"{100 * iv['value']:.1f}%"


def _reasons_text(r: dict) -> str:
    return ", ".join(f"{k} {v}" for k, v in r.items()) if r else "-"


TAKEOVER_HEAD = ["runs", "ok", "errors", "km", "autonomous km", "autonomous", "takeovers",
                 "per 100 km [95% CI]", "km per takeover [95% CI]", "miles per takeover [95% CI]"]
SCORE_HEAD = ["collision rate [95% CI]", "recovery collision rate [95% CI]", "tailgate rate", "safety", "comfort", "progress",
              "L2 yaw [m]", "nuPlan"]


def _takeover_cells(g: dict) -> list:
    af = g.get("autonomous_fraction")
    return [g["runs"], g["ok_runs"], g["error_runs"], _f(g["distance_km"]), _f(g["autonomous_km"]),
            "-" if af is None else f"{100 * af:.1f}%", g["takeovers"], _fi(g["takeovers_per_100km"]),
            _fi(g["km_per_takeover"], inf_hi=True), _fi(g["miles_per_takeover"], inf_hi=True)]


def _score_cells(g: dict) -> list:
    return [_pct(g["collision_rate"]), _pct(g.get("recovery_collision_rate")), _pct0(g["tailgate_rate"]), _f(g["mean_safety"]),
            _f(g["mean_comfort"]), _f(g["mean_progress"]), _f(g["mean_l2_yaw_m"]), _f(g["mean_nuplan_score"])]


def _comparison_rows(entries: list[dict]) -> list[list]:
    rows = []
    for e in entries:
        pct = e["metric"] == "collision_rate"
        fmt = (lambda v: "-" if v is None else f"{100 * v:.1f}%") if pct else _f  # noqa: E731
        unit = "runs" if pct else "km"
        rows.append([e["status"], e["planner"], e["family"] or "(all)", e["metric"],
                     f"{fmt(e['old'])} ({e['old_count']} / {_f(e['old_exposure'])} {unit})",
                     f"{fmt(e['new'])} ({e['new_count']} / {_f(e['new_exposure'])} {unit})",
                     _fp(e["p_regression"]), _fp(e["p_improvement"])])
    return rows


COMPARISON_HEAD = ["status", "planner", "family", "metric", "previous", "now", "p (rose)", "p (fell)"]


PAIRED_HEAD = ["A", "B", "variants", "both fail", "only A", "only B", "neither", "McNemar p",
               "takeover rate A/B [95% CI]", "p", "nuPlan A - B [95% CI]"]


def _paired_blocks(pairs: list[dict]) -> list[tuple]:
    """Paired comparisons on the same variants (cosim/reports/paired.py): a table and a verdict
    sentence per pair of planners."""
    if not pairs:
        return []
    rows = []
    for c in pairs:
        o, r = c["outcomes"], c["takeover_rate_ratio"]
        nup = c["score_difference"]["nuplan_score"]
        diff = "-" if nup["mean"] is None else f"{nup['mean']:+.3f} [{nup['lo']:+.3f}, {nup['hi']:+.3f}]"
        ratio = "-" if r["p"] is None else f"{_f(r['ratio'], 2) if r['ratio'] is not None else '∞'} " \
            f"[{_f(r['lo'], 2)}, {_f(r['hi'], 2) if r['hi'] is not None else '∞'}]"
        rows.append([c["a"], c["b"], c["variants"], o["both_fail"], o["only_a"], o["only_b"], o["neither"],
                     _fp(o["p_mcnemar"]), ratio, _fp(r["p"]), diff])
    return [("h2", "Paired comparisons (each pair of planners on the variants both finished)"),
            ("p", "A variant fails for a planner when its run had a takeover or an at-fault collision. "
                  "McNemar: exact test on the variants only one of the two failed. Takeover rate ratio "
                  "per autonomous km with the exact conditional test (two-sided; the test --compare uses "
                  "against a previous report), nuPlan score difference with a paired bootstrap interval."),
            ("table", PAIRED_HEAD, rows), *(("p", c["sentence"]) for c in pairs)]


def _blocks(summary: dict, has_report) -> list[tuple]:
    """The report as a list of blocks: ("h1"|"h2"|"p", text), ("table", head, rows) where a cell
    is text or ("link", text, href), ("img", kind, caption)."""
    name = (summary.get("suite") or {}).get("name")
    t = summary["totals"]
    blocks: list[tuple] = [("h1", f"Stress suite report: {name}" if name else "Stress suite report"),
                           ("p", f"{t['runs']} runs ({t['ok_runs']} ok, {t['error_runs']} with errors); planners: "
                                 f"{', '.join(t['planners']) or '-'}; families: {', '.join(t['families']) or '-'}. "
                                 "Takeover rates are per autonomous distance (driven by the planner), with exact "
                                 "95% Poisson intervals; rates of runs with exact binomial intervals. "
                                 "∞: no takeover, so no finite upper bound. Definitions: docs/suite_report.md.")]
    comp = summary.get("comparison")
    if comp:
        reg = [e for e in comp["entries"] if e["flagged"]]
        blocks.append(("h2", f"Significant regressions ({len(reg)})"))
        if reg:
            blocks.append(("table", COMPARISON_HEAD, _comparison_rows(reg)))
        else:
            blocks.append(("p", "None: no takeover or collision rate rose significantly (one-sided p < 0.05) "
                                "against the previous report."))
    ranked = [(p, summary["planners"][p]) for p in summary.get("ranking") or sorted(summary["planners"])]
    blocks += [("h2", "Per planner: takeovers (safest first: by takeover rate, then collision rate)"),
               ("table", ["planner"] + TAKEOVER_HEAD, [[p] + _takeover_cells(g) for p, g in ranked]),
               ("h2", "Per planner: safety and scores"),
               ("table", ["planner"] + SCORE_HEAD, [[p] + _score_cells(g) for p, g in ranked]),
               *_paired_blocks(summary.get("paired") or []),
               ("h2", "Per planner and family: takeovers"),
               ("table", ["planner", "family"] + TAKEOVER_HEAD + ["reasons"],
                [[p, f] + _takeover_cells(g) + [_reasons_text(g["takeover_reasons"])]
                 for p, fams in summary["families"].items() for f, g in fams.items()]),
               ("h2", "Per planner and family: safety and scores"),
               ("table", ["planner", "family"] + SCORE_HEAD,
                [[p, f] + _score_cells(g) for p, fams in summary["families"].items() for f, g in fams.items()]),
               ("h2", "Per planner and takeover reason")]
    rrows = [[p, r, g["takeovers"], "-" if g["share_of_takeovers"] is None else f"{100 * g['share_of_takeovers']:.1f}%",
              _fi(g["takeovers_per_100km"]), _fi(g["km_per_takeover"], inf_hi=True), _fi(g["miles_per_takeover"], inf_hi=True)]
             for p, rs in summary["reasons"].items() for r, g in rs.items()]
    if rrows:
        blocks.append(("table", ["planner", "reason", "takeovers", "share", "per 100 km [95% CI]",
                                 "km per takeover [95% CI]", "miles per takeover [95% CI]"], rrows))
    else:
        blocks.append(("p", "No takeovers."))
    blocks += [("img", "takeover_rate", "Takeovers per 100 km of autonomous driving, per family and planner "
                                        "('all': every family), with exact 95% Poisson intervals; n/a: no "
                                        "autonomous distance."),
               ("img", "scores", "Mean nuPlan score and mean safety score per family and planner (ok runs); "
                                 "n/a: no ok run.")]
    blocks.append(("h2", "Worst runs"))
    wrows = []
    for p, runs in summary["worst_runs"].items():
        for w in runs:
            link = ("link", "report", w["report"]) if w["report"] and has_report(w["report"]) else "-"
            wrows.append([p, w["run_id"], w["family"], w["variant"], w["takeovers"], _reasons_text(w["reasons"]),
                          _f(w["nuplan_score"]), _f(w["safety"]), _f(w["collision"]), link])
    if wrows:
        blocks += [("p", "Per planner, by takeover count (most first), then nuPlan score (lowest first)."),
                   ("table", ["planner", "run", "family", "variant", "takeovers", "reasons", "nuPlan", "safety",
                              "collision", "report"], wrows)]
    else:
        blocks.append(("p", "No finished runs."))
    blocks.append(("h2", f"Errors ({len(summary['errors'])})"))
    if summary["errors"]:
        blocks.append(("table", ["run", "planner", "family", "variant", "error"],
                       [[e["run_id"], e["planner"], e["family"], e["variant"], e["error"]] for e in summary["errors"]]))
    else:
        blocks.append(("p", "None."))
    if comp:
        blocks += [("h2", "Comparison with the previous report"),
                   ("p", f"{comp['regressions']} significant regressions, {comp['improvements']} significant "
                         "improvements (one-sided p < 0.05; takeover rate: exact conditional Poisson test, "
                         "collision rate: Fisher's exact test; no multiple-comparison correction)."),
                   ("table", COMPARISON_HEAD, _comparison_rows(comp["entries"]))]
    return blocks


# ---- figures --------------------------------------------------------------------------------------
def _bars(ax, summary: dict, value, with_all: bool, yerr=None, legend: bool = True, labels: str = "zero") -> None:
    """Grouped bars: one group per family (plus 'all'), one bar per planner. A 0 is drawn as a
    thick line on the axis labelled "0" (a zero-height bar is invisible) and a missing value
    (None: no ok run, no distance) as "n/a", so neither reads as the other. ``labels``: "zero"
    labels only the zeros, "all" every bar with its value (2 decimals)."""
    planners = summary["totals"]["planners"]
    families = summary["totals"]["families"] + (["all"] if with_all else [])
    width = 0.8 / max(1, len(planners))
    colours = [f"C{i % 10}" for i in range(len(planners))]
    crowded = len(planners) * len(families) > 16
    text = dict(textcoords="offset points", ha="center", va="bottom", fontsize=6 if crowded else 7,
                rotation=90 if crowded else 0)
    for i, p in enumerate(planners):
        xs, ys, lo, hi = [], [], [], []
        for j, f in enumerate(families):
            g = summary["planners"][p] if f == "all" else summary["families"].get(p, {}).get(f)
            v = value(g) if g else None
            x = j - 0.4 + width * (i + 0.5)
            if v is None:
                ax.annotate("n/a", (x, 0), xytext=(0, 2), color="0.45", **text)
                continue
            xs.append(x)
            ys.append(v)
            if yerr:
                a, b = yerr(g)
                lo.append(max(0.0, v - a))
                hi.append(max(0.0, b - v))
            if v == 0:
                ax.plot([x - 0.4 * width, x + 0.4 * width], [0, 0], color=colours[i], lw=3, solid_capstyle="butt",
                        zorder=3)
            if v == 0 or labels == "all":
                ax.annotate("0" if v == 0 else f"{v:.2f}", (x, v), xytext=(0, 2),
                            bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.8), **text)
        if xs:
            ax.bar(xs, ys, width, color=colours[i], label=p,
                   yerr=[lo, hi] if yerr else None, capsize=3 if yerr else 0, error_kw={"elinewidth": 1})
    ax.set_xticks(range(len(families)), families, rotation=30 if len(families) > 4 else 0, ha="right" if len(families) > 4 else "center")
    ax.set_xlim(-0.6, len(families) - 0.4)
    ax.grid(axis="y", alpha=0.3)
    if legend and ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=8, loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=min(len(planners), 4), frameon=False)


def _figure_width(summary: dict) -> float:
    n = len(summary["totals"]["families"]) + 1
    return min(16.0, max(6.0, 0.9 * n * max(1, len(summary["totals"]["planners"])) ** 0.5 + 2))


def _takeover_figure(summary: dict) -> bytes:
    fig = Figure(figsize=(_figure_width(summary), 4), layout="constrained")
    ax = fig.add_subplot()

    def val(g):
        return g["takeovers_per_100km"]["value"]

    def err(g):
        return g["takeovers_per_100km"]["lo"], g["takeovers_per_100km"]["hi"]

    _bars(ax, summary, val, with_all=True, yerr=err)
    ax.set_ylabel("takeovers per 100 km")
    return png(fig)


def _scores_figure(summary: dict) -> bytes:
    fig = Figure(figsize=(_figure_width(summary), 6.5), layout="constrained")
    for i, (key, label) in enumerate((("mean_nuplan_score", "nuPlan score"), ("mean_safety", "safety score"))):
        ax = fig.add_subplot(2, 1, i + 1)
        _bars(ax, summary, lambda g, k=key: g[k], with_all=True, legend=i == 0, labels="all")
        ax.set_ylim(0, 1.15)  # room for the value labels
        ax.set_ylabel(f"mean {label}")
    return png(fig)


# ---- files ----------------------------------------------------------------------------------------
def write_suite_report(out_dir: Path, records: list[dict], summary: dict, previous: dict | None = None) -> dict[str, Path]:
    """Write summary.json, report.md, report.html and the figures (takeover_rate.png,
    scores.png) into the suite folder ``out_dir``; returns their paths by kind (keys of FILES).

    With ``previous`` (an earlier summary.json's content) the comparison (:func:`compare`) goes
    into summary.json under "comparison" and into the report, regressions first. Links to the
    runs' report.html are relative to ``out_dir`` and drawn only where the file exists.
    ``records`` are the run records the summary came from (the run folders, and report.html's
    interactive table of every run with the overlays of each variant's planners from their
    log.npz: :mod:`cosim.reports.suite_page`).
    """
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    summary = dict(summary)
    if previous is not None:
        summary["comparison"] = comparison_block(compare(summary, previous))
    dirs = {str(r.get("run_dir")).rstrip("/") for r in records if r.get("run_dir")}

    def has_report(rel: str) -> bool:
        return rel.rsplit("/", 1)[0] in dirs and (out_dir / rel).is_file()

    images = {"takeover_rate": _takeover_figure(summary), "scores": _scores_figure(summary)}
    paths = {}
    paths["summary"] = out_dir / FILES["summary"]
    paths["summary"].write_text(dumps(summary))
    for kind, data in images.items():
        paths[kind] = out_dir / FILES[kind]
        paths[kind].write_bytes(data)
    blocks = _blocks(summary, has_report)
    paths["markdown"] = out_dir / FILES["markdown"]
    paths["markdown"].write_text(markdown(suite_page.with_runs(blocks, page=False), FILES))
    data = suite_page.build(records, summary["totals"]["planners"], has_report, suite_page.log_loader(out_dir))
    page = html_page(suite_page.with_runs(blocks, page=True), images, FILES)
    paths["html"] = out_dir / FILES["html"]
    paths["html"].write_text(page.replace(f"<p>{suite_page.SLOT}</p>", suite_page.page_html(data), 1))
    return paths


def report_suite_dir(suite_dir: Path, previous: Path | None = None, suite: dict | None = None) -> dict[str, Path]:
    """(Re)write the report of a suite folder from its results.jsonl (and suite.yaml when
    ``suite`` is not given); ``previous`` is the path of an earlier summary.json."""
    suite_dir = Path(suite_dir)
    if suite is None and (suite_dir / "suite.yaml").exists():
        import yaml

        suite = yaml.safe_load((suite_dir / "suite.yaml").read_text())
    records = load_records(suite_dir / "results.jsonl")
    prev = load_summary(previous) if previous else None
    return write_suite_report(suite_dir, records, summarize(records, suite), prev)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m cosim.reports.suite_report", description="(re)write a suite folder's report")
    ap.add_argument("suite_dir", type=Path)
    ap.add_argument("--previous", type=Path, help="an earlier summary.json to compare against")
    a = ap.parse_args(argv)
    try:
        paths = report_suite_dir(a.suite_dir, a.previous)
    except SummaryError as err:
        print(f"{ap.prog}: error: --previous {err}", file=sys.stderr)
        return 2
    for kind, path in paths.items():
        print(f"{kind}: {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

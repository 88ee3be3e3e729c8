"""A search folder's report: report.md and a self-contained report.html (cosim/reports/document.py's
blocks), with two figures: ``failures.png`` (failures and distinct failures found against trials,
beside the random baseline or another search when given) and ``params.png`` (where in parameter
space the trials and failures lie: a scatter matrix, the objective value on the diagonal).
matplotlib is imported only here, when a figure is drawn.
"""
from __future__ import annotations

from pathlib import Path

from cosim.reports.document import fmt, html_page, markdown, png

FILES = {"markdown": "report.md", "html": "report.html", "failures": "failures.png", "params": "params.png"}
MAX_PARAMS = 6  # the scatter matrix shows the first 6 parameters
MAX_TRIAL_ROWS = 500


def write_search_report(out: Path, summary: dict, records: list[dict], others: list[tuple[str, dict]]) -> dict[str, Path]:
    """Write report.md, report.html, failures.png and params.png into ``out``; ``others`` are
    (label, summary) of searches to show beside this one (the random baseline, --against)."""
    out = Path(out)
    images = {"failures": _failures_figure(summary, others), "params": _params_figure(summary, records)}
    paths = {}
    for kind, data in images.items():
        paths[kind] = out / FILES[kind]
        paths[kind].write_bytes(data)
    blocks = _blocks(summary, records, others)
    paths["markdown"] = out / FILES["markdown"]
    paths["markdown"].write_text(markdown(blocks, FILES))
    paths["html"] = out / FILES["html"]
    paths["html"].write_text(html_page(blocks, images, FILES))
    return paths


def _params_text(params: dict) -> str:
    return ", ".join(f"{k.rsplit('.', 1)[-1]}={fmt(v)}" for k, v in params.items())


def _blocks(s: dict, records: list[dict], others: list[tuple[str, dict]]) -> list[tuple]:
    best = s.get("best") or {}
    blocks: list[tuple] = [
        ("h1", f"Search: {s['scenario']} x {s['planner']}"),
        ("p", f"{s['trials']} of {s['budget']} trials with the {s['sampler']} sampler (seed {s['seed']}), minimizing "
              f"the {s['objective']} margin (docs/search.md): {s['failures']} failure(s) (a takeover or an at-fault "
              f"collision), {s['distinct_failures']} distinct (same reason, normalised parameter distance below "
              f"{s['dedupe_threshold']:g}). Every failure's scenario is in found/ (cosim run found/<id>.yaml --planner "
              f"{s['planner']} reproduces it)."),
        ("table", ["setting", "value"], [
            ("scenario", s["scenario_file"]), ("planner", s["planner"]), ("planner options", s["planner_options"] or "-"),
            ("objective", s["objective"]), ("sampler", f"{s['sampler']} (startup trials {s['startup_trials']}, optuna {s['optuna']})"),
            ("seed", s["seed"]), ("trials", f"{s['trials']} of {s['budget']}"), ("errors (no value)", s["errors"]),
            ("failures", f"{s['failures']}" + "".join(f", {k} {v}" for k, v in s["failure_reasons"].items())), ("distinct failures", s["distinct_failures"]),
            ("best value", f"{fmt(best.get('value'))} (trial {best.get('trial', '-')})"),
        ]),
        ("table", ["parameter", "kind", "bounds"], [(p["name"], p["kind"], p["bounds"]) for p in s["parameters"]]),
        ("h2", "Failures found"),
        ("img", "failures", "Failures (dashed) and distinct failures (solid) found against trials"
                            + (", beside " + " and ".join(lbl for lbl, _ in others) if others else "") + "."),
    ]
    if others:
        rows = [("this search", s)] + list(others)
        blocks.append(("table", ["search", "sampler", "trials", "failures", "distinct", "best value"],
                       [(lbl, o["sampler"], o["trials"], o["failures"], o["distinct_failures"],
                         fmt((o.get("best") or {}).get("value"))) for lbl, o in rows]))
    blocks.append(("h2", "Distinct failures"))
    if s["distinct"]:
        blocks.append(("table", ["failure", "reason", "trials", "value", "parameters"],
                       [(("link", d["id"], d["yaml"]), d["reason"], len(d["members"]), fmt(d["value"]),
                         _params_text(d["params"])) for d in s["distinct"]]))
    else:
        blocks.append(("p", "None found."))
    blocks += [
        ("h2", "Where the failures lie"),
        ("img", "params", "Each trial (grey: passed; coloured by failure reason) in the searched parameters: pairs "
                          "below the diagonal, the objective value against each parameter on it"
                          + (f" (the first {MAX_PARAMS} parameters)" if len(s["parameters"]) > MAX_PARAMS else "") + "."),
        ("h2", "Trials"),
        ("table", ["trial", "value", "failed", "reason", "parameters"],
         [(r["trial"], fmt(r.get("value")), fmt(bool(r.get("failed"))), r.get("failure_reason") or
           (r.get("error") or "-"), _params_text(r.get("params") or {})) for r in records[:MAX_TRIAL_ROWS]]),
    ]
    return blocks


def _failures_figure(s: dict, others: list[tuple[str, dict]]) -> bytes:
    from matplotlib.figure import Figure
    from matplotlib.ticker import MaxNLocator

    fig = Figure(figsize=(7, 4), layout="constrained")
    ax = fig.add_subplot()
    for i, (label, o) in enumerate([("this search", s)] + list(others)):
        xs = list(range(len(o["failure_curve"]) + 1))  # after 0, 1, .. n trials
        colour = f"C{i}"
        ax.step(xs, [0] + o["distinct_curve"], where="post", color=colour, label=f"{label} ({o['sampler']}): distinct")
        ax.step(xs, [0] + o["failure_curve"], where="post", color=colour, linestyle="--", alpha=0.7,
                label=f"{label}: all failures")
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.yaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("trials")
    ax.set_ylabel("failures found")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return png(fig)


def _coord(p: dict, value, trial: int) -> float | None:
    """A parameter value on its axis: the value for a float, the option index (with a small
    fixed jitter by trial, so equal options do not hide each other) for a choice."""
    if p["kind"] == "choice":
        idx = next((i for i, o in enumerate(p["options"]) if o == value), None)
        return None if idx is None else idx + ((trial * 0.618034) % 1.0 - 0.5) * 0.3
    return None if value is None else float(value)


def _params_figure(s: dict, records: list[dict]) -> bytes:
    from matplotlib.figure import Figure

    params = s["parameters"][:MAX_PARAMS]
    d = len(params)
    fig = Figure(figsize=(max(4.0, 2.3 * d), max(3.5, 2.3 * d)), layout="constrained")
    axes = fig.subplots(d, d, squeeze=False)
    reasons = sorted({r["failure_reason"] for r in records if r.get("failed")})
    colour = {r: f"C{i % 10}" for i, r in enumerate(reasons)}
    labelled: set[str] = set()
    for i, pi in enumerate(params):
        for j, pj in enumerate(params):
            ax = axes[i][j]
            if j > i:
                ax.axis("off")
                continue
            for r in records:
                vals = r.get("params") or {}
                x = _coord(pj, vals.get(pj["name"]), r["trial"])
                y = r.get("value") if i == j else _coord(pi, vals.get(pi["name"]), r["trial"])
                if x is None or y is None:
                    continue
                if r.get("failed"):
                    reason = r["failure_reason"]
                    ax.scatter([x], [y], s=28, marker="x", color=colour[reason],
                               label=reason if reason not in labelled else None)
                    labelled.add(reason)
                else:
                    ax.scatter([x], [y], s=14, color="0.6", alpha=0.7)
            _axis(ax, pj, "x")
            if i == j:
                ax.set_ylabel("objective value", fontsize=7)
            else:
                _axis(ax, pi, "y")
            ax.tick_params(labelsize=6)
    if labelled:
        fig.legend(loc="upper right", fontsize=8, title="failure", title_fontsize=8)
    return png(fig)


def _axis(ax, p: dict, which: str) -> None:
    label = p["name"].rsplit(".", 1)[-1]
    if which == "x":
        ax.set_xlabel(label, fontsize=7)
    else:
        ax.set_ylabel(label, fontsize=7)
    if p["kind"] == "choice":
        ticks, names = list(range(len(p["options"]))), [str(o)[:10] for o in p["options"]]
        (ax.set_xticks if which == "x" else ax.set_yticks)(ticks)
        (ax.set_xticklabels if which == "x" else ax.set_yticklabels)(names)
        (ax.set_xlim if which == "x" else ax.set_ylim)(-0.5, len(ticks) - 0.5)
    else:
        pad = 0.03 * (p["high"] - p["low"]) or 0.5
        (ax.set_xlim if which == "x" else ax.set_ylim)(p["low"] - pad, p["high"] + pad)

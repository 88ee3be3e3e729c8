"""Paired planner comparisons: a suite runs every planner on the same variants, so two planners
are compared variant by variant, not as two independent samples.

For planners A and B, over the variants where both runs finished (``status`` ok):

* the **paired outcome table**: variants where both fail, only A, only B, neither (a variant
  fails for a planner when its run had a takeover or an at-fault collision), with McNemar's
  exact test on the discordant variants (only A against only B, binomial with p = 1/2);
* the **takeover-rate ratio per km**, rate_A / rate_B over the autonomous km of those variants,
  with the exact conditional test: given n = k_A + k_B takeovers, k_A ~ Binomial(n, d_A / (d_A +
  d_B)) when the rates are equal (the test ``compare`` uses against a previous night), two-sided
  p, and the ratio's exact interval from the Clopper-Pearson interval of k_A / n;
* a **paired bootstrap interval** of each score's mean difference A - B (the variants resampled
  with replacement, percentile interval, a fixed seed so the summary stays a pure function of
  the records);
* one **sentence**: which is safer, by how much, at what confidence.

Every number is defined in docs/suite_report.md.
"""
from __future__ import annotations

import math

import numpy as np
from scipy import stats

LEVEL = 0.95  # confidence level of every interval
ALPHA = 0.05  # two-sided significance level of the verdict
BOOTSTRAP_N = 4000  # bootstrap resamples of the variants
BOOTSTRAP_SEED = 0
SCORES = ("nuplan_score", "safety", "comfort", "progress")


def _ok(rec: dict) -> bool:
    return rec.get("status") == "ok" and isinstance(rec.get("metrics"), dict)


def _failed(m: dict) -> bool:
    return int(m.get("takeover_count") or 0) > 0 or bool(m.get("collision"))


def paired_runs(records: list[dict], a: str, b: str) -> list[tuple[tuple, dict, dict]]:
    """(variant key, A's metrics, B's metrics) for every variant both planners finished, sorted
    by key ((family, variant)); the last record of a run id wins, as in results.jsonl."""
    last: dict[tuple, dict] = {}
    for r in records:
        last[(str(r.get("family")), r.get("variant"), r.get("planner"))] = r
    out = []
    for (fam, var, planner), ra in last.items():
        rb = last.get((fam, var, b))
        if planner == a and rb is not None and _ok(ra) and _ok(rb):
            out.append(((fam, var), ra["metrics"], rb["metrics"]))
    return sorted(out, key=lambda p: (p[0][0], -1 if p[0][1] is None else p[0][1]))


def outcome_table(pairs) -> dict:
    """Counts of variants where both fail, only A, only B, neither; McNemar's exact p."""
    fa = np.array([_failed(ma) for _, ma, _ in pairs], bool)
    fb = np.array([_failed(mb) for _, _, mb in pairs], bool)
    t = {"both_fail": int((fa & fb).sum()), "only_a": int((fa & ~fb).sum()),
         "only_b": int((~fa & fb).sum()), "neither": int((~fa & ~fb).sum())}
    discordant = t["only_a"] + t["only_b"]
    t["p_mcnemar"] = float(stats.binomtest(t["only_a"], discordant, 0.5).pvalue) if discordant else None
    return t


def rate_ratio(k_a: int, d_a: float, k_b: int, d_b: float, level: float = LEVEL) -> dict:
    """The takeover-rate ratio (k_a / d_a) / (k_b / d_b) with its exact conditional test and
    interval (module docstring). None where undefined (no exposure, no takeover at all; an
    infinite ratio or bound: B had none)."""
    out = {"takeovers_a": int(k_a), "km_a": float(d_a), "takeovers_b": int(k_b), "km_b": float(d_b),
           "ratio": None, "lo": None, "hi": None, "p": None}
    n = k_a + k_b
    if not (d_a > 0 and d_b > 0) or n == 0:
        return out
    frac = d_a / (d_a + d_b)
    out["p"] = float(stats.binomtest(k_a, n, frac).pvalue)
    ci = stats.binomtest(k_a, n).proportion_ci(confidence_level=level, method="exact")
    to_ratio = lambda q: q / (1.0 - q) * (d_b / d_a) if q < 1.0 else None  # noqa: E731
    out["ratio"] = to_ratio(k_a / n)
    out["lo"], out["hi"] = to_ratio(float(ci.low)), to_ratio(float(ci.high))
    return out


def bootstrap_difference(diff: np.ndarray, level: float = LEVEL, n: int = BOOTSTRAP_N,
                         seed: int = BOOTSTRAP_SEED) -> dict:
    """Mean of the paired differences with its bootstrap percentile interval."""
    diff = np.asarray(diff, float)
    if diff.size == 0:
        return {"mean": None, "lo": None, "hi": None, "n": 0}
    rng = np.random.default_rng(seed)
    means = diff[rng.integers(0, diff.size, size=(n, diff.size))].mean(axis=1)
    a = (1.0 - level) / 2.0
    lo, hi = np.quantile(means, [a, 1.0 - a])
    return {"mean": float(diff.mean()), "lo": float(lo), "hi": float(hi), "n": int(diff.size)}


def _score_differences(pairs, scores) -> dict:
    out = {}
    for s in scores:
        d = [float(ma[s]) - float(mb[s]) for _, ma, mb in pairs
             if ma.get(s) is not None and mb.get(s) is not None]
        out[s] = bootstrap_difference(np.array(d))
    return out


def _num(x) -> float:
    return 0.0 if x is None else float(x)


def compare_pair(records: list[dict], a: str, b: str, scores=SCORES) -> dict:
    """Everything the report shows for planners A and B (module docstring)."""
    pairs = paired_runs(records, a, b)
    km = lambda i: math.fsum(_num(p[i].get("autonomous_distance_m")) for p in pairs) / 1000.0  # noqa: E731
    k = lambda i: sum(int(p[i].get("takeover_count") or 0) for p in pairs)  # noqa: E731
    out = {"a": a, "b": b, "variants": len(pairs), "outcomes": outcome_table(pairs),
           "takeover_rate_ratio": rate_ratio(k(1), km(1), k(2), km(2)),
           "score_difference": _score_differences(pairs, scores)}
    out["sentence"] = verdict(out)
    return out


def _fmt(x, nd=2) -> str:
    return "inf" if x is None else f"{x:.{nd}g}" if abs(x) < 10 ** nd else f"{x:.0f}"


def verdict(c: dict) -> str:
    """One sentence: which planner is safer (the takeover rate per km decides), by how much, at
    what confidence, and the nuPlan score difference beside it."""
    a, b, r = c["a"], c["b"], c["takeover_rate_ratio"]
    n = c["variants"]
    if n == 0:
        return f"{a} and {b} share no finished variant: no paired comparison."
    nup = c["score_difference"].get("nuplan_score") or {}
    score = ""
    if nup.get("mean") is not None:
        score = (f"; nuPlan score difference {a} - {b} {nup['mean']:+.3f} "
                 f"[{nup['lo']:+.3f}, {nup['hi']:+.3f}] ({int(LEVEL * 100)}% paired bootstrap)")
    if r["p"] is None:
        why = "neither had a takeover" if r["km_a"] > 0 and r["km_b"] > 0 else "one drove no autonomous km"
        return f"{a} vs {b} on {n} paired variants: no takeover-rate test ({why}){score}."
    ratio = f"takeover rate ratio {a}/{b} {_fmt(r['ratio'])} [{_fmt(r['lo'])}, {_fmt(r['hi'])}]"
    test = f"exact conditional test p = {r['p']:.2g}"
    if r["p"] < ALPHA:
        safer, other = (a, b) if r["ratio"] is not None and r["ratio"] < 1.0 else (b, a)
        factor = (1.0 / r["ratio"] if r["ratio"] else None) if safer == a else r["ratio"]
        k_other = r["takeovers_b"] if safer == a else r["takeovers_a"]
        how = f"{_fmt(factor)}x fewer takeovers per km" if factor else f"no takeover against {k_other}"
        return (f"{safer} is safer than {other} at {int(LEVEL * 100)}% confidence on {n} paired variants: "
                f"{how} ({ratio}, {test}){score}.")
    return (f"{a} vs {b} on {n} paired variants: no significant difference in takeover rate at "
            f"{int(LEVEL * 100)}% ({ratio}, {test}){score}; more variants would be needed to tell them apart.")


def compare_all(records: list[dict], planners: list[str]) -> list[dict]:
    """``compare_pair`` for every pair of ``planners`` in the given order (A before B)."""
    return [compare_pair(records, a, b) for i, a in enumerate(planners) for b in planners[i + 1:]]

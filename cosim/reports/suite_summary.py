"""The stress suite's statistics: the summary of a suite's run records and its comparison with an
earlier one (the numbers behind the takeover-rate report, :mod:`cosim.reports.suite_report`).

* :func:`load_records` reads ``results.jsonl`` (a cut-off line is skipped, the last record of a
  run id wins);
* :func:`summarize` turns the records into the summary (per planner, planner x family and planner
  x reason: takeovers per 100 km, km and miles per takeover with exact 95% Poisson intervals,
  collision and tailgate rates with Clopper-Pearson intervals, the paper's category scores, the
  nuPlan score, the autonomous distance fraction; the worst runs; the error runs). It is a pure
  function of the *set* of records: same records in any order, same summary, byte for byte
  once dumped with :func:`dumps` (no wall times, no dates; floats rounded to 6 significant digits);
* ``paired``: every pair of planners compared on the variants both finished
  (:mod:`cosim.reports.paired`: outcome table, takeover-rate ratio with the exact conditional
  test, paired bootstrap of the score differences, a verdict sentence), safest-ranked first;
* :func:`compare` tests a summary against a previous one (exact conditional Poisson test for the
  takeover rate, Fisher's exact test for the collision rate, one-sided, alpha 0.05).

Every number is defined in docs/suite_report.md.
"""
from __future__ import annotations

import json
import math
import warnings
from pathlib import Path

from scipy import stats

from cosim.reports.paired import compare_all

SCHEMA = "cosim.suite_report/1"  # the summary format's id (named for the module that wrote it first)
LEVEL = 0.95  # confidence level of every interval
ALPHA = 0.05  # one-sided significance level of the regression tests
KM_PER_MILE = 1.609344
DIGITS = 6  # significant digits of every float in summary.json
WORST_N = 5  # worst runs listed per planner (unless the suite says otherwise)
REASONS = ("planner_error", "collision", "red_light", "crosswalk_yield", "ttc", "gap", "offroad", "off_route",
           "hard_brake", "stall", "no_safe_proposal", "planner_timeout")  # docs/takeover.md, in its rule order
SCORES = ("safety", "comfort", "progress", "nuplan_score")  # mean over ok runs




# ---- intervals ----------------------------------------------------------------------------------
def _count_ci(k: int, level: float = LEVEL) -> tuple[float, float]:
    """Exact (Garwood) two-sided interval of a Poisson mean from one count ``k``."""
    if k < 0 or int(k) != k:
        raise ValueError(f"count must be a non-negative integer, got {k}")
    a = 1.0 - level
    lo = 0.0 if k == 0 else float(stats.chi2.ppf(a / 2, 2 * k)) / 2
    hi = float(stats.chi2.ppf(1 - a / 2, 2 * k + 2)) / 2
    return lo, hi


def poisson_ci(k: int, exposure: float, level: float = LEVEL) -> tuple[float, float, float]:
    """(rate, lo, hi) of ``k`` Poisson events over ``exposure``: rate = k / exposure and the exact
    (Garwood) interval [chi2(a/2; 2k) / 2, chi2(1 - a/2; 2k + 2) / 2] / exposure, a = 1 - level
    (lower bound 0 for k = 0). Per unit of ``exposure``; raises ValueError for exposure <= 0."""
    if not exposure > 0:
        raise ValueError(f"exposure must be > 0, got {exposure}")
    lo, hi = _count_ci(k, level)
    return k / exposure, lo / exposure, hi / exposure


def binomial_ci(x: int, n: int, level: float = LEVEL) -> tuple[float, float, float]:
    """(x / n, lo, hi): exact (Clopper-Pearson) interval of a proportion; ValueError for n = 0."""
    if n <= 0 or not 0 <= x <= n:
        raise ValueError(f"need 0 <= x <= n and n > 0, got x={x} n={n}")
    a = 1.0 - level
    lo = 0.0 if x == 0 else float(stats.beta.ppf(a / 2, x, n - x + 1))
    hi = 1.0 if x == n else float(stats.beta.ppf(1 - a / 2, x + 1, n - x))
    return x / n, lo, hi


def _iv(value=None, lo=None, hi=None) -> dict:
    return {"value": value, "lo": lo, "hi": hi}


def _per_takeover(k: int, exposure_km: float) -> tuple[dict, dict]:
    """km and miles per takeover with the interval inverted from the count's interval; an
    infinite value or bound (no takeover) is None."""
    if exposure_km <= 0 and k == 0:
        return _iv(), _iv()
    lo_k, hi_k = _count_ci(k)
    inv = lambda c: exposure_km / c if c > 0 else None  # noqa: E731
    km = _iv(inv(k), inv(hi_k), inv(lo_k))
    mi = {key: (None if v is None else v / KM_PER_MILE) for key, v in km.items()}
    return km, mi


def _rate_block(k: int, exposure_km: float) -> dict:
    """takeovers per 100 km and km / miles per takeover (with 95% intervals)."""
    per100 = _iv(*poisson_ci(k, exposure_km / 100.0)) if exposure_km > 0 else _iv()
    km, mi = _per_takeover(k, exposure_km)
    return {"takeovers_per_100km": per100, "km_per_takeover": km, "miles_per_takeover": mi}


def _share(x: int, n: int) -> dict:
    return _iv(*binomial_ci(x, n)) if n > 0 else _iv()


# ---- records ------------------------------------------------------------------------------------
def _is_ok(rec: dict) -> bool:
    return rec.get("status") == "ok" and isinstance(rec.get("metrics"), dict)


def _takeovers_of(rec: dict) -> list[dict]:
    t = rec.get("takeovers")
    if t is None:
        t = (rec.get("metrics") or {}).get("takeovers")
    return list(t or [])


def _takeover_count(rec: dict) -> int:
    m = rec["metrics"]
    k = m.get("takeover_count")
    return int(k) if k is not None else len(_takeovers_of(rec))


def _reasons_of(rec: dict) -> dict[str, int]:
    r = rec["metrics"].get("takeover_reasons")
    if r is None:
        r = {}
        for t in _takeovers_of(rec):
            r[t["reason"]] = r.get(t["reason"], 0) + 1
    return {str(k): int(v) for k, v in r.items() if v}


def _num(x) -> float:
    return 0.0 if x is None else float(x)


def _mean(values: list) -> float | None:
    v = [float(x) for x in values if x is not None]
    return math.fsum(v) / len(v) if v else None


def _canonical(records: list[dict]) -> list[dict]:
    """The last record of each run id (as in results.jsonl), sorted by run id."""
    last: dict[str, dict] = {}
    for rec in records:
        last[str(rec["run_id"])] = rec
    return [last[k] for k in sorted(last)]


def load_records(path: Path) -> list[dict]:
    """The run records of a results.jsonl, sorted by run id; for a run id that appears twice,
    the later line. A last line that does not parse (a suite killed while writing it) is
    skipped. A line that does not parse elsewhere is a cut-off line that a resumed suite
    appended to: its complete record at the end, if any, is kept and the cut-off part dropped
    (with a warning)."""
    path = Path(path)
    if not path.exists():
        return []
    lines = [ln for ln in path.read_text(errors="replace").splitlines() if ln.strip()]
    out: list[dict] = []
    for i, line in enumerate(lines):
        rec = _parse(line)
        if rec is None:
            rec = _recover_tail(line) if i < len(lines) - 1 else None
            if i < len(lines) - 1:
                warnings.warn(f"{path}:{i + 1}: cut-off record {'dropped' if rec is None else 'before a complete one'}",
                              stacklevel=2)
        if rec is not None:
            out.append(rec)
    return _canonical(out)


def _parse(text: str) -> dict | None:
    try:
        rec = json.loads(text)
    except json.JSONDecodeError:
        return None
    return rec if isinstance(rec, dict) and "run_id" in rec else None


def _recover_tail(line: str) -> dict | None:
    """The complete JSON record that ends ``line`` after a cut-off prefix, if any."""
    dec = json.JSONDecoder()
    start = line.find("{", 1)
    while start != -1:
        try:
            rec, end = dec.raw_decode(line, start)
            if end == len(line.rstrip()) and isinstance(rec, dict) and "run_id" in rec:
                return rec
        except json.JSONDecodeError:
            pass
        start = line.find("{", start + 1)
    return None


# ---- summary ------------------------------------------------------------------------------------
def _group(recs: list[dict]) -> dict:
    """The statistics of one group of run records (all of one planner)."""
    ok = [r for r in recs if _is_ok(r)]
    ms = [r["metrics"] for r in ok]
    dist = math.fsum(_num(m.get("distance_m")) for m in ms) / 1000.0
    auto = math.fsum(_num(m.get("autonomous_distance_m")) for m in ms) / 1000.0
    k = sum(_takeover_count(r) for r in ok)
    reasons: dict[str, int] = {}
    for r in ok:
        for name, c in _reasons_of(r).items():
            reasons[name] = reasons.get(name, 0) + c
    coll = sum(bool(m.get("collision")) for m in ms)  # the driver under test's, while it drove
    rec = sum(bool(m.get("recovery_collision")) for m in ms)  # SUMO's expert in a takeover recovery: apart
    tail = sum(bool(m.get("tailgate")) for m in ms)
    l2 = [m.get("l2_yaw_m") for m in ms if m.get("l2_yaw_m") is not None]
    seg = [m.get("segment_l2_yaw_m") for m in ms if m.get("segment_l2_yaw_m") is not None]
    out = {
        "runs": len(recs), "ok_runs": len(ok), "error_runs": len(recs) - len(ok),
        "sim_h": math.fsum(_num(r.get("sim_s")) for r in ok) / 3600.0,
        "distance_km": dist, "autonomous_km": auto,
        "autonomous_fraction": auto / dist if dist > 0 else None,
        "takeovers": k, "takeover_reasons": dict(sorted(reasons.items())),
        "runs_with_takeover": sum(_takeover_count(r) > 0 for r in ok),
        **_rate_block(k, auto),
        "collisions": coll, "collision_rate": _share(coll, len(ok)),
        "recovery_collisions": rec, "recovery_collision_rate": _share(rec, len(ok)),
        "tailgates": tail, "tailgate_rate": _share(tail, len(ok)),
        **{f"mean_{s}": _mean([m.get(s) for m in ms]) for s in SCORES},
        "mean_l2_yaw_m": _mean(l2), "l2_yaw_runs": len(l2),
        "mean_segment_l2_yaw_m": _mean(seg), "segment_l2_yaw_runs": len(seg),
    }
    return out


def ranking(per_planner: dict) -> list[str]:
    """The planners, safest first: by takeovers per 100 autonomous km (none driven: last), then
    the collision rate, then the mean nuPlan score (higher first), then the name."""
    def key(p):
        g = per_planner[p]
        rate = (g.get("takeovers_per_100km") or {}).get("value")
        coll = (g.get("collision_rate") or {}).get("value")
        nup = g.get("mean_nuplan_score")
        return (math.inf if rate is None else rate, math.inf if coll is None else coll,
                -(nup if nup is not None else -math.inf), p)

    return sorted(per_planner, key=key)


def _reason_group(k: int, total: int, auto_km: float) -> dict:
    return {"takeovers": k, "share_of_takeovers": k / total if total else None, **_rate_block(k, auto_km)}


def _worst(recs: list[dict], n: int) -> list[dict]:
    ok = [r for r in recs if _is_ok(r)]

    def key(r):
        s = r["metrics"].get("nuplan_score")
        return (-_takeover_count(r), -math.inf if s is None else float(s), str(r["run_id"]))

    out = []
    for r in sorted(ok, key=key)[:n]:
        m = r["metrics"]
        run_dir = r.get("run_dir")
        out.append({"run_id": r["run_id"], "family": r.get("family"), "variant": r.get("variant"),
                    "seed": r.get("seed"), "takeovers": _takeover_count(r), "reasons": dict(sorted(_reasons_of(r).items())),
                    "nuplan_score": m.get("nuplan_score"), "safety": m.get("safety"),
                    "collision": bool(m.get("collision")), "autonomous_fraction": m.get("autonomous_fraction"),
                    "run_dir": run_dir, "report": f"{str(run_dir).rstrip('/')}/report.html" if run_dir else None})
    return out


def _round(x):
    if isinstance(x, float):
        if not math.isfinite(x):
            return None
        return float(f"{x:.{DIGITS - 1}e}") if x != 0 else 0.0
    if isinstance(x, dict):
        return {str(k): _round(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_round(v) for v in x]
    return x


def summarize(records: list[dict], suite: dict | None = None, worst_n: int | None = None) -> dict:
    """The summary.json content of a suite's run records (see docs/suite_report.md).

    A pure function of the set of records: for a run id given twice the later record counts
    (as in results.jsonl), otherwise the order does not matter. ``suite`` (the resolved suite,
    JSON-safe) is stored as given under "suite". ``worst_n`` runs are listed per planner
    (default: the suite's ``worst_reports`` when positive, else 5).
    """
    recs = _canonical(records)
    if worst_n is None:
        w = (suite or {}).get("worst_reports")
        worst_n = w if isinstance(w, int) and not isinstance(w, bool) and w > 0 else WORST_N
    planners = sorted({str(r.get("planner")) for r in recs})
    families = sorted({str(r.get("family")) for r in recs})
    by_p = {p: [r for r in recs if str(r.get("planner")) == p] for p in planners}
    per_planner, per_family, per_reason, worst = {}, {}, {}, {}
    seen_reasons = sorted({name for r in recs if _is_ok(r) for name in _reasons_of(r)},
                          key=lambda s: (REASONS.index(s) if s in REASONS else len(REASONS), s))
    for p in planners:
        g = per_planner[p] = _group(by_p[p])
        per_family[p] = {f: _group([r for r in by_p[p] if str(r.get("family")) == f])
                         for f in sorted({str(r.get("family")) for r in by_p[p]})}
        per_reason[p] = {name: _reason_group(g["takeover_reasons"].get(name, 0), g["takeovers"], g["autonomous_km"])
                         for name in seen_reasons}
        worst[p] = _worst(by_p[p], worst_n)
    ranked = ranking(per_planner)
    errors = [{"run_id": r["run_id"], "planner": r.get("planner"), "family": r.get("family"),
               "variant": r.get("variant"), "error": r.get("error") or "unknown error"}
              for r in recs if not _is_ok(r)]
    summary = {
        "schema": SCHEMA,
        "suite": suite if suite is not None else {},
        "method": {"level": LEVEL, "alpha": ALPHA, "exposure": "autonomous_distance",
                   "rate_interval": "exact Poisson (Garwood, chi-square)",
                   "proportion_interval": "exact binomial (Clopper-Pearson)",
                   "km_per_mile": KM_PER_MILE, "float_digits": DIGITS,
                   "null_means": "undefined or infinite (e.g. the upper bound of km per takeover with no takeover)"},
        "totals": {"runs": len(recs), "ok_runs": sum(_is_ok(r) for r in recs),
                   "error_runs": sum(not _is_ok(r) for r in recs), "planners": planners, "families": families,
                   "reasons": seen_reasons},
        "planners": per_planner,
        "ranking": ranked,
        "families": per_family,
        "reasons": per_reason,
        "worst_runs": worst,
        "errors": errors,
        "paired": compare_all(recs, ranked),
    }
    return _round(summary)


def dumps(summary: dict) -> str:
    """summary.json's text: sorted keys, 2-space indent, no NaN / inf."""
    return json.dumps(summary, indent=2, sort_keys=True, allow_nan=False) + "\n"


# ---- comparison -----------------------------------------------------------------------------------
def _status(p_reg, p_imp) -> str:
    if p_reg is None:
        return "untestable"
    if p_reg < ALPHA:
        return "regression"
    if p_imp < ALPHA:
        return "improvement"
    return "unchanged"


def _rate_test(new: dict, old: dict) -> dict:
    kn, ko = int(new.get("takeovers") or 0), int(old.get("takeovers") or 0)
    dn, do = _num(new.get("autonomous_km")), _num(old.get("autonomous_km"))
    p_reg = p_imp = None
    if dn > 0 and do > 0:
        if kn + ko == 0:
            p_reg = p_imp = 1.0
        else:
            frac = dn / (dn + do)
            p_reg = float(stats.binomtest(kn, kn + ko, frac, alternative="greater").pvalue)
            p_imp = float(stats.binomtest(kn, kn + ko, frac, alternative="less").pvalue)
    rate = lambda k, d: 100.0 * k / d if d > 0 else None  # noqa: E731
    return {"metric": "takeovers_per_100km", "new": rate(kn, dn), "old": rate(ko, do),
            "new_count": kn, "new_exposure": dn, "old_count": ko, "old_exposure": do, "exposure_unit": "km",
            "p_regression": p_reg, "p_improvement": p_imp}


def _collision_test(new: dict, old: dict) -> dict:
    cn, nn = int(new.get("collisions") or 0), int(new.get("ok_runs") or 0)
    co, no = int(old.get("collisions") or 0), int(old.get("ok_runs") or 0)
    p_reg = p_imp = None
    if nn > 0 and no > 0:
        table = [[cn, nn - cn], [co, no - co]]
        p_reg = float(stats.fisher_exact(table, alternative="greater").pvalue)
        p_imp = float(stats.fisher_exact(table, alternative="less").pvalue)
    return {"metric": "collision_rate", "new": cn / nn if nn else None, "old": co / no if no else None,
            "new_count": cn, "new_exposure": nn, "old_count": co, "old_exposure": no, "exposure_unit": "ok runs",
            "p_regression": p_reg, "p_improvement": p_imp}


class SummaryError(ValueError):
    """A previous summary.json to compare against that is not one (one line)."""


COMPARED = ("takeovers", "autonomous_km", "collisions", "ok_runs")  # what compare() reads per group


def load_summary(path: Path) -> dict:
    """A previous suite's summary.json, checked to hold what :func:`compare` reads: a mapping
    'planners' (planner -> group) and 'families' (planner -> family -> group), numbers per group."""
    try:
        d = json.loads(Path(path).read_text())
    except (OSError, ValueError) as err:
        raise SummaryError(f"{path}: not a readable summary.json ({str(err).splitlines()[0]})") from None
    planners = d.get("planners") if isinstance(d, dict) else None
    families = d.get("families", {}) if isinstance(d, dict) else None
    if not isinstance(planners, dict) or not isinstance(families, dict) \
            or not all(isinstance(f, dict) for f in families.values()):
        raise SummaryError(f"{path}: not a suite's summary.json (expected mappings 'planners' and 'families')")
    number = lambda x: x is None or (isinstance(x, (int, float)) and not isinstance(x, bool))  # noqa: E731
    for g in [*planners.values(), *(g for f in families.values() for g in f.values())]:
        if not isinstance(g, dict) or not all(number(g.get(k)) for k in COMPARED):
            raise SummaryError(f"{path}: not a suite's summary.json (a group without numbers {', '.join(COMPARED)})")
    return d


def compare(summary: dict, previous: dict) -> list[dict]:
    """Per planner and planner x family present in both summaries, whether the takeover rate
    (exact conditional Poisson test) and the collision rate (Fisher's exact test) rose or fell
    significantly (one-sided p < 0.05 each way). One entry per group and metric, regressions
    first, then by scope (planner before family), planner, family, metric; ``flagged`` is True
    for a regression only."""
    pairs = [("planner", p, None, summary["planners"][p], previous["planners"][p])
             for p in sorted(set(summary.get("planners", {})) & set(previous.get("planners", {})))]
    fam_new, fam_old = summary.get("families", {}), previous.get("families", {})
    for p in sorted(set(fam_new) & set(fam_old)):
        pairs += [("family", p, f, fam_new[p][f], fam_old[p][f]) for f in sorted(set(fam_new[p]) & set(fam_old[p]))]
    out = []
    for scope, p, f, new, old in pairs:
        for test in (_rate_test, _collision_test):
            e = test(new, old)
            e["status"] = _status(e["p_regression"], e["p_improvement"])
            e["flagged"] = e["status"] == "regression"
            out.append({"scope": scope, "planner": p, "family": f, **e})
    out.sort(key=lambda e: (not e["flagged"], e["scope"] != "planner", e["planner"], e["family"] or "", e["metric"]))
    return _round(out)


def comparison_block(entries: list[dict]) -> dict:
    return {"alpha": ALPHA, "regressions": sum(e["status"] == "regression" for e in entries),
            "improvements": sum(e["status"] == "improvement" for e in entries), "entries": entries}

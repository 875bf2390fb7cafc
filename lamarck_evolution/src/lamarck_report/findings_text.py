"""The findings section as text: the table's cells, the verdict in words, the method paragraph
and the table of bodies at birth. Every number here is a field of a row of summary.json."""

from __future__ import annotations

import math
from typing import Optional

FINDINGS_HEADER = ("finding", "the paper", "here", "effect [95% CI]", "test", "p (Holm)", "family", "runs",
                   "verdict")
INHERITANCE_HEADER = ("system", "runs", "newborns", "same body as the brain parent",
                      "tree distance to the brain parent", "gain, same body", "gain, other body")
NOT_RESOLVED = "not resolved at this scale"
NOT_TESTED = "not tested"


def number(value: object) -> bool:
    """True for a finite number (summary.json holds null where the report had NaN)."""
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def fmt(value: Optional[float], spec: str = ".3g") -> str:
    return format(value, spec) if number(value) else "–"


def verdict_text(r: dict) -> str:
    if r["verdict"] == NOT_RESOLVED and r.get("reason"):
        return f"not resolved: {r['reason']}"
    text = r["verdict"]
    if r["verdict"] == NOT_RESOLVED:
        if r.get("seeds_to_resolve"):
            text += f" (about {r['seeds_to_resolve']} runs per system {r['resolve_by']})"
        elif r.get("resolve_by"):
            text += f" ({r['resolve_by']})"
    if r.get("note") and r["verdict"] in (NOT_TESTED, NOT_RESOLVED) and not r.get("seeds_to_resolve"):
        text += f": {r['note']}"
    return text


def p_cell(r: dict) -> str:
    p = fmt(r.get("p_holm"))
    if number(r.get("p_equivalence_holm")):
        p += f"; equivalence {fmt(r['p_equivalence_holm'])}"
    # Beside a paired test, or the one-sample test of several systems' seeds.
    beside = r.get("pairs") or r.get("seeds")
    extra = [f"{name} {fmt(r.get(key))}" for key, name in (("p_wilcoxon", "Wilcoxon"), ("p_independent", "independent"))
             if number(r.get(key)) and beside]
    if extra:
        p += " (unadjusted: " + ", ".join(extra) + ")"
    return p


def runs_cell(r: dict) -> str:
    runs = " / ".join(str(n) for n in r["runs"].values()) or "–"
    if r.get("pairs"):
        runs += f"; {r['pairs']} paired"
        left = sum(r.get("unpaired", {}).values())
        if left:
            runs += f", {left} unpaired left out"
    return runs


def finding_cells(r: dict) -> tuple[str, ...]:
    low, high = r["effect_ci"]
    effect = f"{r['effect_name']} {fmt(r['effect'])} [{fmt(low)}, {fmt(high)}]"
    if number(r["difference"]) and r["id"] != "pca":
        dlow, dhigh = r["difference_ci"]
        effect += f"; difference {fmt(r['difference'], '+.3g')} [{fmt(dlow, '+.3g')}, {fmt(dhigh, '+.3g')}]"
    return (f"({r['finding']}) {r['title']}", r["paper"], r["statistic"] or "–", effect, r["test"], p_cell(r),
            r.get("family", ""), runs_cell(r), verdict_text(r))


def finding_rows(summary: dict) -> list[tuple[str, ...]]:
    return [finding_cells(r) for r in summary["findings"]["rows"]]


def pm_percent(value: Optional[float], half: Optional[float]) -> str:
    text = fmt(value * 100 if number(value) else None, ".1f")
    if number(half):
        return text + f"% ± {fmt(half * 100, '.1f')}"
    return text + "%" if text != "–" else text


def pm(value: Optional[float], half: Optional[float], spec: str = ".3g") -> str:
    text = fmt(value, spec)
    return text + f" ± {fmt(half, '.2g')}" if number(half) else text


def inheritance_rows(summary: dict) -> list[tuple[str, ...]]:
    rows = []
    for name, s in summary["findings"]["inheritance"].items():
        rows.append((name, str(s["runs"]), str(s["newborns"]),
                     pm_percent(s["same_body_share"], s["same_body_share_ci"]),
                     pm(s["tree_distance"], s["tree_distance_ci"]),
                     pm(s.get("gain_same_body"), s.get("gain_same_body_ci"), "+.3g"),
                     pm(s.get("gain_other_body"), s.get("gain_other_body_ci"), "+.3g")))
    return rows


def method_text(summary: dict) -> str:
    method = summary["findings"]["method"]
    families = method["families"]
    return (
        "One value per run (seed) and system; every test and interval is over runs, never over individuals pooled "
        "across runs. Lamarckian against Darwinian: seed by seed (both systems of a seed share generation 0), the "
        "paired t-test of the per-seed differences, with the Wilcoxon signed-rank p and Welch's test of the runs "
        "beside it (unadjusted); seeds only one system ran are left out of the pairs and counted. The controls: "
        "Welch's test. p: Holm-adjusted within its family: primary (" + ", ".join(method["primary"]) +
        f"; {families.get('primary', 0)} tests) and secondary (every other row; {families.get('secondary', 0)} "
        f"tests), significance at {method['alpha']}. A claim of (no) difference is first tested for equivalence "
        f"(two one-sided tests, statsmodels, that the difference is within {method['equivalence_bound']} pooled "
        "standard deviations), then for a difference. Effect: Hedges' g (small-sample corrected; g_z of the "
        "per-seed differences when paired) with its interval from the noncentral t; difference: mean with its t "
        f"interval (Welch's for two systems). Intervals are {method['confidence'] * 100:.0f}% and not adjusted for "
        "multiplicity, while p is. Intervals of statistics without a t interval (relative %, the efficiency "
        f"headline, Mahalanobis D) are seeded BCa bootstraps ({method['bootstrap_replicates']} replicates, seed "
        f"{method['bootstrap_seed']}) from {method['bca_min_runs']} runs per system on, where they covered about "
        f"{method['bca_coverage'] * 100:.0f}% in simulation; below, none is given. No spread between runs, one "
        "run, or a singular covariance resolves nothing. Not resolved: the runs per system at which a true effect "
        f"of the observed g would be resolved with power {method['power']} at alpha / m of its family "
        "(statsmodels' t-test power; Hotelling's T^2 by the noncentral F from the unbiased D^2; equivalence by "
        f"the normal approximation with z(1 - beta / 2)); beyond {method['max_runs']} runs: no effect seen worth "
        "a study. Newborns: those of every generation after the initial one; the learning delta counts learned "
        "newborns only.")


INHERITANCE_NOTE = ("Newborns of every generation after the initial one. Brain parent: the parent whose brain "
                    "genotype the newborn inherited (the fitter of its two parents by evolution.brain_parent, "
                    "ties to the first). Same body: its developed body is module for module its brain parent's. "
                    "Tree distance: the tree edit distance of the two bodies (type and rotation labels). Gain: the "
                    "inheritance gain (fitness with the brain parent's learned change minus without it) of the "
                    "newborns with a twin, with their brain parent's body and with another. Mean ± 95% t interval "
                    "over runs (one value per run). In the fixed-body controls a newborn's body is a dropped "
                    "individual's, not a parent's.")


def row_reference(rows: dict, key: str) -> str:
    """A figure's words for a findings row: its p and verdict as the table has them, so that a
    figure states no test the table does not."""
    r = rows.get(key)
    if r is None:
        return ""
    text = f"finding ({r['finding']}), {r['title']}: "
    if number(r.get("p_holm")):
        text += f"p = {fmt(r['p_holm'])} ({r.get('family', '')}, Holm), "
    return text + verdict_text(r)

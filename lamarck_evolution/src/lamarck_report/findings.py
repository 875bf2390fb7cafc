"""The paper's findings checked one by one, from the runs of a study.

Each finding becomes a row: what the paper says, the statistic here with Hedges' g and 95%
intervals, the test and its Holm-adjusted p, the runs per system, the row's family and a verdict
in words. The unit of replication is the run (seed): every statistic first reduces a run to one
value (endpoints.py), and the tests compare those values across runs.

Lamarckian against Darwinian is compared seed by seed (both systems of one seed share generation
0): the paired t-test of the per-seed differences, the Wilcoxon signed-rank test beside it, and
Welch's test of the two systems' runs as a secondary view (`p_independent`). The primary endpoints
(PRIMARY: final mean fitness, newborns before learning, the inheritance gain) are one Holm family;
every other row is the secondary family. Verdicts and the runs that would resolve a row:
verdicts.py; the table's text: findings_text.py.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable, Iterable, Sequence

import numpy as np
from scipy import stats as scipy_stats

from . import inference as inf
from . import power
from .endpoints import (best_series, distance_fitness_correlation, diversity_change, final_trait,
                        first_reaching, inheritance_gain, learning_delta, newborn_before)
from .findings_text import (FINDINGS_HEADER, INHERITANCE_HEADER, INHERITANCE_NOTE, finding_cells,  # noqa: F401
                            finding_rows, fmt, inheritance_rows, method_text, number, verdict_text)
from .inheritance import inheritance
from .morphology import TRAIT_TITLES, TRAITS
from .pca import hotelling, pca_row  # noqa: F401
from .stats import final_best, final_mean, mean_ci
from .verdicts import (AS_IN_PAPER, DIFFERS, HIGHER, LOWER, NOT_RESOLVED, NOT_TESTED, OPPOSITE,  # noqa: F401
                       PRIMARY, PRIMARY_ROWS, SAME, SECONDARY, method, resolve)

if TYPE_CHECKING:
    from .runs import Notes, Run
    from .stats import System

LAM, DAR = "lamarckian", "darwinian"
FIXED_LAM, FIXED_DAR = "fixed_body_lamarckian", "fixed_body_darwinian"

# The traits the paper finds to differ between the systems; the other five do not.
TRAITS_THAT_DIFFER = ("branching", "limbs", "symmetry")
# The paper's efficiency point: its Lamarckian mean of the best reaches the Darwinian final
# value at about generation 14 of 30.
PAPER_EFFICIENCY = (14, 30)

PAIRED = ("paired t-test of the per-seed differences (Wilcoxon signed-rank beside it; Welch's test of the "
          "runs as the independent view), one value per run")
WELCH = "Welch's t-test, one value per run"
ONE_SAMPLE = "one-sample t-test of mean = 0, one value per run"
ONE_SAMPLE_SEEDS = ("one-sample t-test of mean = 0, one value per seed: the mean of its systems' runs (Wilcoxon "
                    "signed-rank beside it)")
CONTRAST = "Welch-Satterthwaite t-test of the contrast of four system means, one value per run"
NO_TWIN = "no inheritance twin in these runs"


# --------------------------------------------------------------------------------------------
# Rows

def row(key: str, finding: str, title: str, paper: str, claim: str, test: str, **fields) -> dict:
    base = {"id": key, "finding": finding, "title": title, "paper": paper, "claim": claim, "test": test,
            "family": PRIMARY if key in PRIMARY_ROWS else SECONDARY,
            "p": math.nan, "p_equivalence": math.nan, "p_wilcoxon": math.nan, "p_independent": math.nan,
            "p_independent_equivalence": math.nan, "effect": math.nan, "effect_name": "Hedges' g",
            "effect_ci": inf.NAN_PAIR, "effect_independent": math.nan, "effect_independent_ci": inf.NAN_PAIR,
            "difference": math.nan, "difference_ci": inf.NAN_PAIR, "difference_independent_ci": inf.NAN_PAIR,
            "values": {}, "runs": {}, "pairs": None, "unpaired": {}, "statistic": "", "groups": 2,
            "power_kind": power.TWO_SAMPLE, "reason": "", "note": ""}
    base.update(fields)
    return base


def summarise(values: Iterable[float]) -> dict:
    mean, half, n = mean_ci(values)
    return {"mean": mean, "ci": half, "runs": n}


def missing(key: str, finding: str, title: str, paper: str, claim: str, test: str, names: Sequence[str],
            systems: dict[str, System]) -> dict:
    absent = [n for n in names if n not in systems]
    return row(key, finding, title, paper, claim, test, verdict=NOT_TESTED,
               note="no " + " and no ".join(absent) + " runs among these")


def per_seed(system: System, value: Callable[[Run], float]) -> tuple[np.ndarray, dict]:
    """The finite values of a system's runs, and seed -> value for the seeds it ran once."""
    values = [(run.seed, value(run)) for run in system.runs]
    counts = {}
    for seed, _ in values:
        counts[seed] = counts.get(seed, 0) + 1
    return (inf.finite(v for _, v in values),
            {seed: v for seed, v in values if counts[seed] == 1 and v is not None and np.isfinite(v)})


def fill_comparison(result: dict, a: np.ndarray, b: np.ndarray, by_a: dict, by_b: dict, pair: bool) -> None:
    """The tests of a - b into the row: paired by seed when `pair` and 2 or more seeds are shared,
    Welch's test otherwise; Welch's always as the independent view."""
    independent = inf.welch(a, b)
    result.update(p_independent=independent["p"], effect_independent=independent["g"],
                  effect_independent_ci=independent["g_ci"], difference_independent_ci=independent["ci"])
    if result["claim"] in (DIFFERS, SAME):
        result["p_independent_equivalence"] = inf.equivalence_independent(a, b)
    matched = inf.paired(by_a, by_b) if pair else None
    if matched is not None and matched["pairs"] >= 2:
        result.update(p=matched["p"], p_wilcoxon=matched["p_wilcoxon"], effect=matched["g"],
                      effect_ci=matched["g_ci"], effect_name="Hedges' g_z (paired)",
                      difference=matched["difference"], difference_ci=matched["ci"], pairs=matched["pairs"],
                      unpaired={"a": matched["unpaired_a"], "b": matched["unpaired_b"]}, groups=1,
                      power_kind=power.PAIRED, reason=matched["reason"],
                      equivalence_bound_z=matched.get("equivalence_bound_z", math.nan))
        if result["claim"] in (DIFFERS, SAME):
            result["p_equivalence"] = inf.equivalence_paired(by_a, by_b)
        return
    if matched is not None:
        result.update(pairs=matched["pairs"], test=WELCH,
                      note="fewer than 2 seeds run by both systems: Welch's test of the runs")
    result.update(p=independent["p"], effect=independent["g"], effect_ci=independent["g_ci"],
                  difference=independent["difference"], difference_ci=independent["ci"],
                  reason=independent["reason"], p_equivalence=result["p_independent_equivalence"])


def two_sample(key: str, finding: str, title: str, paper: str, claim: str, systems: dict[str, System],
               a_name: str, b_name: str, value: Callable[[Run], float], unit: str = "",
               relative: bool = False, pair: bool = True) -> dict:
    """A row comparing one value per run of system a with that of system b (a - b), seed by seed
    when `pair` (Lamarckian against Darwinian)."""
    test = PAIRED if pair else WELCH
    if a_name not in systems or b_name not in systems:
        return missing(key, finding, title, paper, claim, test, (a_name, b_name), systems)
    a, by_a = per_seed(systems[a_name], value)
    b, by_b = per_seed(systems[b_name], value)
    result = row(key, finding, title, paper, claim, test,
                 values={a_name: summarise(a), b_name: summarise(b)},
                 runs={a_name: int(a.size), b_name: int(b.size)})
    if a.size == 0 or b.size == 0:
        result.update(verdict=NOT_TESTED, note="no value in the runs of one system")
        return result
    fill_comparison(result, a, b, by_a, by_b, pair)
    if result["unpaired"]:
        result["unpaired"] = {a_name: result["unpaired"]["a"], b_name: result["unpaired"]["b"]}
    text = f"{a_name} {a.mean():.4g}{unit} vs {b_name} {b.mean():.4g}{unit}"
    if relative and b.mean() != 0:
        percent = float((a.mean() - b.mean()) / abs(b.mean()) * 100)
        result["relative_percent"] = percent
        result["relative_percent_ci"] = inf.bca_interval(
            (a, b), lambda x, y: (x.mean() - y.mean()) / abs(y.mean()) * 100 if y.mean() else math.nan)
        text += f" ({percent:+.1f}%)"
    result["statistic"] = text
    return result


def one_group(key: str, finding: str, title: str, paper: str, claim: str, systems: dict[str, System],
              names: Sequence[str], value: Callable[[Run], float], describe: Callable[..., str],
              others: Sequence[str] = (), absent_note: str = "no value in these runs") -> dict:
    """A row on one value per run of the runs of `names` (one system, or several together)
    against 0 (e.g. a change, a correlation or a gain); `others` are shown beside it, untested.
    Several systems together are tested one value per seed, the mean of that seed's runs of
    them: the systems of one seed share generation 0, so their runs are not independent."""
    if any(n not in systems for n in names):
        return missing(key, finding, title, paper, claim, ONE_SAMPLE, names, systems)
    per_system = {n: inf.finite(value(run) for run in systems[n].runs) for n in names}
    by_seed: dict[int, list[float]] = {}
    for n in names:
        for run in systems[n].runs:
            v = value(run)
            if math.isfinite(v):
                by_seed.setdefault(run.seed, []).append(v)
    a = np.array([float(np.mean(by_seed[seed])) for seed in sorted(by_seed)], dtype=float)
    result = row(key, finding, title, paper, claim, ONE_SAMPLE if len(names) == 1 else ONE_SAMPLE_SEEDS, groups=1,
                 power_kind=power.ONE_SAMPLE,
                 values={n: summarise(v) for n, v in per_system.items()},
                 runs={n: int(v.size) for n, v in per_system.items()})
    if len(names) > 1:
        result["values"]["together"] = summarise(a)
        result["seeds"] = int(a.size)
    for other in others:
        if other in systems:
            result["values"][other] = summarise(inf.finite(value(run) for run in systems[other].runs))
    if a.size == 0:
        result.update(verdict=NOT_TESTED, note=absent_note)
        return result
    test = inf.one_sample(a)
    result.update(p=test["p"], p_wilcoxon=test.get("p_wilcoxon", math.nan), effect=test["g"], effect_ci=test["g_ci"],
                  difference=test["mean"], difference_ci=test["ci"], reason=test["reason"],
                  statistic=describe(result["values"]))
    return result


def contrast_row(key: str, finding: str, title: str, paper: str, systems: dict[str, System],
                 value: Callable[[Run], float]) -> dict:
    """(lamarckian - its control) - (darwinian - its control): whether Lamarckism amplifies the
    learning delta's excess over fixed bodies. scipy has no test of a contrast of four means:
    Welch-Satterthwaite's degrees of freedom, by hand (with two groups it is Welch's test)."""
    names = (LAM, FIXED_LAM, DAR, FIXED_DAR)
    if any(n not in systems for n in names):
        return missing(key, finding, title, paper, HIGHER, CONTRAST, names, systems)
    groups = [inf.finite(value(run) for run in systems[n].runs) for n in names]
    result = row(key, finding, title, paper, HIGHER, CONTRAST, groups=4, power_kind=power.CONTRAST,
                 values={n: summarise(g) for n, g in zip(names, groups)},
                 runs={n: int(g.size) for n, g in zip(names, groups)})
    if any(g.size == 0 for g in groups):
        result.update(verdict=NOT_TESTED, note="no value in the runs of one system")
        return result
    difference = float((groups[0].mean() - groups[1].mean()) - (groups[2].mean() - groups[3].mean()))
    result.update(difference=difference,
                  statistic=f"({LAM} - control) - ({DAR} - control) = {difference:+.4g}")
    if any(g.size < 2 for g in groups):
        result["reason"] = inf.ONE_RUN
        return result
    result.update(contrast_test(groups, difference))
    return result


def contrast_test(groups: list[np.ndarray], difference: float) -> dict:
    variances = [g.var(ddof=1) / g.size for g in groups]
    se = math.sqrt(sum(variances))
    if inf.no_spread(math.sqrt(sum(g.var(ddof=1) for g in groups)), *groups):
        return {"reason": inf.NO_SPREAD}
    df = sum(variances) ** 2 / sum(v * v / (g.size - 1) for v, g in zip(variances, groups) if v > 0)
    sd, scale = inf.pooled_sd(*groups), math.sqrt(sum(1.0 / g.size for g in groups))
    pooled_df = sum(g.size for g in groups) - len(groups)
    return {"p": float(2 * scipy_stats.t.sf(abs(difference) / se, df)),
            "difference_ci": inf.t_interval(difference, se, df),
            "effect": difference / sd * inf.hedges_j(pooled_df),
            "effect_ci": inf.g_interval(difference / (sd * scale), pooled_df, scale)}


def efficiency_row(systems: dict[str, System]) -> dict:
    key, finding = "efficiency", "ii"
    title = "Efficiency: when the Lamarckian best reaches the Darwinian final best"
    generation, of = PAPER_EFFICIENCY
    paper = (f"the Lamarckian mean of the best reaches the Darwinian final value at about "
             f"generation {generation} of {of}: the same result with about half the evaluations")
    test = (PAIRED + ": the first generation at which each run's best reaches the Darwinian "
            "final mean of the best")
    if LAM not in systems or DAR not in systems:
        return missing(key, finding, title, paper, LOWER, test, (LAM, DAR), systems)
    lam = [best_series(run) for run in systems[LAM].runs if run.generations]
    dar = [best_series(run) for run in systems[DAR].runs if run.generations]
    if not lam or not dar:
        return row(key, finding, title, paper, LOWER, test, verdict=NOT_TESTED,
                   note="no completed generation in one system")
    target = float(np.mean([s[-1] for s in dar]))

    def reach(run):
        return first_reaching(best_series(run), target) if run.generations else math.nan

    def mean_curve_reach(lam_runs, dar_runs):
        """The headline: the first generation of the Lamarckian curve of means."""
        length = min(len(s) for s in lam_runs)
        curve = np.mean([s[:length] for s in lam_runs], axis=0)
        return first_reaching(curve, float(np.mean([s[-1] for s in dar_runs])))

    result = two_sample(key, finding, title, paper, LOWER, systems, LAM, DAR, reach)
    result["test"] = test if result["pairs"] and result["pairs"] >= 2 else WELCH + ": first generations"
    headline, last = mean_curve_reach(lam, dar), min(len(s) for s in lam) - 1
    low, high = inf.bca_interval((lam, dar), mean_curve_reach)
    reached = "not reached" if headline > last else f"generation {headline} of {last}"
    interval = ("95% BCa interval " + ", ".join("not reached" if v > last else f"{v:.0f}" for v in (low, high))
                if number(low) else "no interval below 20 runs")
    g, h = result["values"][LAM]["mean"], result["values"][DAR]["mean"]
    result.update(darwinian_final_best=target, generation_reaching=headline, last_generation=last,
                  generation_reaching_ci=[low, high],
                  statistic=(f"mean best of {LAM} reaches {target:.4g}: {reached} ({interval}); "
                             f"per run, first generation {g:.3g} vs {h:.3g} for {DAR}"),
                  note="a run that never reaches the target counts as one generation past its last")
    return result


def rows_of(systems: dict[str, System]) -> list[dict]:
    """Every row of the table, untested for what the bags cannot support."""
    rows = [
        two_sample("final_mean_fitness", "i", "Final mean fitness",
                   "Lamarckian evolution ends with a higher mean fitness than Darwinian, about 25% higher",
                   HIGHER, systems, LAM, DAR, lambda run: final_mean(run, run.final) if run.final else math.nan,
                   relative=True),
        two_sample("final_best_fitness", "i", "Final best fitness",
                   "Lamarckian evolution ends with a higher best fitness than Darwinian",
                   HIGHER, systems, LAM, DAR, lambda run: final_best(run, run.final) if run.final else math.nan,
                   relative=True),
        efficiency_row(systems),
        two_sample("newborn_fitness_before", "iii", "Newborn fitness before learning",
                   "Lamarckian newborns are fitter before learning: their inherited brains match their bodies "
                   "better (except in a few generations at the start)",
                   HIGHER, systems, LAM, DAR, newborn_before),
        *gain_rows(systems),
        two_sample("learning_delta_lamarckian_vs_control", "iv",
                   "Learning delta, Lamarckian against its fixed-body control",
                   "evolving bodies learn more than the fixed initial bodies (morphological intelligence)",
                   HIGHER, systems, LAM, FIXED_LAM, learning_delta, relative=True, pair=False),
        two_sample("learning_delta_darwinian_vs_control", "iv",
                   "Learning delta, Darwinian against its fixed-body control",
                   "evolving bodies learn more than the fixed initial bodies (morphological intelligence)",
                   HIGHER, systems, DAR, FIXED_DAR, learning_delta, relative=True, pair=False),
        contrast_row("morphological_intelligence_amplified", "iv",
                     "Learning delta above the control, Lamarckian against Darwinian",
                     "Lamarckism amplifies morphological intelligence: its excess over its control is larger",
                     systems, learning_delta),
    ]
    for k, trait in enumerate(TRAITS):
        differs = trait in TRAITS_THAT_DIFFER
        rows.append(two_sample(
            f"trait_{trait}", "v", f"Trait: {TRAIT_TITLES[trait]} (final populations)",
            "differs between the systems" if differs else "does not differ between the systems",
            DIFFERS if differs else SAME, systems, LAM, DAR, final_trait(k)))

    def change_text(values):
        return "; ".join(f"{name} {v['mean']:+.4g}" for name, v in values.items()) + " (last - first generation)"

    for name in (LAM, DAR):
        rows.append(one_group(f"diversity_{name}", "vi", f"Morphological diversity over the generations, {name}",
                              "diversity falls as bodies converge and children come to resemble their parents",
                              LOWER, systems, (name,), diversity_change, change_text))
    rows += correlation_rows(systems)
    rows.append(pca_row(systems))
    return rows


def correlation_rows(systems: dict[str, System]) -> list[dict]:
    """(vii): the within-generation correlation of tree distance and fitness, one Fisher-z mean per run."""
    def text(values):
        return "; ".join(f"{name} r = {v['mean']:+.3g}" for name, v in values.items()) + \
            " (within generations, Fisher-z mean per run, mean over runs)"

    paper = ("the closer a newborn's body is to its fitter parent's, the fitter it is: the inherited brain suits a "
             "similar body")
    rows = [one_group("tree_distance_vs_fitness", "vii", "Tree distance to the fitter parent against fitness, "
                      "Lamarckian", paper, LOWER, systems, (LAM,), distance_fitness_correlation, text, others=(DAR,)),
            one_group("tree_distance_vs_fitness_darwinian", "vii", "Tree distance to the fitter parent against "
                      "fitness, Darwinian", paper, LOWER, systems, (DAR,), distance_fitness_correlation, text)]
    comparison = two_sample("tree_distance_vs_fitness_lamarckian_vs_darwinian", "vii",
                            "Tree distance against fitness, Lamarckian against Darwinian",
                            paper + "; stronger where the learned brain is inherited (the mechanism's "
                            "prediction, not a number of the paper)", LOWER, systems, LAM, DAR,
                            distance_fitness_correlation)
    return rows + [comparison]


def gain_rows(systems: dict[str, System]) -> list[dict]:
    """(iii) the inheritance gain: per system and for both together against 0, and the two
    systems seed by seed."""
    paper = ("the inherited learned change makes the newborn fitter: the inheritance gain (fitness with the "
             "brain parent's learned change minus without it) is positive")

    def text(values):
        return "; ".join(f"{name} {v['mean']:+.4g}" for name, v in values.items()) + " (mean gain per run)"

    rows = [one_group("inheritance_gain", "iii", "Inheritance gain, both systems", paper, HIGHER, systems,
                      (LAM, DAR), inheritance_gain, text, absent_note=NO_TWIN)]
    for name in (LAM, DAR):
        rows.append(one_group(f"inheritance_gain_{name}", "iii", f"Inheritance gain, {name}", paper, HIGHER,
                              systems, (name,), inheritance_gain, text, absent_note=NO_TWIN))
    comparison = two_sample("inheritance_gain_lamarckian_vs_darwinian", "iii",
                            "Inheritance gain, Lamarckian against Darwinian",
                            "the same gain in both systems (not a claim of the paper: the gain is a property of "
                            "the learned change, whichever way it is handed on)", SAME, systems, LAM, DAR,
                            inheritance_gain)
    if comparison.get("verdict") == NOT_TESTED and LAM in systems and DAR in systems:
        comparison["note"] = NO_TWIN
    return rows + [comparison]


# --------------------------------------------------------------------------------------------
# The section

CONTROL_ROWS = {LAM: ("learning_delta_lamarckian_vs_control", FIXED_LAM),
                DAR: ("learning_delta_darwinian_vs_control", FIXED_DAR)}


def learning_delta_summary(systems: list[System], findings: dict) -> dict:
    """Each system's learning delta, the mean over runs of one value per run (generations >= 1,
    learned newborns), and how much higher it is than its fixed-body control's in percent (the
    paper's morphological intelligence), as the findings rows (iv) have it."""
    rows = {r["id"]: r for r in findings["rows"]}
    result = {"mean_learning_delta": {s.name: mean_ci(learning_delta(run) for run in s.runs)[0] for s in systems},
              "percent_above_own_control": {}, "percent_above_own_control_ci": {}, "control_of": {}}
    for name, (key, control) in CONTROL_ROWS.items():
        r = rows.get(key)
        if r is not None and number(r.get("relative_percent")):
            result["percent_above_own_control"][name] = r["relative_percent"]
            result["percent_above_own_control_ci"][name] = r.get("relative_percent_ci")
            result["control_of"][name] = control
    return result


def findings_summary(systems: list[System], notes: Notes) -> dict:
    """The findings section of summary.json: its rows, the inheritance table and the method."""
    named = {s.name: s for s in systems}
    rows = rows_of(named)
    families = resolve(rows)
    return {"rows": rows, "inheritance": inheritance(named, notes),
            "runs": {name: len(s.runs) for name, s in named.items()}, "method": method(families)}

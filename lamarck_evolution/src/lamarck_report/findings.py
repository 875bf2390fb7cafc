"""The paper's findings checked one by one, from the runs of a study.

Each finding becomes a row: what the paper says, the statistic here with a standardised effect
size and 95% intervals, the test and its Bonferroni-corrected p, the runs per system, and a
verdict in words. The unit of replication is the run (seed): every statistic first reduces a run
to one value (its final population's mean fitness, its newborns' mean fitness before learning,
...), and the tests compare those values across runs, never individuals pooled over runs (which
would count one run's correlated robots as independent evidence).

Verdicts:
    as in the paper             the test resolves the difference (or the equivalence) the
                                paper reports, in the paper's direction
    the opposite                it resolves the other way: a difference against the paper's
                                direction, no difference where the paper finds one, or a
                                difference where the paper finds none
    not resolved at this scale  neither; the row names the runs per system that a power
                                calculation from the observed effect says would resolve it
    not tested                  the bags lack a system or a measure the row needs

A claim of a difference is resolved by Welch's t-test over runs; a claim of no difference by
an equivalence test (two one-sided Welch tests that |d| < stats.EQUIVALENCE_BOUND). Both are
Bonferroni-corrected over every test of the table, and the power calculation uses the same
corrected alpha, so its seed counts are for a study that reports this whole table.

Besides the rows, each system's inheritance at birth: the share of newborns whose developed
body equals the body of the parent that gave them their brain, and their tree edit distance to
that parent (the mechanism the paper names: an inherited brain helps only a body like the one it
was learned on).
"""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from typing import TYPE_CHECKING, Callable, Iterable, Optional, Sequence

import numpy as np
from scipy import stats as scipy_stats

from .morphology import TRAIT_TITLES, TRAITS, population_traits
from .stats import (ALPHA, BOOTSTRAP_REPLICATES, BOOTSTRAP_SEED, CONFIDENCE, EQUIVALENCE_BOUND,
                    POWER, bonferroni, bootstrap, cohens_d, d_interval, finite, final_best,
                    final_mean, mean_ci, mean_or_nan, one_sample, percentile_interval,
                    pooled_sd, seeds_for_equivalence, seeds_to_detect, standardised, welch,
                    welch_equivalence)

if TYPE_CHECKING:
    from .runs import Notes, Robot, Run
    from .stats import System

LAM, DAR = "lamarckian", "darwinian"
FIXED_LAM, FIXED_DAR = "fixed_body_lamarckian", "fixed_body_darwinian"

AS_IN_PAPER = "as in the paper"
OPPOSITE = "the opposite"
NOT_RESOLVED = "not resolved at this scale"
NOT_TESTED = "not tested"

# What a row claims about a - b (or about one system's values, for a one-sample row).
HIGHER, LOWER, DIFFERS, SAME = "higher", "lower", "differs", "same"

# The traits the paper finds to differ between the systems; the other five do not.
TRAITS_THAT_DIFFER = ("branching", "limbs", "symmetry")
# The paper's efficiency point: its Lamarckian mean of the best reaches the Darwinian final
# value at about generation 14 of 30.
PAPER_EFFICIENCY = (14, 30)

WELCH = "Welch's t-test, one value per run"
ONE_SAMPLE = "one-sample t-test of mean = 0, one value per run"
CONTRAST = "Welch-Satterthwaite t-test of the contrast of four system means, one value per run"
HOTELLING = "Hotelling's T^2 of the runs' centroids on PC1 and PC2"


# --------------------------------------------------------------------------------------------
# One value per run

def later_newborns(run: Run) -> list[Robot]:
    """The newborns of every completed generation after the initial one (generation 0 is the
    same population in every system of one seed, so it can only dilute a difference)."""
    return [r for g in run.generations if g.index > 0 for r in run.newborns(g.index)]


def newborn_before(run: Run) -> float:
    return mean_or_nan([r.fitness_before for r in later_newborns(run)])


def learning_delta(run: Run) -> float:
    """Mean after - before over the newborns that were learned: a body without hinges has no
    brain to learn, and the fixed-body controls keep such bodies in every generation (they are
    always dropped, and their bodies handed on), so counting their zero would measure bodies
    without hinges, not learning."""
    return mean_or_nan([r.learning_delta for r in later_newborns(run) if r.was_learned])


def best_series(run: Run) -> np.ndarray:
    """The population's best fitness after each generation of a run."""
    values = []
    for generation in run.generations:
        fitness = [run.robots[i].fitness_after for i in generation.population if i in run.robots]
        values.append(max(fitness) if fitness else math.nan)
    return np.array(values, dtype=float)


def first_reaching(series: np.ndarray, target: float) -> Optional[int]:
    """The first generation whose best reaches `target`; len(series) (one past the last) when
    none does, so a run that never gets there counts as the latest."""
    reached = np.nonzero(series >= target)[0]
    return int(reached[0]) if reached.size else len(series)


def final_trait(k: int) -> Callable[[Run], float]:
    def value(run):
        traits = population_traits(run, run.final) if run.final else np.zeros((0, len(TRAITS)))
        return float(traits[:, k].mean()) if traits.size else math.nan
    return value


def diversity_change(run: Run) -> float:
    """The population's diversity after the last generation minus after the first."""
    if len(run.generations) < 2:
        return math.nan
    return run.generations[-1].diversity - run.generations[0].diversity


def distance_fitness_correlation(run: Run) -> float:
    """Pearson r of the newborns' tree distance to their fitter parent and their fitness."""
    pairs = np.array([(r.tree_distance, r.fitness_after) for r in later_newborns(run)
                      if r.tree_distance is not None and np.isfinite(r.fitness_after)],
                     dtype=float).reshape(-1, 2)
    if len(pairs) < 3 or np.ptp(pairs[:, 0]) == 0 or np.ptp(pairs[:, 1]) == 0:
        return math.nan
    return float(np.corrcoef(pairs[:, 0], pairs[:, 1])[0, 1])


# --------------------------------------------------------------------------------------------
# Rows

def row(key: str, finding: str, title: str, paper: str, claim: str, test: str, **fields) -> dict:
    base = {"id": key, "finding": finding, "title": title, "paper": paper, "claim": claim,
            "test": test, "p": math.nan, "p_equivalence": math.nan, "effect": math.nan,
            "effect_name": "Cohen's d", "effect_ci": [math.nan, math.nan],
            "difference": math.nan, "difference_ci": [math.nan, math.nan],
            "values": {}, "runs": {}, "statistic": "", "groups": 2, "note": ""}
    base.update(fields)
    return base


def summarise(values: Iterable[float]) -> dict:
    mean, half, n = mean_ci(values)
    return {"mean": mean, "ci": half, "runs": n}


def missing(key: str, finding: str, title: str, paper: str, claim: str, test: str, names: Sequence[str],
            systems: dict[str, System]) -> dict:
    absent = [n for n in names if n not in systems]
    return row(key, finding, title, paper, claim, test, verdict=NOT_TESTED,
               note="no " + " and no ".join(absent) + " runs in these bags")


def two_sample(key: str, finding: str, title: str, paper: str, claim: str, systems: dict[str, System],
               a_name: str, b_name: str, value: Callable[[Run], float], unit: str = "",
               relative: bool = False) -> dict:
    """A row comparing one value per run of system a with that of system b (a - b)."""
    if a_name not in systems or b_name not in systems:
        return missing(key, finding, title, paper, claim, WELCH, (a_name, b_name), systems)
    a = finite(value(run) for run in systems[a_name].runs)
    b = finite(value(run) for run in systems[b_name].runs)
    result = row(key, finding, title, paper, claim, WELCH,
                 values={a_name: summarise(a), b_name: summarise(b)},
                 runs={a_name: int(a.size), b_name: int(b.size)})
    if a.size == 0 or b.size == 0:
        result.update(verdict=NOT_TESTED, note="no value in the runs of one system")
        return result
    difference = float(a.mean() - b.mean())
    d = cohens_d(a, b)
    p, _ = welch(a, b)
    result.update(difference=difference, effect=d, effect_ci=d_interval(d, (a.size, b.size)), p=p,
                  difference_ci=percentile_interval(bootstrap((a, b), lambda x, y: x.mean() - y.mean())))
    if claim in (DIFFERS, SAME):
        result["p_equivalence"] = welch_equivalence(a, b)
    text = f"{a_name} {a.mean():.4g}{unit} vs {b_name} {b.mean():.4g}{unit}"
    if relative and b.mean() != 0:
        percent = difference / abs(b.mean()) * 100
        result["relative_percent"] = percent
        result["relative_percent_ci"] = percentile_interval(bootstrap(
            (a, b), lambda x, y: (x.mean() - y.mean()) / abs(y.mean()) * 100 if y.mean() else math.nan))
        text += f" ({percent:+.1f}%)"
    result["statistic"] = text
    return result


def one_group(key: str, finding: str, title: str, paper: str, claim: str, systems: dict[str, System], name: str,
              value: Callable[[Run], float], describe: Callable[..., str], others: Sequence[str] = ()) -> dict:
    """A row on one value per run of one system against 0 (e.g. a change or a correlation);
    `others` are systems whose values are shown beside it, untested."""
    if name not in systems:
        return missing(key, finding, title, paper, claim, ONE_SAMPLE, (name,), systems)
    a = finite(value(run) for run in systems[name].runs)
    result = row(key, finding, title, paper, claim, ONE_SAMPLE, groups=1,
                 values={name: summarise(a)}, runs={name: int(a.size)})
    for other in others:
        if other in systems:
            result["values"][other] = summarise(finite(value(run) for run in systems[other].runs))
    if a.size == 0:
        result.update(verdict=NOT_TESTED, note="no value in these runs")
        return result
    p, d = one_sample(a)
    result.update(p=p, effect=d, effect_ci=d_interval(d, (a.size,)) if a.size > 1 else [math.nan] * 2,
                  difference=float(a.mean()),
                  difference_ci=percentile_interval(bootstrap((a,), lambda x: x.mean())),
                  statistic=describe(result["values"]))
    return result


def contrast_row(key: str, finding: str, title: str, paper: str, systems: dict[str, System],
                 value: Callable[[Run], float]) -> dict:
    """(lamarckian - its control) - (darwinian - its control): whether Lamarckism amplifies
    the learning delta's excess over fixed bodies."""
    names = (LAM, FIXED_LAM, DAR, FIXED_DAR)
    if any(n not in systems for n in names):
        return missing(key, finding, title, paper, HIGHER, CONTRAST, names, systems)
    groups = [finite(value(run) for run in systems[n].runs) for n in names]
    result = row(key, finding, title, paper, HIGHER, CONTRAST, groups=4,
                 values={n: summarise(g) for n, g in zip(names, groups)},
                 runs={n: int(g.size) for n, g in zip(names, groups)})
    if any(g.size < 2 for g in groups):
        result.update(verdict=NOT_RESOLVED, note="needs at least 2 runs of each of the four systems")
        return result

    def contrast(lam, fixed_lam, dar, fixed_dar):
        return (lam.mean() - fixed_lam.mean()) - (dar.mean() - fixed_dar.mean())

    difference = float(contrast(*groups))
    variances = [g.var(ddof=1) / g.size for g in groups]
    se = math.sqrt(sum(variances))
    if se == 0:
        p = 1.0 if difference == 0 else 0.0
    else:
        df = sum(variances) ** 2 / sum(v * v / (g.size - 1) for v, g in zip(variances, groups) if v > 0)
        p = float(2 * scipy_stats.t.sf(abs(difference) / se, df))
    d = standardised(difference, pooled_sd(*groups))
    result.update(difference=difference, p=p, effect=d,
                  effect_ci=d_interval(d, [g.size for g in groups]),
                  difference_ci=percentile_interval(bootstrap(groups, contrast)),
                  statistic=f"({LAM} - control) - ({DAR} - control) = {difference:+.4g}")
    return result


def efficiency_row(systems: dict[str, System]) -> dict:
    key, finding = "efficiency", "ii"
    title = "Efficiency: when the Lamarckian best reaches the Darwinian final best"
    generation, of = PAPER_EFFICIENCY
    paper = (f"the Lamarckian mean of the best reaches the Darwinian final value at about "
             f"generation {generation} of {of}: the same result with about half the evaluations")
    test = (WELCH + ": the first generation at which each run's best reaches the Darwinian "
            "final mean of the best, Lamarckian runs against Darwinian runs")
    if LAM not in systems or DAR not in systems:
        return missing(key, finding, title, paper, LOWER, test, (LAM, DAR), systems)
    lam = [best_series(run) for run in systems[LAM].runs if run.generations]
    dar = [best_series(run) for run in systems[DAR].runs if run.generations]
    if not lam or not dar:
        return row(key, finding, title, paper, LOWER, test, verdict=NOT_TESTED,
                   note="no completed generation in one system")

    def reach(lam_runs, dar_runs):
        target = float(np.mean([s[-1] for s in dar_runs]))
        return (np.array([first_reaching(s, target) for s in lam_runs]),
                np.array([first_reaching(s, target) for s in dar_runs]), target)

    def mean_curve_reach(lam_runs, dar_runs):
        """The headline: the first generation of the Lamarckian curve of means."""
        length = min(len(s) for s in lam_runs)
        curve = np.mean([s[:length] for s in lam_runs], axis=0)
        return first_reaching(curve, float(np.mean([s[-1] for s in dar_runs])))

    g, h, target = reach(lam, dar)
    headline = mean_curve_reach(lam, dar)
    last = min(len(s) for s in lam) - 1
    result = row(key, finding, title, paper, LOWER, test,
                 values={LAM: summarise(g), DAR: summarise(h)}, runs={LAM: len(lam), DAR: len(dar)},
                 darwinian_final_best=target, generation_reaching=headline, last_generation=last,
                 generation_reaching_ci=percentile_interval(bootstrap((lam, dar), mean_curve_reach)))
    d = cohens_d(g, h)
    p, _ = welch(g, h)

    def gap(lam_runs, dar_runs):
        lam_first, dar_first, _ = reach(lam_runs, dar_runs)
        return lam_first.mean() - dar_first.mean()

    low, high = result["generation_reaching_ci"]
    reached = "not reached" if headline > last else f"generation {headline} of {last}"
    interval = ", ".join("not reached" if v > last else f"{v:.0f}" for v in (low, high))
    result.update(difference=float(g.mean() - h.mean()), effect=d, p=p,
                  effect_ci=d_interval(d, (g.size, h.size)),
                  difference_ci=percentile_interval(bootstrap((lam, dar), gap)),
                  statistic=(f"mean best of {LAM} reaches {target:.4g}: {reached} (95% CI {interval}); "
                             f"per run, first generation {g.mean():.3g} vs {h.mean():.3g} for {DAR}"),
                  note="a run that never reaches the target counts as one generation past its last")
    return result


def hotelling(a: np.ndarray, b: np.ndarray) -> float:
    """Hotelling's two-sample T^2 of the rows of a and b: (p, Mahalanobis distance D of the
    means with the pooled covariance); p NaN when there are too few runs for its F test."""
    na, nb, dims = len(a), len(b), a.shape[1]
    if na < 2 or nb < 2:
        return math.nan, math.nan
    difference = a.mean(axis=0) - b.mean(axis=0)
    pooled = ((na - 1) * np.cov(a, rowvar=False) + (nb - 1) * np.cov(b, rowvar=False)) / (na + nb - 2)
    distance2 = float(difference @ np.linalg.pinv(np.atleast_2d(pooled)) @ difference)
    distance = math.sqrt(max(0.0, distance2))
    df2 = na + nb - dims - 1
    if df2 < 1:
        return math.nan, distance
    t2 = na * nb / (na + nb) * distance2
    return float(scipy_stats.f.sf(t2 * df2 / (dims * (na + nb - 2)), dims, df2)), distance


def pca_row(systems: dict[str, System]) -> dict:
    key, finding = "pca", "viii"
    title = "PCA of the traits of the final populations"
    paper = "the principal components of the eight traits do not separate the two systems"
    if LAM not in systems or DAR not in systems:
        return missing(key, finding, title, paper, SAME, HOTELLING, (LAM, DAR), systems)
    per_run = {n: [population_traits(run, run.final) for run in systems[n].runs if run.final]
               for n in (LAM, DAR)}
    per_run = {n: [t for t in runs if t.size] for n, runs in per_run.items()}
    if min(len(v) for v in per_run.values()) == 0:
        return row(key, finding, title, paper, SAME, HOTELLING, verdict=NOT_TESTED,
                   note="no traits recorded in one system's final populations")
    data = np.vstack([t for runs in per_run.values() for t in runs])
    spread = data.std(axis=0)
    keep = spread > 0
    if keep.sum() < 2:
        return row(key, finding, title, paper, SAME, HOTELLING, verdict=NOT_TESTED,
                   note="fewer than two traits vary")
    centre = data[:, keep].mean(axis=0)
    _, singular, axes = np.linalg.svd((data[:, keep] - centre) / spread[keep], full_matrices=False)
    explained = singular ** 2 / np.sum(singular ** 2)

    def centroids(runs):
        return np.array([(((t[:, keep] - centre) / spread[keep]) @ axes[:2].T).mean(axis=0) for t in runs])

    a, b = centroids(per_run[LAM]), centroids(per_run[DAR])
    p, distance = hotelling(a, b)
    replicate_distance = bootstrap((a, b), lambda x, y: hotelling(x, y)[1])
    kept = replicate_distance[~np.isnan(replicate_distance)]
    # The equivalence test: the bootstrap's share of replicates at or beyond the bound is the p
    # of "D < bound" (small: the systems' centroids are closer than the bound).
    p_equivalence = (np.sum(kept >= EQUIVALENCE_BOUND) + 1) / (kept.size + 1) if kept.size else math.nan
    return row(key, finding, title, paper, SAME, HOTELLING,
               values={LAM: {"centroid": a.mean(axis=0).tolist(), "runs": len(a)},
                       DAR: {"centroid": b.mean(axis=0).tolist(), "runs": len(b)}},
               runs={LAM: len(a), DAR: len(b)}, p=p, p_equivalence=float(p_equivalence),
               effect=distance, effect_name="Mahalanobis D", effect_ci=percentile_interval(replicate_distance),
               explained=explained[:2].tolist(),
               statistic=(f"distance of the run centroids on PC1-PC2 ({explained[0] * 100:.0f}% + "
                          f"{explained[1] * 100:.0f}% of the variance): D = {fmt(distance)}"),
               note="D is biased upwards with few runs; the equivalence is the bootstrap share of D >= "
                    f"{EQUIVALENCE_BOUND}")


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
        two_sample("learning_delta_lamarckian_vs_control", "iv",
                   "Learning delta, Lamarckian against its fixed-body control",
                   "evolving bodies learn more than the fixed initial bodies (morphological intelligence)",
                   HIGHER, systems, LAM, FIXED_LAM, learning_delta),
        two_sample("learning_delta_darwinian_vs_control", "iv",
                   "Learning delta, Darwinian against its fixed-body control",
                   "evolving bodies learn more than the fixed initial bodies (morphological intelligence)",
                   HIGHER, systems, DAR, FIXED_DAR, learning_delta),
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
                              LOWER, systems, name, diversity_change, change_text))

    def correlation_text(values):
        return "; ".join(f"{name} r = {v['mean']:+.3g}" for name, v in values.items()) + " (mean over runs)"

    rows.append(one_group("tree_distance_vs_fitness", "vii",
                          "Tree distance to the fitter parent against fitness, Lamarckian",
                          "the closer a newborn's body is to its fitter parent's, the fitter it is: the "
                          "inherited brain suits a similar body",
                          LOWER, systems, LAM, distance_fitness_correlation, correlation_text, others=(DAR,)))
    rows.append(pca_row(systems))
    return rows


def resolve(rows: list[dict]) -> int:
    """Bonferroni over the rows the bags can test (every row but those "not tested"; with one run
    per system none has a p yet, but the power calculation is for this same table), then each
    row's verdict and the runs that would resolve it."""
    m = max(1, sum(1 for r in rows if r.get("verdict") != NOT_TESTED))
    for r in rows:
        r["bonferroni_m"] = m
        r["p_bonferroni"] = bonferroni(r["p"], m)
        r["p_equivalence_bonferroni"] = bonferroni(r["p_equivalence"], m)
        if "verdict" in r:
            r.setdefault("seeds_to_resolve", None)
            continue
        r.update(verdict_of(r, m))
    return m


def verdict_of(r: dict, m: int) -> dict:
    """The verdict, and when unresolved the runs per system to resolve it (the fewer of those
    that would show the observed effect and, for claims of (no) difference, its equivalence)."""
    if not np.isfinite(r["p"]):
        return {"verdict": NOT_RESOLVED, "seeds_to_resolve": None,
                "note": (r["note"] + "; " if r["note"] else "") + "needs at least 2 runs per system"}
    d, claim = r["effect"], r["claim"]
    significant = r["p_bonferroni"] < ALPHA
    equivalent = np.isfinite(r["p_equivalence_bonferroni"]) and r["p_equivalence_bonferroni"] < ALPHA
    sign = np.sign(r["difference"])
    if claim in (HIGHER, LOWER):
        wanted = 1 if claim == HIGHER else -1
        if significant:
            return {"verdict": AS_IN_PAPER if sign == wanted else OPPOSITE, "seeds_to_resolve": None}
    elif significant:
        return {"verdict": AS_IN_PAPER if claim == DIFFERS else OPPOSITE, "seeds_to_resolve": None}
    elif equivalent:
        return {"verdict": AS_IN_PAPER if claim == SAME else OPPOSITE, "seeds_to_resolve": None}
    detect = seeds_to_detect(abs(d), m, r["groups"])
    options = [("to show the difference", detect)]
    if claim in (DIFFERS, SAME):
        options.append(("to show equivalence", seeds_for_equivalence(abs(d), m, r["groups"])))
    options = [(how, n) for how, n in options if n is not None]
    if not options:
        return {"verdict": NOT_RESOLVED, "seeds_to_resolve": None, "resolve_by": "no effect observed"}
    how, n = min(options, key=lambda option: option[1])
    return {"verdict": NOT_RESOLVED, "seeds_to_resolve": n, "resolve_by": how}


# --------------------------------------------------------------------------------------------
# Inheritance at birth: the newborn and the parent that gave it its brain

def brain_parent(run: Run, robot: Robot, rule: str) -> Optional[Robot]:
    """The parent whose brain genotype a newborn inherited: the fitter of its two parents by
    fitness before or after learning (evolution.brain_parent), ties to the first, as the
    evolver chooses it. None without two known parents."""
    parents = [run.robots.get(p) for p in robot.parent_ids]
    if len(parents) != 2 or None in parents:
        return None
    first, second = parents
    if rule == "after_learning":
        return second if second.fitness_after > first.fitness_after else first
    return second if second.fitness_before > first.fitness_before else first


def fitter_after(run: Run, robot: Robot) -> Optional[Robot]:
    first, second = (run.robots[p] for p in robot.parent_ids)
    return second if second.fitness_after > first.fitness_after else first


def tree_distances(run: Run, pairs: list[tuple[Robot, Robot]], notes: Notes) -> list[float]:
    """Tree edit distances of (child, parent) pairs whose distance the bag does not hold, from
    the core's code (body_measures); NaN for each when it cannot run."""
    if not pairs:
        return []
    rosrun = shutil.which("rosrun")
    failure = "no rosrun"
    if rosrun:
        ids = {i for pair in pairs for i in pair}
        request = {"bodies": {str(i): [list(m) for m in run.robots[i].body] for i in ids},
                   "pairs": [list(pair) for pair in pairs], "populations": []}
        try:
            result = subprocess.run([rosrun, "lamarck_evolution", "body_measures"], input=json.dumps(request),
                                    capture_output=True, text=True, timeout=600)
            if result.returncode == 0:
                return [float(d) for d in json.loads(result.stdout)["distances"]]
            failure = (result.stderr or result.stdout).strip()[-300:]
        except (OSError, subprocess.TimeoutExpired, ValueError, KeyError) as error:
            failure = str(error)
    notes.add(f"{run.bag}: tree distances to the brain parent not computed ({failure})")
    return [math.nan] * len(pairs)


def inheritance_of_run(run: Run, notes: Notes) -> tuple[float, float, int]:
    """(share of newborns with their brain parent's body, mean tree distance to it) of a run."""
    evolution = run.config.get("evolution", {}) if isinstance(run.config, dict) else {}
    rule = evolution.get("brain_parent", "before_learning")
    same, distances, pending = [], {}, []
    for robot in later_newborns(run):
        parent = brain_parent(run, robot, rule)
        if parent is None:
            continue
        same.append(robot.body == parent.body)
        if robot.body == parent.body:
            distances[robot.id] = 0.0
        elif parent is fitter_after(run, robot) and robot.tree_distance is not None:
            distances[robot.id] = float(robot.tree_distance)   # the bag's, to the same parent
        else:
            pending.append((robot.id, parent.id))
    for (child, _), distance in zip(pending, tree_distances(run, pending, notes)):
        distances[child] = distance
    return mean_or_nan([float(s) for s in same]), mean_or_nan(list(distances.values())), len(same)


def inheritance(systems: dict[str, System], notes: Notes) -> dict:
    result = {}
    for name, system in systems.items():
        shares, distances, newborns = [], [], 0
        for run in system.runs:
            share, distance, count = inheritance_of_run(run, notes)
            shares.append(share)
            distances.append(distance)
            newborns += count
        share_mean, share_ci, runs = mean_ci(shares)
        distance_mean, distance_ci, _ = mean_ci(distances)
        result[name] = {"runs": runs, "newborns": newborns, "same_body_share": share_mean,
                        "same_body_share_ci": share_ci, "same_body_share_per_run": shares,
                        "tree_distance": distance_mean, "tree_distance_ci": distance_ci,
                        "tree_distance_per_run": distances}
    return result


# --------------------------------------------------------------------------------------------
# The section

def findings_summary(systems: list[System], notes: Notes) -> dict:
    """The findings section of summary.json: its rows, the inheritance table and the method."""
    named = {s.name: s for s in systems}
    rows = rows_of(named)
    m = resolve(rows)
    return {"rows": rows, "inheritance": inheritance(named, notes),
            "runs": {name: len(s.runs) for name, s in named.items()},
            "method": {"alpha": ALPHA, "bonferroni_m": m, "power": POWER, "confidence": CONFIDENCE,
                       "equivalence_bound": EQUIVALENCE_BOUND,
                       "bootstrap_replicates": BOOTSTRAP_REPLICATES, "bootstrap_seed": BOOTSTRAP_SEED}}


FINDINGS_HEADER = ("finding", "the paper", "here", "effect [95% CI]", "test", "p (Bonferroni)", "runs",
                   "verdict")
INHERITANCE_HEADER = ("system", "runs", "newborns", "same body as the brain parent",
                      "tree distance to the brain parent")


def number(value: object) -> bool:
    """True for a finite number (summary.json holds null where the report had NaN)."""
    return isinstance(value, (int, float)) and math.isfinite(value)


def fmt(value: Optional[float], spec: str = ".3g") -> str:
    return format(value, spec) if number(value) else "–"


def verdict_text(r: dict) -> str:
    text = r["verdict"]
    if r["verdict"] == NOT_RESOLVED:
        if r.get("seeds_to_resolve"):
            text += f" (about {r['seeds_to_resolve']} runs per system {r['resolve_by']})"
        elif r.get("resolve_by"):
            text += f" ({r['resolve_by']})"
    if r.get("note") and r["verdict"] in (NOT_TESTED, NOT_RESOLVED) and not r.get("seeds_to_resolve"):
        text += f": {r['note']}"
    return text


def finding_cells(r: dict) -> tuple[str, ...]:
    low, high = r["effect_ci"]
    effect = f"{r['effect_name']} {fmt(r['effect'])} [{fmt(low)}, {fmt(high)}]"
    if number(r["difference"]) and r["id"] != "pca":
        dlow, dhigh = r["difference_ci"]
        effect += f"; difference {fmt(r['difference'], '+.3g')} [{fmt(dlow, '+.3g')}, {fmt(dhigh, '+.3g')}]"
    p = fmt(r["p_bonferroni"])
    if number(r["p_equivalence_bonferroni"]):
        p += f"; equivalence {fmt(r['p_equivalence_bonferroni'])}"
    runs = " / ".join(str(n) for n in r["runs"].values()) or "–"
    return (f"({r['finding']}) {r['title']}", r["paper"], r["statistic"] or "–", effect, r["test"], p, runs,
            verdict_text(r))


def finding_rows(summary: dict) -> list[tuple[str, ...]]:
    return [finding_cells(r) for r in summary["findings"]["rows"]]


def inheritance_rows(summary: dict) -> list[tuple[str, ...]]:
    rows = []
    for name, s in summary["findings"]["inheritance"].items():
        share = fmt(s["same_body_share"] * 100 if number(s["same_body_share"]) else None, ".1f")
        if number(s["same_body_share_ci"]):
            share += f"% ± {fmt(s['same_body_share_ci'] * 100, '.1f')}"
        elif share != "–":
            share += "%"
        distance = fmt(s["tree_distance"])
        if number(s["tree_distance_ci"]):
            distance += f" ± {fmt(s['tree_distance_ci'], '.2g')}"
        rows.append((name, str(s["runs"]), str(s["newborns"]), share, distance))
    return rows


def method_text(summary: dict) -> str:
    method = summary["findings"]["method"]
    return (f"One value per run (seed) and system; tests and intervals are over runs, never over "
            f"individuals pooled across runs. p: Bonferroni-corrected over the {method['bonferroni_m']} rows of "
            f"the table that these bags can test (significance at {method['alpha']}); a claim of no difference "
            f"is tested by two one-sided Welch tests that |d| < {method['equivalence_bound']} (equivalence). "
            f"Effect: Cohen's d (pooled standard deviation) with the normal-approximation interval; difference: a "
            f"{method['confidence'] * 100:.0f}% percentile bootstrap over runs ({method['bootstrap_replicates']} "
            f"replicates, seed {method['bootstrap_seed']}). Not resolved: the runs per system with which a "
            f"true effect of the observed size would be resolved with power {method['power']} at the corrected "
            "alpha (the t-test's power from the noncentral t; equivalence by the normal approximation). "
            "Runs: per system compared. Newborns: those of every generation after "
            "the initial one (which all systems of a seed share); the learning delta counts learned newborns "
            "only.")


INHERITANCE_NOTE = ("Newborns of every generation after the initial one. Brain parent: the parent whose brain "
                    "genotype the newborn inherited (the fitter of its two parents by evolution.brain_parent, "
                    "ties to the first). Same body: its developed body is module for module its brain parent's. "
                    "Tree distance: the tree edit distance of the two bodies (type and rotation labels). Mean "
                    "± 95% CI over runs. In the fixed-body controls a newborn's body is a dropped individual's, "
                    "not a parent's.")

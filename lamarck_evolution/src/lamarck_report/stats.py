"""Numbers of the report: confidence intervals, the systems and their per-generation rows,
the Lamarckian-vs-Darwinian tests, the efficiency and learning-delta summaries, and each
system's part of summary.json."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Callable, Iterable, Optional, Sequence

import numpy as np
from scipy import stats

if TYPE_CHECKING:
    from .runs import GenerationRecord, Robot, Run

SYSTEM_ORDER = ("lamarckian", "darwinian", "fixed_body_lamarckian", "fixed_body_darwinian")
COLORS = {"lamarckian": "tab:orange", "darwinian": "tab:blue",
          "fixed_body_lamarckian": "tab:brown", "fixed_body_darwinian": "tab:gray"}
# Each system's fixed-body control: the same inheritance, on the initial bodies only.
CONTROL_OF = {"lamarckian": "fixed_body_lamarckian", "darwinian": "fixed_body_darwinian"}
EXTRA_COLORS = ("tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")
TEST_METHOD = ("two-sided Mann-Whitney U test (equivalently the Wilcoxon rank-sum test), "
               "scipy.stats.mannwhitneyu")
COMPARED = ("lamarckian", "darwinian")

CONFIDENCE = 0.95


def mean_ci(values: Iterable[float]) -> tuple[float, float, int]:
    """Mean and half width of its confidence interval (t * SE); half is NaN for n < 2."""
    values = np.asarray([v for v in values if np.isfinite(v)], dtype=float)
    if values.size == 0:
        return math.nan, math.nan, 0
    mean = float(values.mean())
    if values.size < 2:
        return mean, math.nan, 1
    se = values.std(ddof=1) / math.sqrt(values.size)
    half = float(stats.t.ppf(0.5 + CONFIDENCE / 2, values.size - 1) * se)
    return mean, half, int(values.size)


def mean_or_nan(values: Iterable[float]) -> float:
    values = [v for v in values if np.isfinite(v)]
    return float(np.mean(values)) if values else math.nan


# --------------------------------------------------------------------------------------------
# Numbers per run and across runs

def completed_newborns(run: Run) -> list[Robot]:
    """All robots born in a completed generation (an unfinished one is left out)."""
    return [r for g in run.generations for r in run.newborns(g.index)]


def generation_row(run: Run, generation: GenerationRecord) -> dict:
    """The per-generation numbers of one run that the figures average over runs."""
    population = [run.robots[i].fitness_after for i in generation.population if i in run.robots]
    newborns = run.newborns(generation.index)
    parents = []
    for robot in newborns:
        known = [run.robots[p].fitness_after for p in robot.parent_ids if p in run.robots]
        if known:
            parents.append(float(np.mean(known)))
    return {
        "pop_mean": mean_or_nan(population),
        "pop_max": max(population) if population else math.nan,
        "newborn_before": mean_or_nan([r.fitness_before for r in newborns]),
        "newborn_after": mean_or_nan([r.fitness_after for r in newborns]),
        "parents": mean_or_nan(parents),
        "delta": mean_or_nan([r.learning_delta for r in newborns]),
        "evaluations": generation.evaluations,
    }


@dataclass
class System:
    """All runs of one mode, and their per-generation rows."""
    name: str
    runs: list
    rows: list = field(default_factory=list)   # per run: {generation index: row}

    def __post_init__(self):
        self.rows = [{g.index: generation_row(run, g) for g in run.generations}
                     for run in self.runs]

    @property
    def color(self) -> str:
        return COLORS.get(self.name, "black")

    def series(self, key: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Generation indices, mean over runs, CI half width and run count of `key`."""
        indices = sorted({i for rows in self.rows for i in rows})
        columns = [mean_ci([rows[i][key] for rows in self.rows if i in rows]) for i in indices]
        mean, half, count = (np.array([c[k] for c in columns], dtype=float) for k in range(3))
        return np.array(indices, dtype=float), mean, half, count

    def final_values(self, pick: Callable[[Run, GenerationRecord], float]) -> list[float]:
        """pick(run, final generation) for each run that completed a generation."""
        return [pick(run, run.final) for run in self.runs if run.final]

    def newborns(self) -> list[Robot]:
        return [r for run in self.runs for r in completed_newborns(run)]


def population_fitness(run: Run, generation: GenerationRecord) -> list[float]:
    return [run.robots[i].fitness_after for i in generation.population if i in run.robots]


def final_best(run: Run, generation: GenerationRecord) -> float:
    fitness = population_fitness(run, generation)
    return max(fitness) if fitness else math.nan


def final_mean(run: Run, generation: GenerationRecord) -> float:
    return mean_or_nan(population_fitness(run, generation))


def evaluations_per_second(run: Run, generation: GenerationRecord) -> float:
    if generation.wall_seconds > 0:
        return generation.evaluations / generation.wall_seconds
    return math.nan


def group_systems(runs: Sequence[Run]) -> list[System]:
    by_mode = {}
    for run in runs:
        by_mode.setdefault(run.mode, []).append(run)
    order = [m for m in SYSTEM_ORDER if m in by_mode] + sorted(set(by_mode) - set(SYSTEM_ORDER))
    systems = [System(mode, by_mode[mode]) for mode in order]
    extra = iter(EXTRA_COLORS)
    for system in systems:
        if system.name not in COLORS:
            COLORS[system.name] = next(extra, "black")
    return systems


# --------------------------------------------------------------------------------------------
# Statistics

def compare(name: str, description: str, a_name: str, a_values: Iterable[float], b_name: str,
            b_values: Iterable[float]) -> Optional[dict]:
    """Mann-Whitney U of two samples; None if either is empty."""
    a = np.asarray([v for v in a_values if np.isfinite(v)], dtype=float)
    b = np.asarray([v for v in b_values if np.isfinite(v)], dtype=float)
    if a.size == 0 or b.size == 0:
        return None
    result = stats.mannwhitneyu(a, b, alternative="two-sided")
    return {"name": name, "description": description, "a": a_name, "b": b_name,
            "n_a": int(a.size), "n_b": int(b.size),
            "mean_a": float(a.mean()), "mean_b": float(b.mean()),
            "median_a": float(np.median(a)), "median_b": float(np.median(b)),
            "u": float(result.statistic), "p": float(result.pvalue)}


def run_tests(systems: list[System]) -> list[dict]:
    """The Lamarckian-vs-Darwinian tests, Bonferroni-corrected over the tests made."""
    named = {s.name: s for s in systems}
    if not all(n in named for n in COMPARED):
        return []
    a, b = (named[n] for n in COMPARED)
    tests = [
        compare("final_mean_fitness", "mean fitness of the final population, one value per run",
                a.name, a.final_values(final_mean), b.name, b.final_values(final_mean)),
        compare("newborn_fitness_before",
                "fitness before learning of every newborn (all generations, the initial one "
                "included, and all runs merged)",
                a.name, [r.fitness_before for r in a.newborns()],
                b.name, [r.fitness_before for r in b.newborns()]),
        compare("learning_delta",
                "learning delta (after - before) of every newborn (all generations, the "
                "initial one included, and all runs merged)",
                a.name, [r.learning_delta for r in a.newborns()],
                b.name, [r.learning_delta for r in b.newborns()]),
    ]
    tests = [t for t in tests if t is not None]
    for test in tests:
        test["p_bonferroni"] = min(1.0, test["p"] * len(tests))
        test["bonferroni_m"] = len(tests)
    return tests


def efficiency(systems: list[System]) -> Optional[dict]:
    """When the Lamarckian mean max fitness first reaches the Darwinian final one (the
    paper's 'savings' argument), and the evaluations spent by then."""
    named = {s.name: s for s in systems}
    if not all(n in named for n in COMPARED):
        return None
    lam, dar = (named[n] for n in COMPARED)
    lam_idx, lam_max, _, _ = lam.series("pop_max")
    dar_idx, dar_max, _, _ = dar.series("pop_max")
    dar_evals = dar.series("evaluations")[1]
    if dar_idx.size == 0 or lam_idx.size == 0:
        return None
    target = float(dar_max[-1])
    reached = np.nonzero(lam_max >= target)[0]
    result = {"darwinian_final_generation": int(dar_idx[-1]),
              "darwinian_final_mean_max_fitness": target,
              "darwinian_final_evaluations": float(dar_evals[-1]),
              "lamarckian_generation_reaching_it": None,
              "lamarckian_evaluations_by_then": None}
    if reached.size:
        first = int(reached[0])
        result["lamarckian_generation_reaching_it"] = int(lam_idx[first])
        result["lamarckian_evaluations_by_then"] = float(lam.series("evaluations")[1][first])
    return result


def learning_delta_summary(systems: list[System]) -> dict:
    """Mean learning delta per system and, for each system whose fixed-body control is
    present, how much higher its delta is than the control's (the paper's morphological
    intelligence, in percent of the control's)."""
    means = {s.name: mean_or_nan([r.learning_delta for r in s.newborns()]) for s in systems}
    result = {"mean_learning_delta": means, "percent_above_own_control": {}, "control_of": {}}
    for name, value in means.items():
        control = CONTROL_OF.get(name)
        fixed = means.get(control, math.nan) if control else math.nan
        if np.isfinite(fixed) and fixed != 0:
            result["percent_above_own_control"][name] = (value - fixed) / abs(fixed) * 100
            result["control_of"][name] = control
    return result


# --------------------------------------------------------------------------------------------
# Summary

def system_summary(system: System) -> dict:
    """The table row and the per-generation data of one system, for summary.json."""
    runs = system.runs
    best, mean = system.final_values(final_best), system.final_values(final_mean)
    evaluations = system.final_values(lambda r, g: g.evaluations)
    wall = system.final_values(lambda r, g: g.wall_seconds)
    rate = system.final_values(evaluations_per_second)
    newborns = system.newborns()
    summary = {
        "runs": len(runs),
        "bags": [r.bag for r in runs],
        "seeds": [r.seed for r in runs],
        "generations_per_run": [len(r.generations) for r in runs],
        "individuals_per_run": [len(r.robots) for r in runs],
        "individuals_total": sum(len(r.robots) for r in runs),
        "duplicates_dropped": sum(r.duplicates for r in runs),
        "final_best_fitness_per_run": best,
        "final_mean_fitness_per_run": mean,
        "evaluations_per_run": evaluations,
        "wall_seconds_per_run": wall,
        "evaluations_per_second_per_run": rate,
        "newborns": len(newborns),
        "newborns_not_learned": sum(1 for r in newborns if not r.was_learned),
        "mean_fitness_before": mean_or_nan([r.fitness_before for r in newborns]),
        "mean_learning_delta": mean_or_nan([r.learning_delta for r in newborns]),
    }
    for key, values in (("final_best_fitness", best), ("final_mean_fitness", mean),
                        ("evaluations", evaluations), ("wall_seconds", wall),
                        ("evaluations_per_second", rate)):
        summary[key], summary[key + "_ci"], _ = mean_ci(values)
    summary["per_generation"] = per_generation(system)
    return summary


def per_generation(system: System) -> dict:
    result = {}
    for key, name in (("pop_mean", "population_mean_fitness"),
                      ("pop_max", "population_max_fitness"),
                      ("newborn_before", "newborn_fitness_before"),
                      ("newborn_after", "newborn_fitness_after"),
                      ("parents", "parents_fitness"), ("delta", "learning_delta")):
        x, mean, half, count = system.series(key)
        result["generation"] = [int(i) for i in x]
        result[name] = {"mean": mean.tolist(), "ci": half.tolist(),
                        "runs": [int(c) for c in count]}
    return result


# --------------------------------------------------------------------------------------------
# Effect sizes, bootstrap intervals, equivalence and power (used by the findings)
#
# The unit of replication is the run: every function below takes one value per run and
# system. Effect sizes are standardised mean differences (Cohen's d with the pooled standard
# deviation); their intervals use the normal approximation of Hedges and Olkin, and intervals
# of raw differences come from a percentile bootstrap over runs with a seeded generator, so a
# report of the same bags always prints the same numbers.

ALPHA = 0.05
POWER = 0.8
BOOTSTRAP_REPLICATES = 2000
BOOTSTRAP_SEED = 20230922      # any fixed value: the intervals must not change between reports
# The smallest standardised difference taken to matter: an equivalence test shows that two
# systems differ by less than this (|d| < 0.5, Cohen's "medium" effect).
EQUIVALENCE_BOUND = 0.5


def finite(values: Iterable[Optional[float]]) -> np.ndarray:
    return np.asarray([v for v in values if v is not None and np.isfinite(v)], dtype=float)


def pooled_sd(*groups: Iterable[float]) -> float:
    """The pooled standard deviation of groups of at least 2 values each; NaN otherwise."""
    groups = [finite(g) for g in groups]
    if any(g.size < 2 for g in groups):
        return math.nan
    ss = sum(float(((g - g.mean()) ** 2).sum()) for g in groups)
    return math.sqrt(ss / (sum(g.size for g in groups) - len(groups)))


def standardised(difference: float, sd: float) -> float:
    """difference / sd; 0 for no difference without spread, NaN when sd is unknown, and
    +-inf for a difference without any spread (every run gave the same value)."""
    if not np.isfinite(sd) or not np.isfinite(difference):
        return math.nan
    if sd == 0:
        return 0.0 if difference == 0 else math.copysign(math.inf, difference)
    return difference / sd


def cohens_d(a: Iterable[float], b: Iterable[float]) -> float:
    """Cohen's d of mean(a) - mean(b) with the pooled standard deviation."""
    a, b = finite(a), finite(b)
    if a.size == 0 or b.size == 0:
        return math.nan
    return standardised(float(a.mean() - b.mean()), pooled_sd(a, b))


def d_interval(d: float, sizes: Sequence[int]) -> list[float]:
    """95% interval of a standardised difference of the means of groups of these sizes (a
    contrast with coefficients +-1): Hedges and Olkin's normal approximation, var(d) = sum of
    1/n + d^2 / (2 sum n)."""
    if not np.isfinite(d) or any(n < 2 for n in sizes):
        return [math.nan, math.nan]
    half = stats.norm.ppf(0.5 + CONFIDENCE / 2) * math.sqrt(
        sum(1.0 / n for n in sizes) + d * d / (2.0 * sum(sizes)))
    return [d - half, d + half]


def welch(a: Iterable[float], b: Iterable[float]) -> tuple[float, float]:
    """Two-sided Welch's t-test of two groups of runs: (p, degrees of freedom); p is NaN with
    fewer than 2 runs in a group. Groups without spread give p 1 (equal) or 0 (different)."""
    a, b = finite(a), finite(b)
    if a.size < 2 or b.size < 2:
        return math.nan, math.nan
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    if va + vb == 0:
        return (1.0 if a.mean() == b.mean() else 0.0), math.nan
    t = (a.mean() - b.mean()) / math.sqrt(va + vb)
    df = (va + vb) ** 2 / (va ** 2 / (a.size - 1) + vb ** 2 / (b.size - 1))
    return float(2 * stats.t.sf(abs(t), df)), float(df)


def one_sample(a: Iterable[float]) -> tuple[float, float]:
    """Two-sided one-sample t-test of mean(a) = 0, and Cohen's d = mean / sd."""
    a = finite(a)
    if a.size < 2:
        return math.nan, math.nan
    sd = float(a.std(ddof=1))
    d = standardised(float(a.mean()), sd)
    if sd == 0:
        return (1.0 if a.mean() == 0 else 0.0), d
    return float(stats.ttest_1samp(a, 0.0).pvalue), d


def welch_equivalence(a: Iterable[float], b: Iterable[float], bound: float = EQUIVALENCE_BOUND) -> float:
    """Two one-sided Welch tests (TOST) that |mean(a) - mean(b)| < bound x the pooled sd: p of
    the equivalence (small p: the groups differ by less than the bound); NaN with < 2 runs."""
    a, b = finite(a), finite(b)
    sd = pooled_sd(a, b)
    if not np.isfinite(sd):
        return math.nan
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    difference, margin = float(a.mean() - b.mean()), bound * sd
    if va + vb == 0:
        # Every run of both systems gave the same value: they are the same, or they differ.
        return 0.0 if difference == 0 else 1.0
    se = math.sqrt(va + vb)
    df = (va + vb) ** 2 / (va ** 2 / (a.size - 1) + vb ** 2 / (b.size - 1))
    above_lower = stats.t.sf((difference + margin) / se, df)
    below_upper = stats.t.cdf((difference - margin) / se, df)
    return float(max(above_lower, below_upper))


def bootstrap(groups: Sequence[Sequence[float]], statistic: Callable[..., float],
              replicates: int = BOOTSTRAP_REPLICATES, seed: int = BOOTSTRAP_SEED) -> np.ndarray:
    """statistic(*resampled groups) over `replicates` resamplings of each group's runs with
    replacement (each group on its own, keeping its size). A group is an array of one value
    per run, or a list of per-run records."""
    rng = np.random.default_rng(seed)
    values = np.empty(replicates)
    for k in range(replicates):
        values[k] = statistic(*(pick(g, rng.integers(0, len(g), len(g))) for g in groups))
    return values


def pick(group: Sequence[float] | np.ndarray, indices: np.ndarray) -> Sequence[float] | np.ndarray:
    """The members of a group (an array, or a list of per-run records) at these indices."""
    if isinstance(group, np.ndarray):
        return group[indices]
    return [group[i] for i in indices]


def percentile_interval(values: Iterable[float], confidence: float = CONFIDENCE) -> list[float]:
    """The percentile interval of bootstrap values (NaN replicates left out)."""
    values = np.asarray(values, dtype=float)
    values = values[~np.isnan(values)]
    if values.size == 0:
        return [math.nan, math.nan]
    tail = (1 - confidence) / 2 * 100
    return [float(np.percentile(values, tail)), float(np.percentile(values, 100 - tail))]


def bonferroni(p: float, m: int) -> float:
    return min(1.0, p * m) if np.isfinite(p) else math.nan


def t_test_power(d: float, n: int, groups: int, alpha: float) -> float:
    """Power of the two-sided t-test at `alpha` for a true standardised effect d with n runs in
    each of `groups` groups (1: one-sample; 2: two groups; 4: a contrast of four means with
    coefficients +-1): the noncentral t with noncentrality d sqrt(n / groups) and
    groups (n - 1) degrees of freedom."""
    df = groups * (n - 1)
    noncentrality = abs(d) * math.sqrt(n / groups)
    critical = stats.t.ppf(1 - alpha / 2, df)
    with np.errstate(all="ignore"):    # far tails with 1 or 2 degrees of freedom
        power = stats.nct.sf(critical, df, noncentrality) + stats.nct.cdf(-critical, df, noncentrality)
    return float(power) if np.isfinite(power) else 0.0


def seeds_to_detect(d: float, m: int, groups: int = 2, alpha: float = ALPHA, power: float = POWER) -> Optional[int]:
    """Runs per system that a two-sided t-test at alpha / m needs to detect a true standardised
    effect d with the given power. The normal approximation n = k (z(1 - alpha / 2m) +
    z(power))^2 / d^2 (k = groups) is where the search starts; it then steps up until the
    t-test's own power (t_test_power) is reached, since with a handful of runs the normal
    approximation promises far too much. None when d is 0 or unknown."""
    if not np.isfinite(d) and not np.isinf(d) or d == 0:
        return None
    if np.isinf(d):
        return 2
    alpha = alpha / m
    z = stats.norm.ppf(1 - alpha / 2) + stats.norm.ppf(power)
    n = max(2, math.ceil(groups * z * z / (d * d)))
    if n > 10000:        # the t-test is the normal test by then
        return n
    while t_test_power(d, n, groups, alpha) < power:
        n += 1
    return n


def seeds_for_equivalence(d: float, m: int, groups: int = 2, bound: float = EQUIVALENCE_BOUND,
                          alpha: float = ALPHA, power: float = POWER) -> Optional[int]:
    """Runs per system with which the equivalence test at alpha / m shows |d| < bound when the
    true effect is d (normal approximation, n = k (z(1 - alpha / m) + z(power))^2 /
    (bound - |d|)^2); None when |d| is not below the bound (no number of runs shows it)."""
    if not np.isfinite(d) or abs(d) >= bound:
        return None
    z = stats.norm.ppf(1 - alpha / m) + stats.norm.ppf(power)
    return max(2, math.ceil(groups * z * z / (bound - abs(d)) ** 2))

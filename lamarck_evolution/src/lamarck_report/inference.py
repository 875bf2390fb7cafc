"""The tests, intervals and effect sizes of the findings, on one value per run (pure functions, no
ROS): the one-sample t-test, Welch's test, the test paired by seed (t and Wilcoxon signed-rank),
the equivalence tests (TOST), Holm's correction, the t intervals of a mean and of a difference,
Hedges' g with its interval from the noncentral t, and the seeded BCa bootstrap for statistics
that have no t interval.

Every test returns a dict with `reason` set when the runs cannot resolve anything: one run (no
spread can be estimated) or no spread between runs (every run gave the same value: a t-test would
call any difference certain, p = 0, which it is not)."""

from __future__ import annotations

import math
import warnings
from typing import Callable, Iterable, Optional, Sequence

import numpy as np
from scipy import optimize, special, stats
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.weightstats import ttost_ind, ttost_paired

CONFIDENCE = 0.95
ALPHA = 0.05
# The smallest standardised difference taken to matter: an equivalence test shows that two
# systems differ by less than this many pooled standard deviations (Cohen's "medium" effect).
EQUIVALENCE_BOUND = 0.5
BOOTSTRAP_REPLICATES = 2000
BOOTSTRAP_SEED = 20230922      # any fixed value: the intervals must not change between reports
# Below this many runs per system a bootstrap interval is not given: in a simulation of normal
# runs (test_findings.Coverage) the BCa interval of a difference of means covered 91% at 8 runs,
# 93% at 10 to 30 runs, never the nominal 95%, and the percentile interval less. Means and
# differences get t intervals at every size instead; BCA_COVERAGE is what the report states.
BCA_MIN_RUNS = 20
BCA_COVERAGE = 0.93

ONE_RUN = "one run per system gives no interval and no test"
NO_SPREAD = "no spread between runs"
SINGULAR = "singular covariance"
NO_PAIRS = "fewer than 2 seeds run by both systems"

NAN_PAIR = [math.nan, math.nan]
# A spread this small against the values' own size is rounding, not spread: means of one trait at
# its module cap summed in different orders differ in the 16th digit, and a t-test of them would
# call that difference certain.
SPREAD_TOLERANCE = 1e-9


def no_spread(sd: float, *groups: np.ndarray) -> bool:
    scale = max([1.0] + [float(np.abs(g).max()) for g in groups if g.size])
    return not sd > SPREAD_TOLERANCE * scale


def finite(values: Iterable[Optional[float]]) -> np.ndarray:
    return np.asarray([v for v in values if v is not None and np.isfinite(v)], dtype=float)


# Below this many degrees of freedom no unbiased standardised effect exists (J(1) = 0: with one
# degree of freedom the mean of d is infinite), so g is not given.
MIN_EFFECT_DF = 2


def hedges_j(df: float) -> float:
    """Hedges' small-sample correction of a standardised difference with df degrees of freedom,
    exactly J = Gamma(df / 2) / (sqrt(df / 2) Gamma((df - 1) / 2)) (Hedges 1981; Hedges and Olkin
    1985, table 2), about 1 - 3 / (4 df - 1). No library has it. NaN below MIN_EFFECT_DF."""
    if not df >= MIN_EFFECT_DF:
        return math.nan
    return math.exp(special.gammaln(df / 2) - special.gammaln((df - 1) / 2)) / math.sqrt(df / 2)


def pooled_sd(*groups: np.ndarray) -> float:
    """The pooled standard deviation of groups of at least 2 values each; NaN otherwise."""
    if any(g.size < 2 for g in groups):
        return math.nan
    ss = sum(float(((g - g.mean()) ** 2).sum()) for g in groups)
    return math.sqrt(ss / (sum(g.size for g in groups) - len(groups)))


def noncentrality_interval(t: float, df: float, confidence: float = CONFIDENCE) -> list[float]:
    """The interval of the noncentrality of a noncentral t with df degrees of freedom that gave
    the statistic t: the ncp at which t is the upper, and the lower, (1 - confidence) / 2 tail
    (inverting scipy.stats.nct, Steiger and Fouladi 1997)."""
    if not (np.isfinite(t) and np.isfinite(df) and df > 0):
        return NAN_PAIR
    tail = (1 - confidence) / 2
    reach = 10.0 + 2.0 * abs(t)

    def root(target: float) -> float:
        def f(ncp: float) -> float:
            return stats.nct.cdf(t, df, ncp) - target
        low, high = t - reach, t + reach
        while f(low) < 0:
            low -= reach
        while f(high) > 0:
            high += reach
        return float(optimize.brentq(f, low, high))

    with np.errstate(all="ignore"):    # scipy's nct warns in far tails the search passes through
        return [root(1 - tail), root(tail)]


def g_interval(t: float, df: float, scale: float) -> list[float]:
    """The exact interval of the true standardised effect whose t statistic is t: ncp x scale
    (scale sqrt(1/na + 1/nb) for two groups, 1 / sqrt(n) for one) at the ends of the noncentrality
    interval; not shrunk by J (the interval is of the effect, J only unbiases the point)."""
    if not df >= MIN_EFFECT_DF:
        return NAN_PAIR
    return [v * scale for v in noncentrality_interval(t, df)]


def t_interval(estimate: float, se: float, df: float) -> list[float]:
    if not (np.isfinite(se) and np.isfinite(df) and se > 0):
        return NAN_PAIR
    return [float(v) for v in stats.t.interval(CONFIDENCE, df, loc=estimate, scale=se)]


def empty(reason: str, **fields) -> dict:
    result = {"p": math.nan, "g": math.nan, "g_ci": NAN_PAIR, "ci": NAN_PAIR, "reason": reason}
    result.update(fields)
    return result


def one_sample(a: Iterable[float]) -> dict:
    """Two-sided one-sample t-test of mean = 0: the mean with its t interval, Hedges' g
    (mean / sd, times J(n - 1)) with its noncentral-t interval, and the Wilcoxon signed-rank
    test's p beside it."""
    a = finite(a)
    n = int(a.size)
    mean = float(a.mean()) if n else math.nan
    if n < 2:
        return empty(ONE_RUN, n=n, mean=mean, df=math.nan)
    sd = float(a.std(ddof=1))
    if no_spread(sd, a):
        return empty(NO_SPREAD, n=n, mean=mean, df=n - 1)
    test = stats.ttest_1samp(a, 0.0)
    df, se = n - 1, sd / math.sqrt(n)
    signed_rank = float(stats.wilcoxon(a).pvalue) if np.any(a != 0) else math.nan
    return {"n": n, "mean": mean, "df": df, "p": float(test.pvalue), "t": float(test.statistic),
            "ci": t_interval(mean, se, df), "g": mean / sd * hedges_j(df),
            "g_ci": g_interval(float(test.statistic), df, 1 / math.sqrt(n)), "p_wilcoxon": signed_rank,
            "reason": ""}


def welch(a: Iterable[float], b: Iterable[float]) -> dict:
    """Welch's two-sided t-test of two systems' runs: the difference of the means with Welch's t
    interval, Hedges' g (pooled sd, J(na + nb - 2)) with the noncentral-t interval of the pooled
    t statistic."""
    a, b = finite(a), finite(b)
    difference = float(a.mean() - b.mean()) if a.size and b.size else math.nan
    fields = {"n_a": int(a.size), "n_b": int(b.size), "difference": difference}
    if a.size < 2 or b.size < 2:
        return empty(ONE_RUN, df=math.nan, **fields)
    va, vb = a.var(ddof=1) / a.size, b.var(ddof=1) / b.size
    if no_spread(math.sqrt(a.var(ddof=1) + b.var(ddof=1)), a, b):
        return empty(NO_SPREAD, df=math.nan, **fields)
    with warnings.catch_warnings():
        # One system's runs may all agree (every run reached the target in generation 1): scipy
        # warns of precision loss for that constant group, whose variance 0 is exact.
        warnings.simplefilter("ignore", RuntimeWarning)
        test = stats.ttest_ind(a, b, equal_var=False)
    df = (va + vb) ** 2 / (va ** 2 / (a.size - 1) + vb ** 2 / (b.size - 1))
    sd, scale = pooled_sd(a, b), math.sqrt(1 / a.size + 1 / b.size)
    pooled_df = a.size + b.size - 2
    return {**fields, "df": float(df), "p": float(test.pvalue), "ci": t_interval(difference, math.sqrt(va + vb), df),
            "g": difference / sd * hedges_j(pooled_df),
            "g_ci": g_interval(difference / (sd * scale), pooled_df, scale), "reason": ""}


def by_seed(a: dict, b: dict) -> tuple[np.ndarray, np.ndarray, list]:
    """The values of the seeds both systems have (a, b: seed -> value; non-finite left out)."""
    seeds = sorted(s for s in a if s in b and np.isfinite(a[s]) and np.isfinite(b[s]))
    return (np.array([a[s] for s in seeds], dtype=float), np.array([b[s] for s in seeds], dtype=float), seeds)


def paired(a: dict, b: dict) -> dict:
    """a - b seed by seed (a, b: seed -> value): the paired t-test with the Wilcoxon signed-rank
    test beside it, the mean difference with its t interval, and Hedges' g_z (mean difference /
    its sd, times J(n - 1)) with its noncentral-t interval. Seeds only one system has are
    counted (`unpaired_a`, `unpaired_b`), not tested."""
    x, y, seeds = by_seed(a, b)
    fields = {"pairs": len(seeds), "seeds": seeds,
              "unpaired_a": sum(1 for s in a if s not in seeds and np.isfinite(a[s])),
              "unpaired_b": sum(1 for s in b if s not in seeds and np.isfinite(b[s])),
              "p_wilcoxon": math.nan}
    if len(seeds) < 2:
        return empty(NO_PAIRS, difference=float((x - y).mean()) if seeds else math.nan, **fields)
    if no_spread(float((x - y).std(ddof=1)), x, y):    # the differences' spread against the values' size
        return empty(NO_SPREAD, difference=float((x - y).mean()), df=len(seeds) - 1, **fields)
    test = one_sample(x - y)
    # The equivalence margin (bound x the pooled sd of the values) in units of the differences'
    # sd, the unit of g_z: what the equivalence's power calculation needs.
    bound_z = margin(x, y, EQUIVALENCE_BOUND) / float((x - y).std(ddof=1))
    result = {**fields, **test, "difference": test["mean"], "equivalence_bound_z": bound_z}
    if not test["reason"]:
        # The signed-rank test's exact p (scipy picks it at these sizes); with zero differences
        # scipy drops them and warns that it falls back to the normal approximation, which it says.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            result["p_wilcoxon"] = float(stats.wilcoxon(x - y).pvalue) if np.any(x != y) else math.nan
    return result


def margin(a: np.ndarray, b: np.ndarray, bound: float) -> float:
    """The equivalence margin in the values' own unit: bound x the pooled sd of the two systems."""
    return bound * pooled_sd(a, b)


def equivalence_independent(a: Iterable[float], b: Iterable[float], bound: float = EQUIVALENCE_BOUND) -> float:
    """TOST with Welch's tests that |mean(a) - mean(b)| < bound x pooled sd (statsmodels
    ttost_ind): small p shows equivalence. NaN with < 2 runs or no spread (no spread is no
    evidence that the systems are the same: a module cap gives it too)."""
    a, b = finite(a), finite(b)
    width = margin(a, b, bound)
    if not np.isfinite(width) or no_spread(width / bound, a, b):
        return math.nan
    return float(ttost_ind(a, b, -width, width, usevar="unequal")[0])


def equivalence_paired(a: dict, b: dict, bound: float = EQUIVALENCE_BOUND) -> float:
    """TOST of the seed-by-seed differences (statsmodels ttost_paired) against the margin bound x
    the pooled sd of the paired values; NaN when it cannot be made."""
    x, y, seeds = by_seed(a, b)
    width = margin(x, y, bound)
    if len(seeds) < 2 or not np.isfinite(width) or no_spread(width / bound, x, y) or no_spread(np.std(x - y), x, y):
        return math.nan
    return float(ttost_paired(x, y, -width, width)[0])


def holm(p_values: Sequence[float], alpha: float = ALPHA) -> list[float]:
    """Holm-adjusted p of the finite values (statsmodels multipletests); NaN stays NaN."""
    ps = np.asarray(p_values, dtype=float)
    keep = np.isfinite(ps)
    adjusted = np.full(ps.shape, math.nan)
    if keep.any():
        adjusted[keep] = multipletests(ps[keep], alpha=alpha, method="holm")[1]
    return adjusted.tolist()


def on_indices(groups: Sequence[Sequence], statistic: Callable[..., float]) -> Callable[..., float]:
    """statistic of the groups' members at resampled indices (scipy resamples the indices, so a
    group may be a list of per-run records)."""
    def value(*picked):
        return statistic(*(g[p.astype(int)] if isinstance(g, np.ndarray) else [g[int(i)] for i in p]
                           for g, p in zip(groups, picked)))
    return value


def scipy_bootstrap(groups: Sequence[Sequence], statistic: Callable[..., float], method: str):
    """scipy.stats.bootstrap of statistic(*groups), each group's runs resampled on its own, seeded."""
    indices = [np.arange(len(g)) for g in groups]
    with np.errstate(all="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)   # NaN replicates are counted by the caller
        return stats.bootstrap(indices, on_indices(groups, statistic), vectorized=False, paired=False,
                               method=method, n_resamples=BOOTSTRAP_REPLICATES, confidence_level=CONFIDENCE,
                               random_state=np.random.default_rng(BOOTSTRAP_SEED))


def bca_interval(groups: Sequence[Sequence], statistic: Callable[..., float]) -> list[float]:
    """The seeded BCa bootstrap interval of statistic(*groups); NaN with fewer than BCA_MIN_RUNS
    runs in a group (its coverage is not known there) or when the statistic is degenerate."""
    if any(len(g) < BCA_MIN_RUNS for g in groups):
        return NAN_PAIR
    try:
        low, high = scipy_bootstrap(groups, statistic, "BCa").confidence_interval
    except ValueError:
        return NAN_PAIR
    return [float(low), float(high)] if np.isfinite(low) and np.isfinite(high) else NAN_PAIR


def resample(groups: Sequence[Sequence], statistic: Callable[..., float]) -> np.ndarray:
    """statistic(*resampled groups) over the seeded resamplings of each group's runs with
    replacement (scipy's bootstrap distribution); NaN where the statistic is degenerate."""
    return np.asarray(scipy_bootstrap(groups, statistic, "percentile").bootstrap_distribution, dtype=float)

"""Runs per system a study would need to resolve a finding, from the observed (small-sample
corrected) effect: statsmodels' t-test power (TTestPower for one sample or seed-paired
differences, TTestIndPower for two systems), the noncentral F of Hotelling's T^2 for the PCA,
and the normal approximation of the equivalence test. Pure functions, no ROS."""

from __future__ import annotations

import math
from typing import Callable, Optional

import numpy as np
from scipy import stats
from statsmodels.stats.power import TTestIndPower, TTestPower

from .inference import ALPHA, EQUIVALENCE_BOUND

POWER = 0.8
# Past this many runs per system a study is not worth proposing: the row says "no effect seen
# worth a study" instead of a figure such as 408,830 runs.
MAX_RUNS = 1000
MIN_RUNS = 2

ONE_SAMPLE, PAIRED, TWO_SAMPLE, CONTRAST = "one-sample", "paired", "two-sample", "contrast"
HOTELLING, HOTELLING_PAIRED = "hotelling", "hotelling-paired"


def smallest(power_at: Callable[[int], float], power: float) -> Optional[int]:
    """The smallest n in [MIN_RUNS, MAX_RUNS] with power_at(n) >= power (power grows with n);
    None when not even MAX_RUNS reaches it."""
    if power_at(MAX_RUNS) < power:
        return None
    low, high = MIN_RUNS, MAX_RUNS
    if power_at(low) >= power:
        return low
    while high - low > 1:
        middle = (low + high) // 2
        if power_at(middle) >= power:
            high = middle
        else:
            low = middle
    return high


def t_power(g: float, n: int, kind: str, alpha: float) -> float:
    """Power of the two-sided t-test at alpha against a true standardised effect g with n runs
    per system (n seeds for a paired test; 4 systems of n runs for the contrast of four means,
    noncentrality g sqrt(n / 4) on 4 (n - 1) degrees of freedom)."""
    with np.errstate(all="ignore"):
        if kind == TWO_SAMPLE:
            value = TTestIndPower().power(abs(g), n, alpha)
        elif kind == CONTRAST:
            value = TTestPower().power(abs(g) / 2, n, alpha, df=4 * (n - 1))
        else:
            value = TTestPower().power(abs(g), n, alpha)
    return float(value) if np.isfinite(value) else 0.0


def runs_to_detect(g: float, kind: str, alpha: float = ALPHA, power: float = POWER) -> Optional[int]:
    """Runs per system with which the t-test at alpha has the power against a true effect g;
    None for no effect, an unknown one, or one needing more than MAX_RUNS."""
    if not np.isfinite(g) and not np.isinf(g) or g == 0:
        return None
    if np.isinf(g):
        return MIN_RUNS
    return smallest(lambda n: t_power(g, n, kind, alpha), power)


def runs_for_equivalence(g: float, kind: str, alpha: float = ALPHA, power: float = POWER,
                         bound: float = EQUIVALENCE_BOUND) -> Optional[int]:
    """Runs per system with which the equivalence test at alpha shows |effect| < bound when the
    true effect is g: n = k (z(1 - alpha) + z(1 - beta / 2))^2 / (bound - |g|)^2 (k = 2 for two
    systems, 1 for one sample or pairs; Chow, Shao and Wang 2008, sec. 3.2). None when |g| is
    not below the bound or n > MAX_RUNS."""
    if not np.isfinite(g) or not np.isfinite(bound) or abs(g) >= bound:
        return None
    k = 2 if kind == TWO_SAMPLE else 1
    z = stats.norm.ppf(1 - alpha) + stats.norm.ppf(1 - (1 - power) / 2)
    n = max(MIN_RUNS, math.ceil(k * z * z / (bound - abs(g)) ** 2))
    return n if n <= MAX_RUNS else None


def unbiased_mahalanobis2(d2: float, na: int, nb: int, dims: int) -> float:
    """The sample D^2 of two groups' means is biased upwards; E[D^2] = (N - 2) / (N - p - 3) x
    (D^2 + p (1/na + 1/nb)) (Lachenbruch 1968), so this is the unbiased value (0 at least)."""
    total = na + nb
    if total - dims - 3 <= 0 or not np.isfinite(d2):
        return math.nan
    return max(0.0, d2 * (total - dims - 3) / (total - 2) - dims * (1 / na + 1 / nb))


def unbiased_mahalanobis2_paired(d2: float, n: int, dims: int) -> float:
    """The same for one sample (seed-paired differences): T^2 = n D^2 and E[T^2] = (n - 1) /
    (n - p - 2) x (p + n D^2) (the mean of the noncentral F), so this is unbiased (0 at least)."""
    if n - dims - 2 <= 0 or not np.isfinite(d2):
        return math.nan
    return max(0.0, d2 * (n - dims - 2) / (n - 1) - dims / n)


def hotelling_power(d2: float, n: int, dims: int, alpha: float, paired: bool = False) -> float:
    """Power of Hotelling's T^2 at alpha, n runs per system, true Mahalanobis D^2: two samples,
    the noncentral F(dims, 2n - dims - 1) with noncentrality n / 2 x D^2; paired (one sample of n
    differences), F(dims, n - dims) with noncentrality n D^2."""
    df2, noncentrality = (n - dims, n * d2) if paired else (2 * n - dims - 1, n / 2 * d2)
    if df2 < 1:
        return 0.0
    critical = stats.f.ppf(1 - alpha, dims, df2)
    return float(stats.ncf.sf(critical, dims, df2, noncentrality))


def runs_for_hotelling(d2: float, dims: int, alpha: float = ALPHA, power: float = POWER,
                       paired: bool = False) -> Optional[int]:
    if not np.isfinite(d2) or d2 <= 0:
        return None
    return smallest(lambda n: hotelling_power(d2, n, dims, alpha, paired), power)

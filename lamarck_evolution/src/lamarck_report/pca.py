"""Finding (viii): the PCA of the eight traits of the final populations, each run reduced to the
centroid of its last population on PC1 and PC2. Lamarckian against Darwinian seed by seed:
Hotelling's one-sample T^2 of the per-seed centroid differences (statsmodels test_mvmean), with
the two-sample T^2 of the runs (test_mvmean_2indep) as the independent view. The effect is the
Mahalanobis distance D of the two systems' centroids (pooled covariance), its equivalence the
bootstrap share of D >= the bound. A singular covariance is said, never inverted by a
pseudo-inverse (which calls perfectly separated groups D = 0)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
from statsmodels.stats.multivariate import test_mvmean, test_mvmean_2indep

from . import inference as inf
from . import power
from .findings_text import fmt
from .morphology import population_traits
from .verdicts import NOT_TESTED, SAME

if TYPE_CHECKING:
    from .stats import System

LAM, DAR = "lamarckian", "darwinian"
DIMS = 2            # PC1 and PC2
HOTELLING = ("Hotelling's T^2 of the runs' centroids on PC1 and PC2, paired by seed (the two-sample T^2 as the "
             "independent view)")


def full_rank(covariance: np.ndarray) -> bool:
    return np.linalg.matrix_rank(np.atleast_2d(covariance)) == np.atleast_2d(covariance).shape[0]


def hotelling(a: np.ndarray, b: np.ndarray) -> dict:
    """Hotelling's two-sample T^2 of the rows of a and b: p, the Mahalanobis distance D of the
    means with the pooled covariance and D^2; `singular` when the pooled covariance cannot be
    inverted."""
    na, nb, dims = len(a), len(b), a.shape[1]
    result = {"p": math.nan, "distance": math.nan, "d2": math.nan, "singular": False}
    if na < 2 or nb < 2:
        return result
    difference = a.mean(axis=0) - b.mean(axis=0)
    pooled = ((na - 1) * np.cov(a, rowvar=False) + (nb - 1) * np.cov(b, rowvar=False)) / (na + nb - 2)
    if not full_rank(pooled):
        result["singular"] = True
        return result
    d2 = float(difference @ np.linalg.solve(np.atleast_2d(pooled), difference))
    result.update(d2=d2, distance=math.sqrt(max(0.0, d2)))
    if na + nb - dims - 1 >= 1:
        result["p"] = float(test_mvmean_2indep(a, b).pvalue)
    return result


def hotelling_paired(differences: np.ndarray) -> dict:
    """Hotelling's one-sample T^2 that the per-seed differences have mean 0: p and D_z^2 (the
    mean difference's Mahalanobis length with the differences' covariance)."""
    n, dims = differences.shape
    result = {"p": math.nan, "d2": math.nan, "singular": False}
    if n - dims < 1:
        return result
    covariance = np.cov(differences, rowvar=False)
    if not full_rank(covariance):
        result["singular"] = True
        return result
    mean = differences.mean(axis=0)
    result.update(p=float(test_mvmean(differences).pvalue),
                  d2=float(mean @ np.linalg.solve(np.atleast_2d(covariance), mean)))
    return result


def centroids_by_seed(systems: dict[str, System]) -> dict:
    """Per system (seed, traits of the final population) of each run with traits recorded."""
    per_run = {n: [(run.seed, population_traits(run, run.final)) for run in systems[n].runs if run.final]
               for n in (LAM, DAR)}
    return {n: [(seed, t) for seed, t in runs if t.size] for n, runs in per_run.items()}


def pca_row(systems: dict[str, System]) -> dict:
    from .findings import missing, row   # the row builders; findings imports this module
    key, finding = "pca", "viii"
    title = "PCA of the traits of the final populations"
    paper = "the principal components of the eight traits do not separate the two systems"
    if LAM not in systems or DAR not in systems:
        return missing(key, finding, title, paper, SAME, HOTELLING, (LAM, DAR), systems)
    per_run = centroids_by_seed(systems)
    if min(len(v) for v in per_run.values()) == 0:
        return row(key, finding, title, paper, SAME, HOTELLING, verdict=NOT_TESTED,
                   note="no traits recorded in one system's final populations")
    data = np.vstack([t for runs in per_run.values() for _, t in runs])
    spread = data.std(axis=0)
    keep = spread > 0
    if keep.sum() < DIMS:
        return row(key, finding, title, paper, SAME, HOTELLING, verdict=NOT_TESTED, note="fewer than two traits vary")
    centre = data[:, keep].mean(axis=0)
    _, singular, axes = np.linalg.svd((data[:, keep] - centre) / spread[keep], full_matrices=False)
    explained = singular ** 2 / np.sum(singular ** 2)

    def centroid(t):
        return (((t[:, keep] - centre) / spread[keep]) @ axes[:DIMS].T).mean(axis=0)

    by_seed = {n: {} for n in per_run}
    for n, runs in per_run.items():
        counts = {}
        for seed, _ in runs:
            counts[seed] = counts.get(seed, 0) + 1
        by_seed[n] = {seed: centroid(t) for seed, t in runs if counts[seed] == 1}
    a, b = (np.array([centroid(t) for _, t in per_run[n]]) for n in (LAM, DAR))
    shared = sorted(set(by_seed[LAM]) & set(by_seed[DAR]))
    independent = hotelling(a, b)
    result = row(key, finding, title, paper, SAME, HOTELLING, power_kind=power.HOTELLING, dims=DIMS,
                 values={LAM: {"centroid": a.mean(axis=0).tolist(), "runs": len(a)},
                         DAR: {"centroid": b.mean(axis=0).tolist(), "runs": len(b)}},
                 runs={LAM: len(a), DAR: len(b)}, effect=independent["distance"], effect_name="Mahalanobis D",
                 p_independent=independent["p"], explained=explained[:DIMS].tolist(),
                 d2_unbiased=power.unbiased_mahalanobis2(independent["d2"], len(a), len(b), DIMS),
                 statistic=(f"distance of the run centroids on PC1-PC2 ({explained[0] * 100:.0f}% + "
                            f"{explained[1] * 100:.0f}% of the variance): D = {fmt(independent['distance'])}"),
                 note=f"D is biased upwards with few runs; the equivalence is the bootstrap share of D >= "
                      f"{inf.EQUIVALENCE_BOUND}, a resample with a singular covariance counted as not equivalent")
    paired = hotelling_paired(np.array([by_seed[LAM][s] - by_seed[DAR][s] for s in shared]).reshape(-1, DIMS))
    if np.isfinite(paired["p"]) or paired["singular"]:
        result.update(p=paired["p"], pairs=len(shared), power_kind=power.HOTELLING_PAIRED,
                      unpaired={LAM: len(a) - len(shared), DAR: len(b) - len(shared)}, effect_paired_d2=paired["d2"],
                      d2_unbiased=power.unbiased_mahalanobis2_paired(paired["d2"], len(shared), DIMS))
    else:
        result.update(p=independent["p"], pairs=len(shared), test="Hotelling's two-sample T^2 of the runs' centroids "
                      "on PC1 and PC2 (fewer than 3 seeds run by both systems)")
    if min(len(a), len(b)) < 2:
        result["reason"] = inf.ONE_RUN
    elif independent["singular"] or paired["singular"]:
        result["reason"] = inf.SINGULAR
    else:
        distances = inf.resample((a, b), lambda x, y: hotelling(x, y)["distance"])
        # The p of "D < bound": the share of resamples at or beyond the bound, the degenerate ones
        # (NaN: a singular covariance) among them, since they show no closeness.
        far = np.sum(~(distances < inf.EQUIVALENCE_BOUND))
        result.update(p_equivalence=float((far + 1) / (distances.size + 1)),
                      effect_ci=inf.bca_interval((a, b), lambda x, y: hotelling(x, y)["distance"]))
    return result

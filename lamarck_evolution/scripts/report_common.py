"""Helpers shared by the report's modules: confidence intervals and figure plumbing."""

import math
from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402
from scipy import stats  # noqa: E402

CONFIDENCE = 0.95


def mean_ci(values):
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


def mean_or_nan(values):
    values = [v for v in values if np.isfinite(v)]
    return float(np.mean(values)) if values else math.nan


@dataclass
class Figure:
    file: str
    title: str
    caption: str


def draw_band(ax, x, mean, half, color, alpha):
    ok = np.isfinite(half)
    if ok.any():
        ax.fill_between(x, np.where(ok, mean - half, np.nan), np.where(ok, mean + half, np.nan),
                        color=color, alpha=alpha, linewidth=0)


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    plt.close(fig)



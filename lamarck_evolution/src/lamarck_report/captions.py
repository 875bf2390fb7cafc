"""What a figure's caption says about the figure as drawn: the runs behind it, whether it has
confidence bands (only where a system has two or more runs), and which curves coincide."""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure as MplFigure

if TYPE_CHECKING:
    from .stats import System

# Two curves coincide where their values agree to this relative tolerance (identical in practice:
# the systems share generation 0, and a system may copy another's numbers).
COINCIDE_RTOL = 1e-9


def bands_drawn(fig: MplFigure) -> int:
    """The confidence bands drawn on a figure (fill_between areas)."""
    return sum(1 for ax in fig.axes for c in ax.collections if isinstance(c, PolyCollection))


def run_counts(systems: Sequence[System]) -> dict[str, int]:
    return {s.name: len(s.runs) for s in systems}


def plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def runs_text(systems: Sequence[System]) -> str:
    """'Runs: lamarckian 1, darwinian 2.', or '2 runs of each system.' when all have as many."""
    counts = run_counts(systems)
    if not counts:
        return ""
    if len(set(counts.values())) == 1:
        n = next(iter(counts.values()))
        each = "each system" if len(counts) > 1 else next(iter(counts))
        return f"{plural(n, 'run')} of {each}."
    return "Runs: " + ", ".join(f"{name} {n}" for name, n in counts.items()) + "."


def band_text(bands: int, systems: Sequence[System]) -> str:
    """The caption's words on bands, true to the `bands` areas the figure has."""
    single = [s.name for s in systems if len(s.runs) < 2]
    if bands:
        text = "Bands: 95% confidence intervals over runs (mean ± t × standard error)"
        if single:
            text += "; none for " + ", ".join(single) + (", which has" if len(single) == 1 else ", which have") + \
                " one run"
        return text + "."
    if single and len(single) == len(systems):
        return ("No confidence bands: an interval needs two or more runs of a system, and these runs hold "
                "one run per system.")
    return "No confidence bands: no generation has values from two or more runs of a system."


def coincidence_text(curves: Sequence[tuple[str, np.ndarray, np.ndarray]], what: str = "curves") -> str:
    """Which systems' curves lie on top of each other: for each pair, the generations at which
    their values coincide ('at every generation' when all do). `curves`: (name, x, y)."""
    sentences = []
    for i, (a_name, ax_, ay) in enumerate(curves):
        for b_name, bx, by in curves[i + 1:]:
            a_at = {float(x): float(y) for x, y in zip(ax_, ay) if np.isfinite(y)}
            b_at = {float(x): float(y) for x, y in zip(bx, by) if np.isfinite(y)}
            common = sorted(set(a_at) & set(b_at))
            same = [x for x in common if np.isclose(a_at[x], b_at[x], rtol=COINCIDE_RTOL, atol=1e-12)]
            if not same:
                continue
            if len(same) == len(common):
                sentences.append(f"The {a_name} and {b_name} {what} coincide at every generation (identical "
                                 f"values): the one drawn last hides the other.")
            else:
                at = ", ".join(str(int(x)) for x in same)
                generations = "generations" if len(same) > 1 else "generation"
                sentences.append(f"The {a_name} and {b_name} {what} coincide at {generations} {at} (identical values).")
    return " ".join(sentences)


def join(*parts: str) -> str:
    return " ".join(p for p in parts if p)

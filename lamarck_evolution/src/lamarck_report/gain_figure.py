"""The figure of the inheritance gain by generation."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Optional

from .endpoints import gain_in_generation
from .figures import Figure
from .findings_text import row_reference
from .morphology import plot_generation_series

if TYPE_CHECKING:
    from .stats import System


def plot_inheritance_gain(systems: list[System], out: Path, rows: dict) -> Optional[Figure]:
    """Per system and generation (>= 1): each run's mean gain of its newborns with a twin, then the
    mean over runs with its 95% t interval."""
    caption = ("Inheritance gain of the newborns (fitness with their brain parent's learned change minus "
               "without it, from each newborn's inheritance twin), per generation after the first: the mean "
               "of each run's newborns with a twin, then averaged over runs.")
    reference = row_reference(rows, "inheritance_gain")
    if reference:
        caption += " The test is over runs, as in the findings table: " + reference + "."
    return plot_generation_series(
        systems, out, lambda run, generation: gain_in_generation(run, generation.index),
        "inheritance gain (with - without the learned change)",
        Figure("inheritance_gain.png", "Inheritance gain over generations", caption))

"""One value per run for each finding: the run is the unit of replication, so every statistic of
the findings first reduces a run to one number, and the tests compare those numbers across runs,
never individuals pooled over runs (which would count one run's correlated robots as independent
evidence)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable, Optional

import numpy as np

from .morphology import TRAITS, population_traits
from .stats import mean_or_nan

if TYPE_CHECKING:
    from .runs import Robot, Run

# A correlation within a generation needs this many newborns for its Fisher z to have a weight
# (n - 3 > 0: the variance of z is 1 / (n - 3)).
MIN_CORRELATED = 4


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


def first_reaching(series: np.ndarray, target: float) -> int:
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


def correlation(pairs: np.ndarray) -> float:
    """Pearson r of the two columns; NaN with fewer than 3 pairs or a constant column."""
    if len(pairs) < 3 or np.ptp(pairs[:, 0]) == 0 or np.ptp(pairs[:, 1]) == 0:
        return math.nan
    return float(np.corrcoef(pairs[:, 0], pairs[:, 1])[0, 1])


def distance_fitness_correlation(run: Run) -> float:
    """Tree distance to the fitter parent against fitness after learning, within each generation
    (>= 1) of the run, the generations' r averaged by Fisher z weighted by n - 3 (generations with
    fewer than MIN_CORRELATED newborns, or without spread, left out): one value per run. Within
    generations, because fitness and distance both drift over the generations, and a correlation
    over all of them would show the drift, not the inheritance."""
    zs, weights = [], []
    for generation in run.generations:
        if generation.index == 0:
            continue
        pairs = np.array([(r.tree_distance, r.fitness_after) for r in run.newborns(generation.index)
                          if r.tree_distance is not None and np.isfinite(r.fitness_after)],
                         dtype=float).reshape(-1, 2)
        r = correlation(pairs) if len(pairs) >= MIN_CORRELATED else math.nan
        if np.isfinite(r):
            zs.append(np.arctanh(np.clip(r, -1 + 1e-12, 1 - 1e-12)))
            weights.append(len(pairs) - 3)
    if not zs:
        return math.nan
    return float(np.tanh(np.average(zs, weights=weights)))


def has_twin(robot: Robot) -> bool:
    return robot.inheritance_gain is not None and np.isfinite(robot.inheritance_gain)


def inheritance_gain(run: Run, which: Optional[Callable[[Robot], bool]] = None) -> float:
    """The mean inheritance gain of the run's newborns (generations >= 1) that have a twin (and
    for which which(robot) holds): fitness with the brain parent's learned change minus fitness
    without it, as the evolver records it. NaN without twins."""
    return mean_or_nan([r.inheritance_gain for r in later_newborns(run)
                        if has_twin(r) and (which is None or which(r))])


def gain_in_generation(run: Run, index: int) -> Optional[float]:
    values = [r.inheritance_gain for r in run.newborns(index) if has_twin(r)]
    return float(np.mean(values)) if values and index > 0 else None

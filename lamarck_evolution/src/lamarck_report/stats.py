"""Numbers of the report: confidence intervals, the systems and their per-generation rows, the
efficiency summary, and each system's part of summary.json. The tests are the findings'
(findings.py), on one value per run; none is made here."""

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

def efficiency(systems: list[System]) -> Optional[dict]:
    """When the Lamarckian mean max fitness first reaches the Darwinian final one (the
    paper's 'savings' argument), and the evaluations spent by then; and, measured the same way,
    when the Darwinian mean max first reached it (at the latest its last generation)."""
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
    darwinian_first = int(np.nonzero(dar_max >= target)[0][0])
    result["darwinian_generation_reaching_it"] = int(dar_idx[darwinian_first])
    result["darwinian_evaluations_by_then"] = float(dar_evals[darwinian_first])
    if reached.size:
        first = int(reached[0])
        result["lamarckian_generation_reaching_it"] = int(lam_idx[first])
        result["lamarckian_evaluations_by_then"] = float(lam.series("evaluations")[1][first])
    return result


# --------------------------------------------------------------------------------------------
# Summary

def system_summary(system: System) -> dict:
    """The table row and the per-generation data of one system, for summary.json."""
    from . import endpoints   # it needs this module's helpers: imported when used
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
        # Means over runs of one value per run (generation 0 left out; learned newborns only).
        "mean_fitness_before": mean_or_nan(endpoints.newborn_before(r) for r in runs),
        "mean_learning_delta": mean_or_nan(endpoints.learning_delta(r) for r in runs),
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

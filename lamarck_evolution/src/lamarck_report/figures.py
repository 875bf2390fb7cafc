"""The report's figures of fitness, newborns, parents, learning delta and trajectories, and
their plumbing (Figure, draw_band, save)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Optional, Sequence

import numpy as np
import yaml
from matplotlib.axes import Axes
from matplotlib.figure import Figure as MplFigure
from matplotlib.ticker import MaxNLocator

from .captions import band_text, bands_drawn, coincidence_text, join, run_counts, runs_text
from .plotting import plt
from .findings_text import row_reference
from .stats import CONTROL_OF

if TYPE_CHECKING:
    from .runs import Notes, Robot, Run
    from .stats import System

TOP_TRAJECTORIES = 20
CONFIG_DIR = Path(__file__).resolve().parents[3] / "config"


@dataclass
class Figure:
    file: str
    title: str
    caption: str
    bands: int = 0                             # confidence bands drawn (areas), counted on the figure
    runs: dict = field(default_factory=dict)   # system -> runs behind the figure


def whole_generations(ax: Axes) -> None:
    """Ticks at whole generations only."""
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))


def draw_band(ax: Axes, x: np.ndarray, mean: np.ndarray, half: np.ndarray, color: str, alpha: float) -> None:
    ok = np.isfinite(half)
    if ok.any():
        ax.fill_between(x, np.where(ok, mean - half, np.nan), np.where(ok, mean + half, np.nan),
                        color=color, alpha=alpha, linewidth=0)


def save(fig: MplFigure, out: Path, name: str) -> int:
    """Write the figure and close it; returns the confidence bands drawn on it."""
    bands = bands_drawn(fig)
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    plt.close(fig)
    return bands


def series_curves(systems: list[System], key: str) -> list[tuple[str, np.ndarray, np.ndarray]]:
    """(name, generations, mean over runs) of `key` per system, for coincidence_text."""
    return [(s.name, *s.series(key)[:2]) for s in systems]


# --------------------------------------------------------------------------------------------
# Figures

def with_data(systems: list[System], key: str) -> list[System]:
    return [s for s in systems if np.isfinite(s.series(key)[1]).any()]


def plot_fitness(systems: list[System], out: Path, eff: Optional[dict]) -> Optional[Figure]:
    drawn = with_data(systems, "pop_mean")
    if not drawn:
        return None
    fig, ax = plt.subplots(figsize=(8, 5))
    for system in drawn:
        x, mean, half, _ = system.series("pop_mean")
        ax.plot(x, mean, color=system.color, label=f"{system.name} mean")
        draw_band(ax, x, mean, half, system.color, 0.25)
        x, best, half, _ = system.series("pop_max")
        ax.plot(x, best, "o", ms=3.5, color=system.color, label=f"{system.name} max")
        draw_band(ax, x, best, half, system.color, 0.12)
    if eff and eff["lamarckian_generation_reaching_it"] is not None:
        ax.axhline(eff["darwinian_final_mean_max_fitness"], color="red", ls=":", lw=1)
        ax.axvline(eff["lamarckian_generation_reaching_it"], color="red", ls=":", lw=1)
    ax.set_xlabel("generation")
    whole_generations(ax)
    ax.set_ylabel("fitness (after learning)")
    banded = any(np.isfinite(s.series("pop_mean")[2]).any() for s in drawn)
    ax.set_title("Population fitness: mean (lines) and max (dots)" + (", 95% CI over runs" if banded else ""))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    bands = save(fig, out, "fitness_mean_max.png")
    caption = ("Mean (lines) and maximum (dots) fitness of the population after selection, per "
               "generation, averaged over runs (the fitness scale is explained at the top of the page).")
    if eff and eff["lamarckian_generation_reaching_it"] is not None:
        caption += (" Dotted red lines: the Darwinian final mean max fitness and the generation "
                    "at which the Lamarckian mean max first reaches it.")
    caption = join(caption, band_text(bands, drawn), runs_text(drawn),
                   coincidence_text(series_curves(drawn, "pop_mean"), "mean curves"),
                   coincidence_text(series_curves(drawn, "pop_max"), "max dots"))
    return Figure("fitness_mean_max.png", "Fitness over generations", caption, bands, run_counts(drawn))


def plot_newborn_before(systems: list[System], out: Path, rows: dict) -> Optional[Figure]:
    data = {s.name: {} for s in systems}
    for system in systems:
        for robot in system.newborns():
            data[system.name].setdefault(robot.generation, []).append(robot.fitness_before)
    drawn = [s for s in systems if data[s.name]]
    if not drawn:
        return None
    generations = sorted({g for s in drawn for g in data[s.name]})
    width = 0.8 / len(drawn)
    fig, ax = plt.subplots(figsize=(max(8, 0.35 * len(generations) * len(drawn)), 5))
    for k, system in enumerate(drawn):
        gens = [g for g in generations if g in data[system.name]]
        positions = [g + (k - (len(drawn) - 1) / 2) * width for g in gens]
        values = [data[system.name][g] for g in gens]
        boxes = ax.boxplot(values, positions=positions, widths=width * 0.9, patch_artist=True,
                           manage_ticks=False, flierprops={"markersize": 2},
                           medianprops={"color": "black", "linewidth": 1.5})
        for box in boxes["boxes"]:
            box.set_facecolor(system.color)
            box.set_alpha(0.6)
        ax.plot(positions, [np.mean(v) for v in values], "o", color="red", ms=3)
        ax.plot([], [], "s", color=system.color, label=system.name)
    ax.plot([], [], "o", color="red", ms=3, label="mean")
    ax.set_xlabel("generation")
    whole_generations(ax)
    ax.set_ylabel("fitness before learning")
    ax.set_title("Newborn fitness before learning (all runs merged)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    bands = save(fig, out, "newborn_fitness_before.png")
    caption = ("Distribution of the fitness of the newborns before learning, per generation, all runs "
               "merged: boxes from the first to the third quartile, black lines the medians, red dots "
               "the means.")
    reference = row_reference(rows, "newborn_fitness_before")
    if reference:
        caption += (" The test is over runs (one mean per run, generations after the first), as in the "
                    "findings table: " + reference + ".")
    return Figure("newborn_fitness_before.png", "Newborn fitness before learning",
                  join(caption, runs_text(drawn)), bands, run_counts(drawn))


def plot_parents_offspring(systems: list[System], out: Path) -> Optional[Figure]:
    drawn = with_data(systems, "parents")
    if not drawn:
        return None
    fig, axes = plt.subplots(1, len(drawn), figsize=(5.5 * len(drawn), 4.5), sharey=True,
                             squeeze=False)
    for ax, system in zip(axes[0], drawn):
        for key, label, style in (("newborn_after", "newborns", "-"), ("parents", "parents", "--")):
            x, mean, half, _ = system.series(key)
            ok = np.isfinite(mean)
            ax.plot(x[ok], mean[ok], style, color=system.color, label=label)
            draw_band(ax, x[ok], mean[ok], half[ok], system.color, 0.2)
        ax.set_title(system.name)
        ax.set_xlabel("generation")
        whole_generations(ax)
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("mean fitness after learning")
    bands = save(fig, out, "parents_vs_offspring.png")
    caption = ("Mean fitness after learning of the newborns of each generation (solid) and of their "
               "parents (dashed; per newborn the mean of its parents, then averaged), averaged over runs, "
               "one panel per system.")
    return Figure("parents_vs_offspring.png", "Parents vs offspring",
                  join(caption, band_text(bands, drawn), runs_text(drawn)), bands, run_counts(drawn))


def plot_learning_delta(systems: list[System], out: Path) -> Optional[Figure]:
    drawn = with_data(systems, "delta")
    if not drawn:
        return None
    named = {s.name: s for s in drawn}
    pairs = [(named[name], named[control]) for name, control in CONTROL_OF.items()
             if name in named and control in named]
    panels = 2 if pairs else 1
    fig, axes = plt.subplots(1, panels, figsize=(6.5 * panels, 4.5), squeeze=False)
    ax = axes[0][0]
    for system in drawn:
        x, mean, half, _ = system.series("delta")
        ax.plot(x, mean, color=system.color, label=system.name)
        draw_band(ax, x, mean, half, system.color, 0.25)
    ax.set_title("Learning delta of the newborns", fontsize=10)
    ax.set_xlabel("generation")
    whole_generations(ax)
    ax.set_ylabel("fitness after - before learning")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    if panels == 2:
        plot_delta_of_delta(axes[0][1], pairs)
    bands = save(fig, out, "learning_delta.png")
    caption = ("Learning delta (fitness after minus before learning) of the newborns, mean per "
               "run then averaged over runs.")
    if panels == 2:
        caption += (" Right: the delta of the learning delta, each evolved-body system's mean "
                    "minus the mean of its own fixed-body control (same inheritance) per "
                    "generation (morphological intelligence).")
    caption = join(caption, band_text(bands, drawn), runs_text(drawn),
                   coincidence_text(series_curves(drawn, "delta")))
    title = "Learning delta and morphological intelligence" if panels == 2 else "Learning delta"
    return Figure("learning_delta.png", title, caption, bands, run_counts(drawn))


def plot_delta_of_delta(ax: Axes, pairs: list[tuple[System, System]]) -> None:
    for system, control in pairs:
        fx, fmean, _, _ = control.series("delta")
        base = dict(zip(fx, fmean))
        x, mean, _, _ = system.series("delta")
        diff = np.array([m - base.get(g, np.nan) for g, m in zip(x, mean)])
        ax.plot(x, diff, color=system.color, label=f"{system.name} - {control.name}")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_title("Delta of learning delta (evolved - fixed body)", fontsize=10)
    ax.set_xlabel("generation")
    whole_generations(ax)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)


def task_settings(config: dict) -> dict:
    """The task section of a run's configuration; follows `base` into the package's config
    directory for what the recorded configuration leaves out (bags of early versions)."""
    task: dict = {}
    seen = 0
    while isinstance(config, dict) and seen < 5:
        for key, value in (config.get("task") or {}).items():
            task.setdefault(key, value)
        base = config.get("base")
        if not base or not (CONFIG_DIR / base).is_file():
            break
        config = yaml.safe_load((CONFIG_DIR / base).read_text())
        seen += 1
    return task


def task_targets(config: dict, notes: Notes, bag: str) -> list[tuple[float, float]]:
    """task.targets of a run's configuration as (x, y) pairs."""
    targets = task_settings(config).get("targets")
    if targets is not None:
        return [target_xy(t) for t in targets]
    notes.add(f"{bag}: no task.targets in the recorded configuration; targets not drawn")
    return []


def target_xy(target: dict | Sequence[float]) -> tuple[float, float]:
    if isinstance(target, dict):
        return float(target.get("x", 0.0)), float(target.get("y", 0.0))
    return float(target[0]), float(target[1])


def best_final(system: System, count: int, usable: Callable[[Robot], bool]) -> list[tuple[Run, Robot]]:
    """The `count` fittest robots for which usable(robot) holds, of the last generations of
    all runs, as (run, robot) pairs; ties by bag, then id."""
    pool = [(run.robots[i].fitness_after, run.bag, run.robots[i].id, run, run.robots[i])
            for run in system.runs if run.final
            for i in run.final.population if i in run.robots and usable(run.robots[i])]
    pool.sort(key=lambda item: (-item[0], item[1], item[2]))
    return [(run, robot) for _, _, _, run, robot in pool[:count]]


def best_final_robots(system: System, count: int = TOP_TRAJECTORIES) -> list[Robot]:
    """The `count` fittest robots of the last generations of all runs, with a path."""
    return [robot for _, robot in best_final(system, count, lambda robot: len(robot.path))]


def plot_trajectories(systems: list[System], out: Path, notes: Notes) -> Optional[Figure]:
    chosen = [(s, best_final_robots(s)) for s in systems]
    chosen = [(s, robots) for s, robots in chosen if robots]
    if not chosen:
        return None
    fig, axes = plt.subplots(1, len(chosen), figsize=(5.5 * len(chosen), 5.5), squeeze=False,
                             sharex=True, sharey=True)
    for ax, (system, robots) in zip(axes[0], chosen):
        for robot in robots:
            ax.plot(robot.path[:, 0], robot.path[:, 1], color="tab:blue", lw=1, alpha=0.7)
            ax.plot(*robot.path[-1], "s", color="tab:green", ms=4)
        ax.plot(*robots[0].path[0], "s", color="purple", ms=9, label="start", zorder=5)
        targets = task_targets(system.runs[0].config, notes, system.runs[0].bag)
        if targets:
            tx, ty = zip(*targets)
            ax.plot(tx, ty, "o", color="gold", mec="black", ms=12, label="targets", zorder=5)
        ax.set_title(f"{system.name}: best {len(robots)} of the last generation", fontsize=10)
        ax.set_xlabel("x (m)")
        ax.set_aspect("equal", adjustable="box")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("y (m)")
    bands = save(fig, out, "trajectories.png")
    counts = ", ".join(f"{len(robots)} of {system.name}" for system, robots in chosen)
    caption = (f"Core paths of the best robots of the last generation ({counts}; at most "
               f"{TOP_TRAJECTORIES} per system, all runs of a system pooled), one panel per system. Purple "
               "square: the start; gold circles: the targets (task.targets of the run's configuration); "
               "blue lines: the paths; green squares: where they end.")
    systems_drawn = [system for system, _ in chosen]
    return Figure("trajectories.png", "Trajectories of the best robots", join(caption, runs_text(systems_drawn)),
                  bands, run_counts(systems_drawn))

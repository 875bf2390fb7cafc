"""Morphology in the report: the eight traits over generations, the tree edit distance of each
newborn to its fitter parent (against fitness, and over generations), the population's
morphological diversity and a PCA biplot of the traits. It makes no test: the figures cite the
findings rows, whose tests are over runs.

The evolver records each individual's traits and tree distance, and each generation's
diversity; for bags recorded before it did, they are computed from the recorded bodies by the
same core code (`body_measures`)."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from pathlib import Path
from typing import TYPE_CHECKING, Any, Callable, Optional

import numpy as np
from matplotlib.axes import Axes
from matplotlib.text import Text
from matplotlib.ticker import MaxNLocator

from .captions import band_text, coincidence_text, join, run_counts, runs_text
from .figures import Figure, draw_band, save, whole_generations
from .plotting import plt
from .stats import mean_ci

if TYPE_CHECKING:
    from .runs import GenerationRecord, Notes, Run
    from .stats import System

TRAITS = ("branching", "limbs", "length_of_limbs", "coverage", "joints", "proportion", "size",
          "symmetry")
TRAIT_TITLES = {"branching": "branching", "limbs": "number of limbs",
                "length_of_limbs": "length of limbs", "coverage": "coverage",
                "joints": "number of joints", "proportion": "proportion", "size": "size (modules)",
                "symmetry": "symmetry"}
COMPARED = ("lamarckian", "darwinian")


def traits_from_message(msg: Any) -> Optional[tuple[float, ...]]:
    """The eight traits of an Individual message as a tuple, or None for older bags."""
    traits = getattr(msg, "traits", None)
    if traits is None:
        return None
    return tuple(float(getattr(traits, name)) for name in TRAITS)


def tree_distance_from_message(msg: Any) -> Optional[int]:
    """Tree edit distance to the fitter parent, None when unknown (older bags, no parents)."""
    distance = getattr(msg, "tree_distance_to_parent", None)
    return int(distance) if distance is not None and distance >= 0 else None


def diversity_from_message(msg: Any) -> float:
    value = getattr(msg, "diversity", None)
    return float(value) if value is not None else math.nan


def fill_missing(run: Run, notes: Notes) -> bool:
    """For a bag recorded before the evolver measured bodies: compute the traits, the tree
    distances to the fitter parents and the diversity from the recorded bodies, with the same
    core code (`rosrun lamarck_evolution body_measures`). Returns True when it filled them in."""
    robots = [r for r in run.robots.values() if r.body]
    if not robots or all(r.traits is not None for r in robots):
        return False
    rosrun = shutil.which("rosrun")
    if rosrun is None:
        notes.add(f"{run.bag}: no morphology recorded, and no rosrun to compute it from the bodies")
        return False
    pairs, children = [], []
    for robot in robots:
        parents = [run.robots[p] for p in robot.parent_ids if p in run.robots]
        if len(parents) == 2:
            fitter = parents[1] if parents[1].fitness_after > parents[0].fitness_after else parents[0]
            pairs.append([robot.id, fitter.id])
            children.append(robot)
    request = {"bodies": {str(r.id): [list(m) for m in r.body] for r in robots}, "pairs": pairs,
               "populations": [[i for i in g.population if i in run.robots] for g in run.generations]}
    try:
        result = subprocess.run([rosrun, "lamarck_evolution", "body_measures"], input=json.dumps(request),
                                capture_output=True, text=True, timeout=600)
    except (OSError, subprocess.TimeoutExpired) as error:
        notes.add(f"{run.bag}: could not compute the morphology from the bodies: {error}")
        return False
    if result.returncode != 0:
        notes.add(f"{run.bag}: could not compute the morphology from the bodies: "
                  f"{(result.stderr or result.stdout).strip()[-300:]}")
        return False
    answer = json.loads(result.stdout)
    for robot in robots:
        robot.traits = tuple(float(answer["traits"][str(robot.id)][name]) for name in TRAITS)
    for robot, distance in zip(children, answer["distances"]):
        robot.tree_distance = int(distance)
    for generation, diversity in zip(run.generations, answer["diversity"]):
        generation.diversity = float(diversity)
    notes.add(f"{run.bag}: no morphology recorded; computed from the recorded bodies")
    return True


def has_traits(system: System) -> bool:
    return any(r.traits is not None for run in system.runs for r in run.robots.values())


def population_traits(run: Run, generation: GenerationRecord) -> np.ndarray:
    """(n, 8) traits of the population after `generation`'s selection."""
    rows = [run.robots[i].traits for i in generation.population
            if i in run.robots and run.robots[i].traits is not None]
    return np.array(rows, dtype=float).reshape(-1, len(TRAITS))


def per_generation_series(system: System, value_of: Callable[[Run, GenerationRecord], Optional[float]]
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Generation indices, mean over runs and CI half width of value_of(run, generation)."""
    by_index = {}
    for run in system.runs:
        for generation in run.generations:
            value = value_of(run, generation)
            if value is not None and np.isfinite(value):
                by_index.setdefault(generation.index, []).append(value)
    indices = sorted(by_index)
    columns = [mean_ci(by_index[i]) for i in indices]
    return (np.array(indices, dtype=float), np.array([c[0] for c in columns], dtype=float),
            np.array([c[1] for c in columns], dtype=float))


def trait_mean(k: int) -> Callable[[Run, GenerationRecord], Optional[float]]:
    def value(run, generation):
        traits = population_traits(run, generation)
        return float(traits[:, k].mean()) if traits.size else None
    return value


def plot_traits(systems: list[System], out: Path, rows: dict) -> Optional[Figure]:
    drawn = [s for s in systems if has_traits(s)]
    if not drawn:
        return None
    fig, axes = plt.subplots(2, 4, figsize=(16, 7.5), squeeze=False)
    coinciding = []
    for k, trait in enumerate(TRAITS):
        ax = axes[k // 4][k % 4]
        curves = []
        for system in drawn:
            x, mean, half = per_generation_series(system, trait_mean(k))
            ax.plot(x, mean, color=system.color, label=system.name)
            draw_band(ax, x, mean, half, system.color, 0.2)
            curves.append((system.name, x, mean))
        said = coincidence_text(curves, f"{TRAIT_TITLES[trait]} curves")
        if said:
            coinciding.append(said)
        row = rows.get(f"trait_{trait}", {})
        title = TRAIT_TITLES[trait]
        if isinstance(row.get("p_holm"), float) and math.isfinite(row["p_holm"]):
            title += f"\np = {row['p_holm']:.3g} (finding v, Holm)"
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("generation")
        whole_generations(ax)
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    bands = save(fig, out, "traits.png")
    caption = "Mean of each trait over the population after selection, per generation, averaged over runs."
    if any(f"trait_{t}" in rows for t in TRAITS):
        caption += (" p: finding (v) of the findings table, Lamarckian against Darwinian on each run's final "
                    "population mean of the trait, seed by seed, Holm-adjusted in its family.")
    return Figure("traits.png", "Morphological traits over generations",
                  join(caption, band_text(bands, drawn), runs_text(drawn), *coinciding), bands, run_counts(drawn))


def offspring_distances(system: System) -> np.ndarray:
    """(tree distance, fitness after learning) of every newborn with parents."""
    pairs = [(r.tree_distance, r.fitness_after) for run in system.runs for r in run.robots.values()
             if r.tree_distance is not None and np.isfinite(r.fitness_after)]
    return np.array(pairs, dtype=float).reshape(-1, 2)


def distance_fitness_summary(systems: list[System]) -> dict:
    result = {}
    for system in systems:
        pairs = offspring_distances(system)
        if len(pairs) < 3 or np.ptp(pairs[:, 0]) == 0 or np.ptp(pairs[:, 1]) == 0:
            continue
        # The drawn line only: the test of (vii) is within generations, one value per run (findings).
        slope, intercept = np.polyfit(pairs[:, 0], pairs[:, 1], 1)
        result[system.name] = {"n": int(len(pairs)), "slope": float(slope), "intercept": float(intercept)}
    return result


# The findings rows of (vii) per system, whose run-level r a panel's title gives.
CORRELATION_ROWS = {"lamarckian": "tree_distance_vs_fitness", "darwinian": "tree_distance_vs_fitness_darwinian"}


def plot_distance_vs_fitness(systems: list[System], out: Path, summary: dict, rows: dict) -> Optional[Figure]:
    drawn = [s for s in systems if len(offspring_distances(s))]
    if not drawn:
        return None
    fig, axes = plt.subplots(1, len(drawn), figsize=(5.5 * len(drawn), 4.5), squeeze=False)
    for ax, system in zip(axes[0], drawn):
        pairs = offspring_distances(system)
        top = int(pairs[:, 0].max())
        bins = (np.arange(-0.5, top + 1.5, 1.0), 20)
        *_, cells = ax.hist2d(pairs[:, 0], pairs[:, 1], bins=bins, cmap="viridis", cmin=1)
        fig.colorbar(cells, ax=ax, label="newborns in the cell", ticks=MaxNLocator(integer=True))
        title = system.name
        fit = summary.get(system.name)
        if fit:
            xs = np.array([0.0, float(top)])
            ax.plot(xs, fit["slope"] * xs + fit["intercept"], color="red", lw=1.5)
        row = rows.get(CORRELATION_ROWS.get(system.name, ""))
        if row and isinstance(row.get("difference"), float) and math.isfinite(row["difference"]):
            title += f"\nr within generations, mean over runs = {row['difference']:.3f} (finding vii)"
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("tree edit distance to the fitter parent")
        ax.set_ylabel("fitness after learning")
        whole_generations(ax)
    bands = save(fig, out, "tree_distance_vs_fitness.png")
    caption = ("The newborns (all generations after the first, all runs pooled) by the tree edit distance "
               "of their body to the body of their fitter parent and by their fitness after learning: the "
               "colour of a cell is the number of newborns in it (colour bar; white: none); red: "
               "least-squares line over the pooled newborns (drawn only, not tested); r: finding (vii), the "
               "correlation within each generation of a run, averaged by Fisher z per run, then over runs.")
    return Figure("tree_distance_vs_fitness.png", "Tree edit distance to the parent vs fitness",
                  join(caption, runs_text(drawn)), bands, run_counts(drawn))


def plot_generation_series(systems: list[System], out: Path,
                           value_of: Callable[[Run, GenerationRecord], Optional[float]], ylabel: str,
                           figure: Figure) -> Optional[Figure]:
    """One value per run and generation, averaged over runs with its 95% band, per system."""
    series = [(s, per_generation_series(s, value_of)) for s in systems]
    series = [(s, xs) for s, xs in series if len(xs[0])]
    if not series:
        return None
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for system, (x, mean, half) in series:
        ax.plot(x, mean, color=system.color, label=system.name, marker="o", ms=3)
        draw_band(ax, x, mean, half, system.color, 0.2)
    ax.set_xlabel("generation")
    ax.set_ylabel(ylabel)
    whole_generations(ax)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    figure.bands = save(fig, out, figure.file)
    drawn = [system for system, _ in series]
    figure.runs = run_counts(drawn)
    figure.caption = join(figure.caption, band_text(figure.bands, drawn), runs_text(drawn),
                          coincidence_text([(system.name, x, mean) for system, (x, mean, _) in series]))
    return figure


def plot_distance_over_generations(systems: list[System], out: Path) -> Optional[Figure]:
    def mean_distance(run, generation):
        values = [r.tree_distance for r in run.newborns(generation.index) if r.tree_distance is not None]
        return float(np.mean(values)) if values else None

    return plot_generation_series(
        systems, out, mean_distance, "mean tree edit distance to the fitter parent",
        Figure("tree_distance_generations.png", "Tree edit distance to the parent over generations",
               "Mean tree edit distance between each newborn's body and its fitter parent's, "
               "per generation, averaged over runs."))


def plot_diversity(systems: list[System], out: Path) -> Optional[Figure]:
    return plot_generation_series(
        systems, out, lambda run, generation: generation.diversity, "mean pairwise tree edit distance",
        Figure("diversity.png", "Morphological diversity",
               "Mean tree edit distance over all pairs of bodies in the population after "
               "selection, per generation, averaged over runs."))


PCA_SYSTEMS = ("lamarckian", "darwinian")  # whose final populations finding (viii) compares


def plot_pca(systems: list[System], out: Path) -> Optional[Figure]:
    """PCA of the standardised traits of the final populations (the sample of finding (viii)); a
    biplot of the first two axes."""
    drawn = [s for s in systems if has_traits(s)]
    rows, labels = [], []
    for system in drawn:
        for run in system.runs:
            for i in (run.final.population if run.final else ()):
                robot = run.robots.get(i)
                if robot is not None and robot.traits is not None:
                    rows.append(robot.traits)
                    labels.append(system.name)
    if len(rows) < 3:
        return None
    data = np.array(rows, dtype=float)
    labels = np.array(labels)
    # The axes of finding (viii): from the Lamarckian and Darwinian final populations when both
    # are drawn (other systems are shown on them), else from every point drawn.
    basis = np.isin(labels, PCA_SYSTEMS) if all(n in labels for n in PCA_SYSTEMS) else np.ones(len(rows), bool)
    spread = data[basis].std(axis=0)
    keep = spread > 0
    if keep.sum() < 2:
        return None
    centre = data[basis][:, keep].mean(axis=0)
    _, singular, axes = np.linalg.svd((data[basis][:, keep] - centre) / spread[keep], full_matrices=False)
    explained = singular ** 2 / np.sum(singular ** 2)
    scores = ((data[:, keep] - centre) / spread[keep]) @ axes[:2].T
    fig, ax = plt.subplots(figsize=(7.5, 6.5))
    for system in drawn:
        mine = labels == system.name
        ax.scatter(scores[mine, 0], scores[mine, 1], s=8, alpha=0.5, color=system.color,
                   label=system.name)
    scale = 0.9 * np.abs(scores[:, :2]).max()
    names = [t for t, k in zip(TRAITS, keep) if k]
    labels_drawn = []
    for name, (dx, dy) in zip(names, axes[:2].T):
        ax.arrow(0, 0, dx * scale, dy * scale, color="black", width=0.002 * scale, alpha=0.7)
        labels_drawn.append(ax.text(dx * scale * 1.08, dy * scale * 1.08, TRAIT_TITLES[name], fontsize=8,
                                    ha="center", va="center",
                                    bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8}))
    ax.set_xlabel(f"PC1 ({explained[0] * 100:.1f}% of the variance)")
    ax.set_ylabel(f"PC2 ({explained[1] * 100:.1f}% of the variance)")
    ax.axhline(0, color="gray", lw=0.5)
    ax.axvline(0, color="gray", lw=0.5)
    ax.legend(fontsize=8)
    fig.tight_layout()
    spread_labels(ax, labels_drawn)
    bands = save(fig, out, "pca_traits.png")
    left_out = [t for t, k in zip(TRAITS, keep) if not k]
    caption = ("Principal components of the eight traits (each standardised) of the members of every "
               "run's final population, as finding (viii) takes them; points: individuals, arrows: the "
               "traits' loadings on the first two components, each labelled near its tip (labels moved "
               f"apart where they would overlap). PC1 and PC2 explain {explained[0] * 100:.1f}% and "
               f"{explained[1] * 100:.1f}% of the variance"
               + (" of the lamarckian and darwinian final populations, on whose axes the others are drawn."
                  if not basis.all() else "."))
    coincide = len(rows) - len({tuple(r) for r in rows})
    if coincide:
        caption += (f" {coincide} of the {len(rows)} points lie on another (the same traits), where the "
                    "colours of their systems mix.")
    if left_out:
        caption += " Constant traits left out: " + ", ".join(left_out) + "."
    return Figure("pca_traits.png", "PCA of the traits", join(caption, runs_text(drawn)), bands, run_counts(drawn))


def spread_labels(ax: Axes, texts: list[Text], rounds: int = 200) -> bool:
    """Move text labels apart until no two overlap on the drawn figure (each pair pushed apart along
    the line between their centres, in pixels). Returns True when none overlaps."""
    fig = ax.figure
    renderer = fig.canvas.get_renderer()
    to_data = ax.transData.inverted()
    for _ in range(rounds):
        boxes = [t.get_window_extent(renderer).expanded(1.05, 1.15) for t in texts]
        moved = False
        for i in range(len(texts)):
            for j in range(i + 1, len(texts)):
                a, b = boxes[i], boxes[j]
                if not a.overlaps(b):
                    continue
                ca, cb = np.array([a.x0 + a.x1, a.y0 + a.y1]) / 2, np.array([b.x0 + b.x1, b.y0 + b.y1]) / 2
                away = cb - ca
                if not np.any(away):
                    away = np.array([0.0, 1.0])
                away = away / np.linalg.norm(away) * 3.0  # pixels per round
                for text, sign in ((texts[i], -1.0), (texts[j], 1.0)):
                    pixel = ax.transData.transform(text.get_position()) + sign * away
                    text.set_position(to_data.transform(pixel))
                boxes[i], boxes[j] = texts[i].get_window_extent(renderer), texts[j].get_window_extent(renderer)
                moved = True
        if not moved:
            return True
    return False


def morphology_summary(systems: list[System]) -> dict:
    return {"distance_vs_fitness": distance_fitness_summary(systems),
            "recorded": {s.name: has_traits(s) for s in systems}}

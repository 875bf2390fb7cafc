#!/usr/bin/env python3
"""Turn evolution bags into the paper's figures, a summary table and its statistics.

    report.py BAG [BAG ...] --out DIR

Each bag is one run (the evolver's record: /lamarck/run_info, /lamarck/individuals,
/lamarck/generations). Runs are grouped into systems by RunInfo.mode; several runs of one
system are its repetitions, and curves are averaged over them with 95% confidence intervals
(sample mean +- t * standard error, as in the paper). Writes into DIR:

    fitness_mean_max.png         population mean (line) and max (dots) fitness per generation
    newborn_fitness_before.png   newborn fitness before learning per generation (box plots)
    parents_vs_offspring.png     newborns after learning vs their parents, per generation
    learning_delta.png           fitness after - before of the newborns (and vs fixed bodies)
    trajectories.png             paths of the best 20 robots of the last generation
    summary.md, summary.json     the table, the tests and everything the figures show
    index.html                   one page with all of it

A figure the data cannot support (e.g. no trajectories recorded) is skipped with a note.
Messages are decoded with the definitions stored in the bag, so the report does not need
lamarck_msgs to be built.
"""

import argparse
import html
import json
import math
import sys
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from scipy import stats  # noqa: E402

# The report's other modules sit beside this script (also when it runs through rosrun's relay).
sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_common import CONFIDENCE, Figure, draw_band, mean_ci, mean_or_nan, save  # noqa: E402
import report_morphology  # noqa: E402

TOPIC_RUN_INFO = "/lamarck/run_info"
TOPIC_INDIVIDUALS = "/lamarck/individuals"
TOPIC_GENERATIONS = "/lamarck/generations"
TOPICS = (TOPIC_RUN_INFO, TOPIC_INDIVIDUALS, TOPIC_GENERATIONS)

SYSTEM_ORDER = ("lamarckian", "darwinian", "fixed_body_lamarckian", "fixed_body_darwinian")
COLORS = {"lamarckian": "tab:orange", "darwinian": "tab:blue",
          "fixed_body_lamarckian": "tab:brown", "fixed_body_darwinian": "tab:gray"}
# Each system's fixed-body control: the same inheritance, on the initial bodies only.
CONTROL_OF = {"lamarckian": "fixed_body_lamarckian", "darwinian": "fixed_body_darwinian"}
EXTRA_COLORS = ("tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan")
TOP_TRAJECTORIES = 20
TEST_METHOD = ("two-sided Mann-Whitney U test (equivalently the Wilcoxon rank-sum test), "
               "scipy.stats.mannwhitneyu")
COMPARED = ("lamarckian", "darwinian")
CONFIG_DIR = Path(__file__).resolve().parents[2] / "config"

MISSING = "–"


class ReportError(Exception):
    """A problem with the input that ends the report with a clear message."""


class Notes:
    """Warnings met on the way: printed to stderr at once and listed in the report."""

    def __init__(self):
        self.items = []

    def add(self, text):
        self.items.append(text)
        print(f"report.py: warning: {text}", file=sys.stderr)


# --------------------------------------------------------------------------------------------
# Reading bags

@dataclass
class Robot:
    """The part of an Individual message that the report uses."""
    id: int
    generation: int
    parent_ids: tuple
    fitness_before: float
    fitness_after: float
    was_learned: bool
    evaluations: int
    path: np.ndarray  # (n, 2): core x, y at the sample rate; dropped unless needed
    traits: tuple = None         # the eight traits (report_morphology.TRAITS); None in older bags
    tree_distance: int = None    # tree edit distance to the fitter parent; None if unknown

    @property
    def learning_delta(self):
        return self.fitness_after - self.fitness_before


@dataclass
class GenerationRecord:
    index: int
    population: tuple
    offspring: tuple
    best_fitness: float
    mean_fitness: float
    evaluations: int
    wall_seconds: float
    diversity: float = math.nan  # mean pairwise tree edit distance; NaN in older bags


@dataclass
class Run:
    bag: str
    mode: str
    seed: int
    started: str
    config: dict
    robots: dict                  # id -> Robot
    generations: list             # GenerationRecord, by index
    duplicates: int = 0           # Individual messages dropped as repeats of a known id
    born: dict = field(default_factory=dict)  # generation -> its robots, in id order

    def __post_init__(self):
        for robot in sorted(self.robots.values(), key=lambda r: r.id):
            self.born.setdefault(robot.generation, []).append(robot)

    @property
    def final(self):
        return self.generations[-1] if self.generations else None

    def newborns(self, generation):
        """Robots born in `generation` (Individual.generation says when), in id order."""
        return self.born.get(generation, [])


def robot_from_message(msg):
    path = np.array([(p.x, p.y) for p in msg.trajectory.core], dtype=float).reshape(-1, 2)
    return Robot(id=int(msg.id), generation=int(msg.generation),
                 parent_ids=tuple(int(i) for i in msg.parent_ids),
                 fitness_before=float(msg.fitness_before), fitness_after=float(msg.fitness_after),
                 was_learned=bool(msg.was_learned), evaluations=int(msg.evaluations), path=path,
                 traits=report_morphology.traits_from_message(msg),
                 tree_distance=report_morphology.tree_distance_from_message(msg))


def generation_from_message(msg):
    return GenerationRecord(index=int(msg.index), population=tuple(int(i) for i in msg.population),
                            offspring=tuple(int(i) for i in msg.offspring),
                            best_fitness=float(msg.best_fitness),
                            mean_fitness=float(msg.mean_fitness),
                            evaluations=int(msg.evaluations),
                            wall_seconds=float(msg.wall_seconds),
                            diversity=report_morphology.diversity_from_message(msg))


def read_run(path, notes):
    """Read one bag into a Run; ReportError if it is not a readable evolution record."""
    import rosbag  # imported here so that --help works without ROS on the path

    try:
        bag = rosbag.Bag(str(path), "r")
    except Exception as error:  # rosbag raises unrelated types (IOError, ROSBag*Exception, ...)
        raise ReportError(unreadable(path, error)) from error
    try:
        with bag:
            return collect_run(path, bag.read_messages(topics=list(TOPICS)), notes)
    except ReportError:
        raise
    except Exception as error:
        raise ReportError(unreadable(path, error)) from error


def unreadable(path, error):
    """The message for a bag rosbag cannot open or decode."""
    if isinstance(error, OSError):
        return f"cannot read bag {path}: {error.strerror or error}"
    hint = "not a rosbag, or damaged"
    if "unindexed" in type(error).__name__.lower():
        hint = "unindexed (was the recording cut short? try `rosbag reindex`)"
    return f"cannot read bag {path} ({hint}): {type(error).__name__}: {error}"


def collect_run(path, messages, notes):
    """Build a Run from (topic, message, time) tuples, dropping repeats of an id or index.

    A resumed run may record an individual or generation again with identical content; the
    first record wins."""
    run_info, robots, generations, duplicates = None, {}, {}, 0
    for topic, msg, _ in messages:
        if topic == TOPIC_RUN_INFO:
            run_info = run_info or msg
        elif topic == TOPIC_INDIVIDUALS:
            if msg.id in robots:
                duplicates += 1
            else:
                robots[msg.id] = robot_from_message(msg)
        elif topic == TOPIC_GENERATIONS:
            generations.setdefault(msg.index, generation_from_message(msg))
    if run_info is None:
        raise ReportError(f"bag {path} has no {TOPIC_RUN_INFO} message; "
                          "is it a record of an evolution run?")
    config = parse_config(run_info.config_yaml, path, notes)
    run = Run(bag=str(path), mode=system_of(run_info.mode, config), seed=int(run_info.seed),
              started=run_info.started, config=config,
              robots=robots, generations=[generations[i] for i in sorted(generations)],
              duplicates=duplicates)
    keep_final_paths(run)
    check_run(run, notes)
    return run


def parse_config(text, path, notes):
    try:
        config = yaml.safe_load(text) if text else {}
    except yaml.YAMLError as error:
        notes.add(f"{path}: RunInfo.config_yaml is not YAML ({error}); targets unknown")
        return {}
    return config if isinstance(config, dict) else {}


def keep_final_paths(run):
    """Drop the trajectories nobody will plot: only the last population's are drawn."""
    final = set(run.final.population) if run.final else set()
    for robot in run.robots.values():
        if robot.id not in final:
            robot.path = np.empty((0, 2))


def check_run(run, notes):
    """Note what looks inconsistent in a run, without stopping the report."""
    if not run.generations:
        notes.add(f"{run.bag}: no completed generation")
        return
    missing = sum(1 for g in run.generations for i in g.population if i not in run.robots)
    if missing:
        notes.add(f"{run.bag}: {missing} population entries name ids with no Individual message")
    final = run.final
    fitness = [run.robots[i].fitness_after for i in final.population if i in run.robots]
    if fitness and not math.isclose(max(fitness), final.best_fitness, rel_tol=1e-9, abs_tol=1e-12):
        notes.add(f"{run.bag}: generation {final.index} records best_fitness "
                  f"{final.best_fitness:.6g} but its population's best is {max(fitness):.6g}")


# --------------------------------------------------------------------------------------------
# Numbers per run and across runs

def completed_newborns(run):
    """All robots born in a completed generation (an unfinished one is left out)."""
    return [r for g in run.generations for r in run.newborns(g.index)]


def generation_row(run, generation):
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
    def color(self):
        return COLORS.get(self.name, "black")

    def series(self, key):
        """Generation indices, mean over runs, CI half width and run count of `key`."""
        indices = sorted({i for rows in self.rows for i in rows})
        columns = [mean_ci([rows[i][key] for rows in self.rows if i in rows]) for i in indices]
        mean, half, count = (np.array([c[k] for c in columns], dtype=float) for k in range(3))
        return np.array(indices, dtype=float), mean, half, count

    def final_values(self, pick):
        """pick(run, final generation) for each run that completed a generation."""
        return [pick(run, run.final) for run in self.runs if run.final]

    def newborns(self):
        return [r for run in self.runs for r in completed_newborns(run)]


def population_fitness(run, generation):
    return [run.robots[i].fitness_after for i in generation.population if i in run.robots]


def final_best(run, generation):
    fitness = population_fitness(run, generation)
    return max(fitness) if fitness else math.nan


def final_mean(run, generation):
    return mean_or_nan(population_fitness(run, generation))


def evaluations_per_second(run, generation):
    if generation.wall_seconds > 0:
        return generation.evaluations / generation.wall_seconds
    return math.nan


def group_systems(runs):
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

def compare(name, description, a_name, a_values, b_name, b_values):
    """Mann-Whitney U of two samples; None if either is empty."""
    a = np.asarray([v for v in a_values if np.isfinite(v)], dtype=float)
    b = np.asarray([v for v in b_values if np.isfinite(v)], dtype=float)
    if a.size == 0 or b.size == 0:
        return None
    result = stats.mannwhitneyu(a, b, alternative="two-sided")
    return {"name": name, "description": description, "a": a_name, "b": b_name,
            "n_a": int(a.size), "n_b": int(b.size),
            "mean_a": float(a.mean()), "mean_b": float(b.mean()),
            "median_a": float(np.median(a)), "median_b": float(np.median(b)),
            "u": float(result.statistic), "p": float(result.pvalue)}


def run_tests(systems):
    """The Lamarckian-vs-Darwinian tests, Bonferroni-corrected over the tests made."""
    named = {s.name: s for s in systems}
    if not all(n in named for n in COMPARED):
        return []
    a, b = (named[n] for n in COMPARED)
    tests = [
        compare("final_mean_fitness", "mean fitness of the final population, one value per run",
                a.name, a.final_values(final_mean), b.name, b.final_values(final_mean)),
        compare("newborn_fitness_before",
                "fitness before learning of every newborn (all generations, the initial one "
                "included, and all runs merged)",
                a.name, [r.fitness_before for r in a.newborns()],
                b.name, [r.fitness_before for r in b.newborns()]),
        compare("learning_delta",
                "learning delta (after - before) of every newborn (all generations, the "
                "initial one included, and all runs merged)",
                a.name, [r.learning_delta for r in a.newborns()],
                b.name, [r.learning_delta for r in b.newborns()]),
    ]
    tests = [t for t in tests if t is not None]
    for test in tests:
        test["p_bonferroni"] = min(1.0, test["p"] * len(tests))
        test["bonferroni_m"] = len(tests)
    return tests


def efficiency(systems):
    """When the Lamarckian mean max fitness first reaches the Darwinian final one (the
    paper's 'savings' argument), and the evaluations spent by then."""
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
    if reached.size:
        first = int(reached[0])
        result["lamarckian_generation_reaching_it"] = int(lam_idx[first])
        result["lamarckian_evaluations_by_then"] = float(lam.series("evaluations")[1][first])
    return result


def system_of(mode, config):
    """The system a run belongs to. Bags of the single fixed-body mode of earlier versions
    name their inheritance in evolution.fixed_body_lamarckian (default true)."""
    if not mode:
        return "unknown"
    if mode == "fixed_body":
        evolution = (config or {}).get("evolution", {}) if isinstance(config, dict) else {}
        lamarckian = evolution.get("fixed_body_lamarckian", True)
        return "fixed_body_lamarckian" if lamarckian else "fixed_body_darwinian"
    return mode


def learning_delta_summary(systems):
    """Mean learning delta per system and, for each system whose fixed-body control is
    present, how much higher its delta is than the control's (the paper's morphological
    intelligence, in percent of the control's)."""
    means = {s.name: mean_or_nan([r.learning_delta for r in s.newborns()]) for s in systems}
    result = {"mean_learning_delta": means, "percent_above_own_control": {}, "control_of": {}}
    for name, value in means.items():
        control = CONTROL_OF.get(name)
        fixed = means.get(control, math.nan) if control else math.nan
        if np.isfinite(fixed) and fixed != 0:
            result["percent_above_own_control"][name] = (value - fixed) / abs(fixed) * 100
            result["control_of"][name] = control
    return result


# --------------------------------------------------------------------------------------------
# Figures

def with_data(systems, key):
    return [s for s in systems if np.isfinite(s.series(key)[1]).any()]


def plot_fitness(systems, out, eff):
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
    ax.set_ylabel("fitness (after learning)")
    ax.set_title("Population fitness: mean (lines) and max (dots), 95% CI over runs")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out, "fitness_mean_max.png")
    caption = ("Mean (lines) and maximum (dots) fitness of the population after selection, per "
               "generation, averaged over runs. Bands: 95% confidence intervals (sample mean ± "
               "t-value × standard error).")
    if eff and eff["lamarckian_generation_reaching_it"] is not None:
        caption += (" Dotted red lines: the Darwinian final mean max fitness and the generation "
                    "at which the Lamarckian mean max first reaches it.")
    return Figure("fitness_mean_max.png", "Fitness over generations", caption)


def p_text(tests, name):
    test = next((t for t in tests if t["name"] == name), None)
    if test is None:
        return ""
    return (f"{test['a']} vs {test['b']}: p = {test['p']:.3g} "
            f"(Bonferroni ×{test['bonferroni_m']}: {test['p_bonferroni']:.3g})")


def plot_newborn_before(systems, out, tests):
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
                           manage_ticks=False, flierprops={"markersize": 2})
        for box in boxes["boxes"]:
            box.set_facecolor(system.color)
            box.set_alpha(0.6)
        ax.plot(positions, [np.mean(v) for v in values], "o", color="red", ms=3)
        ax.plot([], [], "s", color=system.color, label=system.name)
    ax.plot([], [], "o", color="red", ms=3, label="mean")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness before learning")
    title = "Newborn fitness before learning (all runs merged)"
    text = p_text(tests, "newborn_fitness_before")
    ax.set_title(title + (f"\n{text}, Mann-Whitney U" if text else ""), fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out, "newborn_fitness_before.png")
    return Figure("newborn_fitness_before.png", "Newborn fitness before learning",
                  "Distribution of the fitness of the newborns before learning, per generation, "
                  "all runs merged; red dots are the means. The p-value compares all newborns "
                  "ever born (all generations, the initial one included, and all runs merged) "
                  "with a " + TEST_METHOD + ".")


def plot_parents_offspring(systems, out):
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
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("mean fitness after learning")
    save(fig, out, "parents_vs_offspring.png")
    return Figure("parents_vs_offspring.png", "Parents vs offspring",
                  "Mean fitness after learning of the newborns of each generation and of their "
                  "parents (per newborn the mean of its parents, then averaged), averaged over "
                  "runs; bands: 95% confidence intervals.")


def plot_learning_delta(systems, out, tests):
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
    text = p_text(tests, "learning_delta")
    ax.set_title("Learning delta of the newborns" + (f"\n{text}" if text else ""), fontsize=10)
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness after - before learning")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    if panels == 2:
        plot_delta_of_delta(axes[0][1], pairs)
    save(fig, out, "learning_delta.png")
    caption = ("Learning delta (fitness after minus before learning) of the newborns, mean per "
               "run then averaged over runs; bands: 95% confidence intervals.")
    if text:
        caption += " The p-value compares all newborns' deltas with a " + TEST_METHOD + "."
    if panels == 2:
        caption += (" Right: the delta of the learning delta, each evolved-body system's mean "
                    "minus the mean of its own fixed-body control (same inheritance) per "
                    "generation (morphological intelligence).")
    return Figure("learning_delta.png", "Learning delta (morphological intelligence)", caption)


def plot_delta_of_delta(ax, pairs):
    for system, control in pairs:
        fx, fmean, _, _ = control.series("delta")
        base = dict(zip(fx, fmean))
        x, mean, _, _ = system.series("delta")
        diff = np.array([m - base.get(g, np.nan) for g, m in zip(x, mean)])
        ax.plot(x, diff, color=system.color, label=f"{system.name} - {control.name}")
    ax.axhline(0, color="black", lw=0.8)
    ax.set_title("Delta of learning delta (evolved - fixed body)", fontsize=10)
    ax.set_xlabel("generation")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)


def task_targets(config, notes, bag):
    """task.targets of a run's configuration as (x, y) pairs; follows `base` into the
    package's config directory when the recorded configuration names one."""
    seen = 0
    while isinstance(config, dict) and seen < 5:
        targets = (config.get("task") or {}).get("targets")
        if targets is not None:
            return [target_xy(t) for t in targets]
        base = config.get("base")
        if not base or not (CONFIG_DIR / base).is_file():
            break
        config = yaml.safe_load((CONFIG_DIR / base).read_text())
        seen += 1
    notes.add(f"{bag}: no task.targets in the recorded configuration; targets not drawn")
    return []


def target_xy(target):
    if isinstance(target, dict):
        return float(target.get("x", 0.0)), float(target.get("y", 0.0))
    return float(target[0]), float(target[1])


def best_final_robots(system, count=TOP_TRAJECTORIES):
    """The `count` fittest robots of the last generations of all runs, with a path."""
    pool = [(run.robots[i].fitness_after, run.bag, run.robots[i])
            for run in system.runs if run.final
            for i in run.final.population if i in run.robots and len(run.robots[i].path)]
    pool.sort(key=lambda item: (-item[0], item[1], item[2].id))
    return [robot for _, _, robot in pool[:count]]


def plot_trajectories(systems, out, notes):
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
    save(fig, out, "trajectories.png")
    return Figure("trajectories.png", "Trajectories of the best robots",
                  f"Core paths of the best {TOP_TRAJECTORIES} robots of the last generation "
                  "(all runs of a system pooled). Purple square: start; yellow circles: the "
                  "targets (task.targets of the run's configuration); blue lines: paths; "
                  "green squares: where they end.")


# --------------------------------------------------------------------------------------------
# Summary

def system_summary(system):
    """The table row and the per-generation data of one system, for summary.json."""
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
        "mean_fitness_before": mean_or_nan([r.fitness_before for r in newborns]),
        "mean_learning_delta": mean_or_nan([r.learning_delta for r in newborns]),
    }
    for key, values in (("final_best_fitness", best), ("final_mean_fitness", mean),
                        ("evaluations", evaluations), ("wall_seconds", wall),
                        ("evaluations_per_second", rate)):
        summary[key], summary[key + "_ci"], _ = mean_ci(values)
    summary["per_generation"] = per_generation(system)
    return summary


def per_generation(system):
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


def json_clean(value):
    """Replace NaN and infinities (not JSON) by null, recursively."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_clean(v) for v in value]
    return value


def fmt(value, spec=".4g"):
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return MISSING
    return format(value, spec)


def span(values):
    if not values:
        return "0"
    low, high = min(values), max(values)
    return str(low) if low == high else f"{low}-{high}"


TABLE_HEADER = ("system", "runs", "generations/run", "individuals (all runs)", "final best",
                "final mean", "evaluations/run", "wall s/run", "evaluations/s")


def table_rows(summary):
    rows = []
    for name, s in summary["systems"].items():
        rows.append((name, str(s["runs"]), span(s["generations_per_run"]),
                     str(s["individuals_total"]),
                     pm(s["final_best_fitness"], s["final_best_fitness_ci"]),
                     pm(s["final_mean_fitness"], s["final_mean_fitness_ci"]),
                     fmt(s["evaluations"], ",.0f"), fmt(s["wall_seconds"], ",.1f"),
                     fmt(s["evaluations_per_second"], ",.1f")))
    return rows


def pm(mean, half):
    text = fmt(mean)
    return text if half is None or not math.isfinite(half) else f"{text} ± {fmt(half, '.2g')}"


def markdown_table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


TEST_HEADER = ("test", "compared", "n", "median", "U", "p", "p Bonferroni")


def test_rows(summary):
    return [(t["name"], f"{t['a']} vs {t['b']}", f"{t['n_a']} / {t['n_b']}",
             f"{t['median_a']:.4g} / {t['median_b']:.4g}", f"{t['u']:.1f}", f"{t['p']:.3g}",
             f"{t['p_bonferroni']:.3g}") for t in summary["tests"]]


def findings(summary):
    """Sentences for the paper's headline numbers, computed from the data."""
    lines = []
    systems = summary["systems"]
    if all(n in systems for n in COMPARED):
        a, b = (systems[n]["final_mean_fitness"] for n in COMPARED)
        if a is not None and b is not None and b != 0:
            lines.append(f"Final mean fitness of {COMPARED[0]} is {(a - b) / abs(b) * 100:+.1f}% "
                         f"relative to {COMPARED[1]} ({a:.4g} vs {b:.4g}).")
    eff = summary["efficiency"]
    if eff:
        gen = eff["lamarckian_generation_reaching_it"]
        if gen is None:
            lines.append(f"The Lamarckian mean max fitness never reaches the Darwinian final "
                         f"one ({eff['darwinian_final_mean_max_fitness']:.4g}).")
        else:
            lines.append(
                f"The Lamarckian mean max fitness reaches the Darwinian final one "
                f"({eff['darwinian_final_mean_max_fitness']:.4g}, generation "
                f"{eff['darwinian_final_generation']}) at generation {gen}, after "
                f"{eff['lamarckian_evaluations_by_then']:,.0f} evaluations per run against "
                f"{eff['darwinian_final_evaluations']:,.0f}.")
    for name, percent in summary["learning_delta"]["percent_above_own_control"].items():
        if percent is not None and math.isfinite(percent):
            control = summary["learning_delta"]["control_of"][name]
            lines.append(f"Mean learning delta of {name} is {percent:.0f}% higher than that of "
                         f"its fixed-body control ({control}).")
    return lines


def method_text(summary):
    m = len(summary["tests"])
    return (f"Tests: {TEST_METHOD}; p-values Bonferroni-corrected over the {m} tests reported "
            f"(p × {m}, capped at 1; significance at 0.05 means p < {0.05 / max(m, 1):.3g} "
            "uncorrected). Confidence intervals: sample mean ± t(0.975, n-1) × standard error "
            "over runs.")


def write_markdown(summary, out):
    parts = ["# Evolution report", "", "Bags: " + ", ".join(f"`{b}`" for b in summary["bags"]),
             "", "## Systems", "", markdown_table(TABLE_HEADER, table_rows(summary)), "",
             "Final best / mean: of the last generation's population (fitness after learning), "
             "mean ± 95% CI over runs. Evaluations and wall seconds: of the last generation "
             "record, mean over runs; evaluations/s: their ratio, mean over runs.", ""]
    if summary["tests"]:
        parts += ["## Lamarckian vs Darwinian", "", markdown_table(TEST_HEADER, test_rows(summary)),
                  "", method_text(summary), ""]
    parts += [f"- {line}" for line in findings(summary)]
    if summary["morphology"]["trait_tests"]:
        parts += ["", "## Traits of the final populations, Lamarckian vs Darwinian", "",
                  markdown_table(report_morphology.TRAIT_TEST_HEADER,
                                 report_morphology.trait_test_rows(summary))]
    parts += ["", "## Figures", ""]
    parts += [f"- `{f['file']}`: {f['caption']}" for f in summary["figures"]]
    if summary["warnings"]:
        parts += ["", "## Warnings", ""] + [f"- {w}" for w in summary["warnings"]]
    (out / "summary.md").write_text("\n".join(parts) + "\n")


def html_table(header, rows):
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in row) + "</tr>"
                   for row in rows)
    return f"<table><tr>{head}</tr>{body}</table>"


def write_html(summary, out):
    esc = html.escape
    parts = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Evolution report</title>",
             "<style>body{font-family:sans-serif;max-width:1300px;margin:auto}"
             "table{border-collapse:collapse}td,th{border:1px solid #999;padding:3px 8px}"
             "img{max-width:100%}figure{margin:2em 0}</style></head><body>",
             "<h1>Evolution report</h1>",
             "<p>Bags: " + ", ".join(f"<code>{esc(b)}</code>" for b in summary["bags"]) + "</p>",
             "<h2>Systems</h2>", html_table(TABLE_HEADER, table_rows(summary)),
             "<p>Final best / mean: of the last generation's population, mean ± 95% CI over "
             "runs. Evaluations and wall seconds: of the last generation record, mean over "
             "runs.</p>"]
    if summary["tests"]:
        parts += ["<h2>Lamarckian vs Darwinian</h2>", html_table(TEST_HEADER, test_rows(summary)),
                  f"<p>{esc(method_text(summary))}</p>"]
    if findings(summary):
        parts += ["<ul>"] + [f"<li>{esc(line)}</li>" for line in findings(summary)] + ["</ul>"]
    if summary["morphology"]["trait_tests"]:
        parts += ["<h2>Traits of the final populations, Lamarckian vs Darwinian</h2>",
                  html_table(report_morphology.TRAIT_TEST_HEADER,
                             report_morphology.trait_test_rows(summary)),
                  "<p>Welch's t-test (as the paper) and the two-sided Mann-Whitney U test on the "
                  "traits of every member of the final populations, all runs pooled; Bonferroni "
                  "over the 8 traits.</p>"]
    parts.append("<h2>Figures</h2>")
    for figure in summary["figures"]:
        parts.append(f"<figure><h3>{esc(figure['title'])}</h3><img src='{esc(figure['file'])}' "
                     f"alt='{esc(figure['title'])}'><figcaption>{esc(figure['caption'])}"
                     "</figcaption></figure>")
    if summary["warnings"]:
        parts += ["<h2>Warnings</h2><ul>"] + [f"<li>{esc(w)}</li>" for w in summary["warnings"]]
        parts.append("</ul>")
    # After loading, the page marks every picture as loaded or not, and names the broken ones,
    # so that a reader (or a headless browser in the tests) sees a figure that did not load.
    parts.append("<script>window.addEventListener('load', function () {"
                 "var broken = [];"
                 "for (var i = 0; i < document.images.length; i++) {"
                 "var img = document.images[i];"
                 "var ok = img.complete && img.naturalWidth > 0;"
                 "img.setAttribute('data-loaded', ok ? 'yes' : 'no');"
                 "if (!ok) { broken.push(img.getAttribute('src')); } }"
                 "document.body.setAttribute('data-images-checked', String(document.images.length));"
                 "if (broken.length) { var p = document.createElement('p');"
                 "p.textContent = 'Figures that did not load: ' + broken.join(', ');"
                 "p.style.color = 'red'; document.body.insertBefore(p, document.body.firstChild); }"
                 "});</script>")
    parts.append("</body></html>")
    (out / "index.html").write_text("\n".join(parts) + "\n")


# --------------------------------------------------------------------------------------------
# Command

def draw_figure(name, notes, plot, *args):
    """One figure; a figure that fails or has no data is noted and skipped, so that the
    others and the tables still come out."""
    try:
        figure = plot(*args)
    except Exception as error:  # a plotting bug must not cost the whole report
        plt.close("all")
        notes.add(f"figure '{name}' failed: {type(error).__name__}: {error}")
        return None
    if figure is None:
        notes.add(f"figure '{name}' skipped: the bags hold no data for it")
    return figure


def make_report(bags, out):
    """Read the bags, write figures and pages into `out`, return the summary dict."""
    notes = Notes()
    runs = [read_run(Path(bag), notes) for bag in bags]
    out.mkdir(parents=True, exist_ok=True)
    systems = group_systems(runs)
    tests = run_tests(systems)
    eff = efficiency(systems)
    figures = [draw_figure("fitness", notes, plot_fitness, systems, out, eff),
               draw_figure("newborn fitness before learning", notes, plot_newborn_before,
                           systems, out, tests),
               draw_figure("parents vs offspring", notes, plot_parents_offspring, systems, out),
               draw_figure("learning delta", notes, plot_learning_delta, systems, out, tests),
               draw_figure("trajectories", notes, plot_trajectories, systems, out, notes)]
    morphology = report_morphology.morphology_summary(systems)
    for name, recorded in morphology["recorded"].items():
        if not recorded:
            notes.add(f"the {name} bags record no morphological traits (recorded before the evolver "
                      "measured bodies): its morphology figures are left out")
    figures += [draw_figure("traits", notes, report_morphology.plot_traits, systems, out,
                            morphology["trait_tests"]),
                draw_figure("tree distance vs fitness", notes, report_morphology.plot_distance_vs_fitness,
                            systems, out, morphology["distance_vs_fitness"]),
                draw_figure("tree distance over generations", notes,
                            report_morphology.plot_distance_over_generations, systems, out),
                draw_figure("diversity", notes, report_morphology.plot_diversity, systems, out),
                draw_figure("PCA of the traits", notes, report_morphology.plot_pca, systems, out)]
    summary = {
        "bags": [str(b) for b in bags],
        "systems": {s.name: system_summary(s) for s in systems},
        "tests": tests,
        "test_method": TEST_METHOD,
        "bonferroni_m": len(tests),
        "confidence": CONFIDENCE,
        "efficiency": eff,
        "learning_delta": learning_delta_summary(systems),
        "morphology": morphology,
        "figures": [vars(f) for f in figures if f is not None],
        "warnings": notes.items,
    }
    summary = json_clean(summary)
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    write_markdown(summary, out)
    write_html(summary, out)
    return summary


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Figures, summary table and statistics of evolution runs, from their bags.")
    parser.add_argument("bags", nargs="+", metavar="BAG", help="one bag per run")
    parser.add_argument("--out", required=True, type=Path, help="directory to write into")
    args = parser.parse_args(argv)
    try:
        summary = make_report(args.bags, args.out)
    except ReportError as error:
        print(f"report.py: error: {error}", file=sys.stderr)
        return 2
    print(markdown_table(TABLE_HEADER, table_rows(summary)))
    if summary["tests"]:
        print()
        print(markdown_table(TEST_HEADER, test_rows(summary)))
        print(method_text(summary))
    for line in findings(summary):
        print(line)
    print(f"\nwrote {args.out / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Reading evolution bags into Run, Robot and GenerationRecord, and noting what looks wrong."""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Optional, Sequence

import numpy as np
import yaml


TOPIC_RUN_INFO = "/lamarck/run_info"
TOPIC_INDIVIDUALS = "/lamarck/individuals"
TOPIC_GENERATIONS = "/lamarck/generations"
TOPICS = (TOPIC_RUN_INFO, TOPIC_INDIVIDUALS, TOPIC_GENERATIONS)


class ReportError(Exception):
    """A problem with the input that ends the report with a clear message."""


class Notes:
    """Warnings met on the way: printed to stderr at once and listed in the report."""

    def __init__(self) -> None:
        self.items: list[str] = []

    def add(self, text: str) -> None:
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
    body: tuple = ()             # (type, rotation, parent, slot) per module, as recorded
    learned: tuple = ()          # the learned CPG weights
    written_back: float = 0.0    # fraction of the learned change written into its genotype
    learning_curve: tuple = ()   # the best fitness after each RevDE iteration
    # The inheritance twin (bags before it: None): the fitness of the brain it would have been
    # born with had its brain parent's learned change been handled the other way, and the gain,
    # fitness with that change minus fitness without it.
    fitness_twin: Optional[float] = None
    inheritance_gain: Optional[float] = None

    @property
    def learning_delta(self) -> float:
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
    environment: int = 0         # index in evolution.environments; 0 in bags before environments
    survivors_reevaluated: bool = False  # False in bags before environments
    reevaluated: dict = field(default_factory=dict)  # survivor id -> its fitness in this environment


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
    def final(self) -> Optional[GenerationRecord]:
        return self.generations[-1] if self.generations else None

    def newborns(self, generation: int) -> list[Robot]:
        """Robots born in `generation` (Individual.generation says when), in id order."""
        return self.born.get(generation, [])


def robot_from_message(msg: Any) -> Robot:
    # Imported here: the morphology module draws (matplotlib), which reading a summary never needs.
    from . import morphology as report_morphology
    path = np.array([(p.x, p.y) for p in msg.trajectory.core], dtype=float).reshape(-1, 2)
    return Robot(id=int(msg.id), generation=int(msg.generation),
                 parent_ids=tuple(int(i) for i in msg.parent_ids),
                 fitness_before=float(msg.fitness_before), fitness_after=float(msg.fitness_after),
                 was_learned=bool(msg.was_learned), evaluations=int(msg.evaluations), path=path,
                 traits=report_morphology.traits_from_message(msg),
                 tree_distance=report_morphology.tree_distance_from_message(msg),
                 body=tuple((int(m.type), int(m.rotation), int(m.parent), int(m.slot)) for m in msg.body.modules),
                 learned=tuple(float(w) for w in msg.learned.weights),
                 written_back=float(getattr(msg, "written_back", 0.0)),
                 learning_curve=tuple(float(f) for f in msg.learning_curve),
                 **twin_from_message(msg))


def twin_from_message(msg: Any) -> dict:
    """The twin's fitness and the inheritance gain of an Individual message, None without a
    twin (generation 0, a body without hinges, the twin off, or a bag from before the twin)."""
    if not getattr(msg, "has_twin", False):
        return {"fitness_twin": None, "inheritance_gain": None}
    return {"fitness_twin": float(msg.fitness_twin), "inheritance_gain": float(msg.inheritance_gain)}


def generation_from_message(msg: Any) -> GenerationRecord:
    from . import morphology as report_morphology
    return GenerationRecord(index=int(msg.index), population=tuple(int(i) for i in msg.population),
                            offspring=tuple(int(i) for i in msg.offspring),
                            best_fitness=float(msg.best_fitness),
                            mean_fitness=float(msg.mean_fitness),
                            evaluations=int(msg.evaluations),
                            wall_seconds=float(msg.wall_seconds),
                            diversity=report_morphology.diversity_from_message(msg),
                            environment=int(getattr(msg, "environment", 0)),
                            survivors_reevaluated=bool(getattr(msg, "survivors_reevaluated", False)),
                            reevaluated={int(i): float(f) for i, f in zip(getattr(msg, "reevaluated", ()),
                                                                          getattr(msg, "reevaluated_fitness", ()))})


def read_run(path: str | Path, notes: Notes) -> Run:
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


def unreadable(path: str | Path, error: Exception) -> str:
    """The message for a bag rosbag cannot open or decode."""
    if isinstance(error, OSError):
        return f"cannot read bag {path}: {error.strerror or error}"
    hint = "not a rosbag, or damaged"
    if "unindexed" in type(error).__name__.lower():
        hint = "unindexed (was the recording cut short? try `rosbag reindex`)"
    return f"cannot read bag {path} ({hint}): {type(error).__name__}: {error}"


def collect_run(path: str | Path, messages: Iterable[tuple[str, Any, Any]], notes: Notes) -> Run:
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


def parse_config(text: str, path: str | Path, notes: Notes) -> dict:
    try:
        config = yaml.safe_load(text) if text else {}
    except yaml.YAMLError as error:
        notes.add(f"{path}: RunInfo.config_yaml is not YAML ({error}); targets unknown")
        return {}
    return config if isinstance(config, dict) else {}


def keep_final_paths(run: Run) -> None:
    """Drop the trajectories nobody will plot: only the last population's are drawn."""
    final = set(run.final.population) if run.final else set()
    for robot in run.robots.values():
        if robot.id not in final:
            robot.path = np.empty((0, 2))


def check_run(run: Run, notes: Notes) -> None:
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


def flat_settings(config: dict, prefix: str = "") -> dict[str, Any]:
    """A configuration as dotted keys (evolution.inheritance_amount: 0.5)."""
    flat = {}
    for key, value in (config or {}).items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(flat_settings(value, name + "."))
        else:
            flat[name] = value
    return flat


# The inheritance dial: it names a Lamarckian system only where it writes back less than all
# (a Darwinian system writes nothing back whatever it says).
INHERITANCE_KEYS = ("evolution.inheritance", "evolution.inheritance_amount")
LAMARCKIAN_MODES = ("lamarckian", "fixed_body_lamarckian")


def name_systems(runs: Sequence[Run]) -> None:
    """Names each run's system by its configuration as well as its mode, so that a report may
    compare any number of systems: runs of one mode recorded with different experiments become
    systems of their own, named by the settings in which they differ
    ("darwinian [evolution.environment_schedule=switch]"), and a Lamarckian run that writes back
    only part of what it learned is named by its dial ("lamarckian [evolution.inheritance=fraction,
    evolution.inheritance_amount=0.5]"). Runs of one mode and one experiment keep the mode's name,
    so the paper's systems keep theirs and are compared as before."""
    by_mode: dict[str, list[Run]] = {}
    for run in runs:
        by_mode.setdefault(run.mode, []).append(run)
    for mode, group in by_mode.items():
        flats = [flat_settings(run.config) for run in group]
        keys = sorted(set().union(*flats) - set(INHERITANCE_KEYS))
        differing = [k for k in keys if len({repr(f.get(k)) for f in flats}) > 1]
        for run, flat in zip(group, flats):
            shown = {k: flat.get(k) for k in differing}
            amount = flat.get("evolution.inheritance_amount", 1.0)
            if mode in LAMARCKIAN_MODES and amount != 1.0:
                shown["evolution.inheritance"] = flat.get("evolution.inheritance", "fraction")
                shown["evolution.inheritance_amount"] = amount
            if shown:
                run.mode = mode + " [" + ", ".join(f"{k}={v}" for k, v in sorted(shown.items())) + "]"


def system_of(mode: str, config: dict) -> str:
    """The system a run belongs to. Bags of the single fixed-body mode of earlier versions
    name their inheritance in evolution.fixed_body_lamarckian (default true)."""
    if not mode:
        return "unknown"
    if mode == "fixed_body":
        evolution = (config or {}).get("evolution", {}) if isinstance(config, dict) else {}
        lamarckian = evolution.get("fixed_body_lamarckian", True)
        return "fixed_body_lamarckian" if lamarckian else "fixed_body_darwinian"
    return mode

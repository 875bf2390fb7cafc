#!/usr/bin/env python3
"""Write synthetic evolution bags with the real lamarck_msgs types, for developing and
testing report.py without running a simulation.

    make_test_bags.py --out DIR [--runs 2] [--population 8] [--offspring 4]
                      [--generations 5] [--seed 1]
                      [--systems lamarckian darwinian fixed_body_lamarckian fixed_body_darwinian]
                      [--no-effect] [--trait-shift TRAIT=VALUE ...] [--gain G] [--no-twins]
                      [--no-motions]

Writes DIR/<mode>_<run>.bag. The numbers come from a small seeded model, not from physics:
each body has a learning potential (the fitness that learning adds) and a number of hinges
(none: not learned, fitness 0); a Lamarckian newborn starts from a share of its parents'
learned fitness, a Darwinian one only from its parents' inherited fitness; fixed-body runs
copy a parent's body unchanged. Parents are chosen by binary tournament and the best
`population` of parents and offspring survive. Effects can be planted or taken away, to test
the report's findings: `--no-effect` makes Lamarckian newborns start as Darwinian ones do (the
two systems then differ only by chance), `--trait-shift branching=0.3` adds 0.3 to a trait of
every Lamarckian body, `--gain 0.05` makes the inheritance gain of every newborn with a twin
(generation 1 on, a body with hinges) 0.05 on average (default 0: no gain, only noise; its twin's
fitness is fitness before learning minus the gain for a Lamarckian newborn, plus it for a
Darwinian one). Messages are written in the evolver's layout:
RunInfo first, then per generation its individuals (in a shuffled completion order) and its
Generation record.
"""

import argparse
import math
import random
from dataclasses import dataclass, field
from pathlib import Path

import rosbag
import yaml
from genpy import Time
from geometry_msgs.msg import Point
from lamarck_msgs.msg import (CpgWeights, Generation, Individual, Module, MorphologicalTraits, Motion,
                              RecordedMotion, RobotBody, RunInfo, Trajectory)

MODES = ("lamarckian", "darwinian", "fixed_body_lamarckian", "fixed_body_darwinian")
TARGETS = [[1.0, -1.0], [0.0, -2.0]]
SAMPLE_RATE = 5.0
MOTION_RATE = 25.0                 # recording.motion_rate of the evolver's default
GRID_SIZE = 3
GAIN_NOISE = 0.05                  # sd of a newborn's inheritance gain about the planted mean
CORE_SLOT_CELLS = ((1, 0), (0, -1), (-1, 0), (0, 1))   # core slots front, right, back, left
# The order of MorphologicalTraits (and of lamarck_report.morphology.TRAITS).
TRAIT_NAMES = ("branching", "limbs", "length_of_limbs", "coverage", "joints", "proportion", "size",
               "symmetry")


@dataclass
class Settings:
    population: int = 8
    offspring: int = 4
    generations: int = 5          # completed generations, the initial one included
    revde_population: int = 10
    revde_iterations: int = 3
    samples: int = 20             # trajectory samples per robot
    motions: bool = True          # record each individual's motion (off: a bag of before motions were)
    # The planted effects: Lamarckian newborns start from their parents' learned fitness (off:
    # from their inherited fitness, as Darwinian ones), and shifts added to Lamarckian traits.
    lamarckian_advantage: bool = True
    trait_shift: dict = field(default_factory=dict)
    # The inheritance twin of each newborn of generation 1 on with hinges, and its planted mean gain.
    twins: bool = True
    gain: float = 0.0

    @property
    def evaluations_per_learning(self):
        return self.revde_population + (self.revde_iterations - 1) * 3 * self.revde_population


@dataclass
class Robot:
    id: int
    generation: int
    parents: tuple
    hinges: int
    potential: float
    fitness_before: float
    fitness_after: float = 0.0
    evaluations: int = 0
    heading: float = 0.0
    traits: tuple = ()            # the eight traits, synthetic but tied to the body
    lamarckian: bool = False      # its learned change is written back (written_back 1)
    tree_distance: int = -1       # to the fitter parent; -1 without parents
    fitness_twin: float = None    # the inheritance twin's fitness; None without a twin
    inheritance_gain: float = None  # fitness with the brain parent's learned change minus without


@dataclass
class RunTruth:
    """What a run's bag should say, for checking the report against."""
    mode: str
    seed: int
    bag: str
    robots: dict = field(default_factory=dict)              # id -> Robot
    populations: list = field(default_factory=list)         # ids after selection, per generation
    evaluations: list = field(default_factory=list)         # cumulative, per generation
    wall_seconds: list = field(default_factory=list)        # cumulative, per generation

    def final_population_fitness(self):
        return [self.robots[i].fitness_after for i in self.populations[-1]]

    def newborns(self):
        return [self.robots[i] for i in sorted(self.robots)]


def config_yaml(settings, mode):
    config = {
        "mode": mode,
        "task": {"duration": settings.samples / SAMPLE_RATE, "sample_rate": SAMPLE_RATE,
                 "targets": TARGETS, "target_tolerance": 0.1, "path_penalty": 0.1},
        "revde": {"population": settings.revde_population,
                  "iterations": settings.revde_iterations},
        "evolution": {"population": settings.population, "offspring": settings.offspring,
                      "generations": settings.generations},
    }
    return yaml.safe_dump(config, sort_keys=False)


def synthetic_traits(rng, hinges, mode="", settings=None):
    """Eight traits in the order of TRAIT_NAMES: size and joints follow the body (a core with
    `hinges` hinges), the others are random in [0, 1]; a Lamarckian body gets the planted
    shifts of `settings.trait_shift` on top."""
    modules = 1 + hinges
    traits = [rng.random(), rng.random(), rng.random(), rng.random(), hinges / modules,
              rng.random(), float(modules), rng.random()]
    if mode == "lamarckian" and settings is not None:
        for name, shift in settings.trait_shift.items():
            traits[TRAIT_NAMES.index(name)] += shift
    return tuple(traits)


def random_robot(rng, robot_id, mode="", settings=None):
    hinges = 0 if rng.random() < 0.1 else rng.randint(1, 4)
    return Robot(id=robot_id, generation=0, parents=(), hinges=hinges,
                 potential=rng.uniform(0.2, 1.0), fitness_before=abs(rng.gauss(0.0, 0.1)),
                 traits=synthetic_traits(rng, hinges, mode, settings))


def child_robot(rng, mode, robot_id, generation, first, second, settings=None):
    """A newborn of two parents, before learning."""
    if mode.startswith("fixed_body"):
        hinges, potential = first.hinges, first.potential
    else:
        hinges = max(0, min(4, first.hinges + rng.choice((-1, 0, 0, 1))))
        potential = max(0.05, (first.potential + second.potential) / 2 + rng.gauss(0.0, 0.1))
    advantage = settings is None or settings.lamarckian_advantage
    if mode in ("lamarckian", "fixed_body_lamarckian") and advantage:
        start = 0.6 * (first.fitness_after + second.fitness_after) / 2
    else:
        start = 0.9 * (first.fitness_before + second.fitness_before) / 2
    fitter = second if second.fitness_after > first.fitness_after else first
    return Robot(id=robot_id, generation=generation, parents=(first.id, second.id),
                 hinges=hinges, potential=potential,
                 fitness_before=max(0.0, start + rng.gauss(0.0, 0.05)),
                 traits=synthetic_traits(rng, hinges, mode, settings),
                 tree_distance=abs(hinges - fitter.hinges))


def learn(rng, robot, mode, settings):
    """What the learner would report: a body without hinges is not learned (fitness 0)."""
    if robot.hinges == 0:
        robot.fitness_before = robot.fitness_after = 0.0
        return
    scale = 0.15 if mode.startswith("fixed_body") else 1.0
    robot.fitness_after = robot.fitness_before + scale * robot.potential * rng.uniform(0.5, 1.0)
    robot.evaluations = settings.evaluations_per_learning
    robot.heading = rng.gauss(-0.8, 0.4)


def add_twin(rng, robot, mode, settings):
    """The newborn's inheritance twin: the gain is drawn about settings.gain (from its own
    generator, so that the bags' other numbers stay those of a seed without twins); a Lamarckian
    newborn carries the learned change, its twin not, and a Darwinian one the other way round."""
    if not settings.twins or robot.generation == 0 or robot.hinges == 0:
        return
    gain = settings.gain + rng.gauss(0.0, GAIN_NOISE)
    lamarckian = mode in ("lamarckian", "fixed_body_lamarckian")
    robot.inheritance_gain = gain
    robot.fitness_twin = robot.fitness_before - gain if lamarckian else robot.fitness_before + gain


def tournament(rng, robots):
    a, b = rng.sample(robots, 2)
    return a if (a.fitness_after, -a.id) >= (b.fitness_after, -b.id) else b


def select(robots, size):
    return sorted(robots, key=lambda r: (-r.fitness_after, r.id))[:size]


def body_message(robot):
    modules = [Module(type=Module.CORE, rotation=0, parent=-1, slot=0, grid=[0, 0, 0])]
    for slot in range(robot.hinges):
        x, y = CORE_SLOT_CELLS[slot]
        modules.append(Module(type=Module.HINGE, rotation=slot % 2, parent=0, slot=slot,
                              grid=[x, y, 0]))
    return RobotBody(modules=modules)


def path_states(rng, robot, settings):
    """A wandering path from the origin whose length grows with the fitness: (times, states), one
    state (the free joint, then the hinge angles) per sample at SAMPLE_RATE."""
    times, states = [], []
    x = y = 0.0
    step = 2.0 * robot.fitness_after / max(1, settings.samples - 1)
    heading = robot.heading
    for k in range(settings.samples):
        if k:
            heading += rng.gauss(0.0, 0.15)
            x += step * math.cos(heading)
            y += step * math.sin(heading)
        times.append(k / SAMPLE_RATE)
        states.append([x, y, 0.03, 1.0, 0.0, 0.0, 0.0] + [0.0] * robot.hinges)
    return times, states


def trajectory_message(times, states):
    return Trajectory(time=times, core=[Point(x=s[0], y=s[1], z=s[2]) for s in states])


def motion_message(robot_id, times, states):
    """The individual's whole state at MOTION_RATE over its path's span: the path's states
    linearly interpolated (the synthetic robot turns only about z, so its quaternion stays the
    identity)."""
    count = int(round((times[-1] - times[0]) * MOTION_RATE)) + 1
    qpos, motion_times = [], []
    for k in range(count):
        t = times[0] + k / MOTION_RATE
        i = min(int(t * SAMPLE_RATE), len(times) - 2) if len(times) > 1 else 0
        share = (t - times[i]) * SAMPLE_RATE if len(times) > 1 else 0.0
        a, b = states[i], states[min(i + 1, len(states) - 1)]
        qpos += [u + share * (w - u) for u, w in zip(a, b)]
        motion_times.append(t)
    return RecordedMotion(id=robot_id, motion=Motion(rate=MOTION_RATE, time=motion_times,
                                                     qpos_width=len(states[0]), qpos=qpos))


def individual_message(rng, robot, settings):
    """The robot's Individual message and its motion (drawn in the order of earlier versions of
    this script, so that a seed gives the same bags)."""
    weights = [rng.uniform(-1, 1) for _ in range(robot.hinges)]
    learned = [w + rng.gauss(0, 0.2) for w in weights] if robot.hinges else []
    curve = [robot.fitness_before + (robot.fitness_after - robot.fitness_before) * (i + 1)
             / settings.revde_iterations for i in range(settings.revde_iterations)]
    genotype = [rng.uniform(-1, 1) for _ in range((GRID_SIZE ** 2 - 1) * 14)]
    times, states = path_states(rng, robot, settings)
    message = Individual(
        id=robot.id, generation=robot.generation, parent_ids=list(robot.parents),
        brain_grid_size=GRID_SIZE, brain_genotype=genotype,
        body=body_message(robot), inherited=CpgWeights(weights=weights),
        learned=CpgWeights(weights=learned), was_learned=robot.hinges > 0,
        fitness_before=robot.fitness_before, fitness_after=robot.fitness_after,
        evaluations=robot.evaluations, learning_curve=curve if robot.hinges else [],
        trajectory=trajectory_message(times, states),
        traits=MorphologicalTraits(*robot.traits), tree_distance_to_parent=robot.tree_distance,
        written_back=1.0 if robot.lamarckian else 0.0, has_twin=robot.fitness_twin is not None,
        fitness_twin=robot.fitness_twin or 0.0, inheritance_gain=robot.inheritance_gain or 0.0)
    return message, motion_message(robot.id, times, states)


def diversity(population):
    """The stand-in for the mean pairwise tree edit distance: bodies differ by their hinges."""
    pairs = [(a, b) for i, a in enumerate(population) for b in population[i + 1:]]
    return sum(abs(a.hinges - b.hinges) for a, b in pairs) / len(pairs) if pairs else 0.0


def generation_message(index, population, offspring, evaluations, wall_seconds):
    fitness = sorted(r.fitness_after for r in population)
    middle = len(fitness) // 2
    median = fitness[middle] if len(fitness) % 2 else (fitness[middle - 1] + fitness[middle]) / 2
    return Generation(
        index=index, population=[r.id for r in population], offspring=[r.id for r in offspring],
        best_fitness=fitness[-1], mean_fitness=sum(fitness) / len(fitness), median_fitness=median,
        mean_fitness_before=sum(r.fitness_before for r in offspring) / len(offspring),
        mean_learning_delta=sum(r.fitness_after - r.fitness_before for r in offspring)
        / len(offspring),
        evaluations=evaluations, wall_seconds=wall_seconds, diversity=diversity(population))


def write_run(path, mode, seed, settings, duplicate=False):
    """Write one run's bag; return its RunTruth. With `duplicate`, one individual is
    recorded a second time (identical), as a resumed run may do."""
    rng = random.Random(f"{mode}-{seed}")
    twin_rng = random.Random(f"twin-{mode}-{seed}")
    truth = RunTruth(mode=mode, seed=seed, bag=str(path))
    clock = [0]

    def stamp():
        clock[0] += 1
        return Time(1000 + clock[0])

    speed = rng.uniform(150.0, 250.0)     # evaluations per wall second
    evaluations, population, next_id = 0, [], 0
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/lamarck/run_info", RunInfo(mode=mode, seed=seed,
                                               config_yaml=config_yaml(settings, mode),
                                               started="2026-01-01T00:00:00Z"), stamp())
        for index in range(settings.generations):
            if index == 0:
                born = [random_robot(rng, i, mode, settings) for i in range(settings.population)]
            else:
                born = [child_robot(rng, mode, next_id + k, index, tournament(rng, population),
                                    tournament(rng, population), settings)
                        for k in range(settings.offspring)]
            next_id += len(born)
            messages = []
            for robot in born:
                learn(rng, robot, mode, settings)
                add_twin(twin_rng, robot, mode, settings)
                robot.lamarckian = mode in ("lamarckian", "fixed_body_lamarckian")
                truth.robots[robot.id] = robot
                messages.append(individual_message(rng, robot, settings))
            rng.shuffle(messages)                     # completion order, not id order
            for message, motion in messages:
                if settings.motions:  # the evolver writes an individual's motion just before it
                    bag.write("/lamarck/motions", motion, stamp())
                bag.write("/lamarck/individuals", message, stamp())
            population = select(population + born, settings.population)
            evaluations += sum(r.evaluations for r in born)
            wall = evaluations / speed
            truth.populations.append([r.id for r in population])
            truth.evaluations.append(evaluations)
            truth.wall_seconds.append(wall)
            bag.write("/lamarck/generations",
                      generation_message(index, population, born, evaluations, wall), stamp())
            if duplicate and index == 1:
                bag.write("/lamarck/individuals", messages[0][0], stamp())
    return truth


def make_bags(out_dir, runs=2, systems=MODES, seed=1, settings=None, duplicate_first=False):
    """Write runs x systems bags into out_dir; return their RunTruths."""
    settings = settings or Settings()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    truths = []
    for mode in systems:
        for run in range(runs):
            path = out_dir / f"{mode}_{run}.bag"
            truths.append(write_run(path, mode, seed + run, settings,
                                    duplicate=duplicate_first and run == 0))
    return truths


def main():
    parser = argparse.ArgumentParser(description="Write synthetic evolution bags.")
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--runs", type=int, default=2, help="runs per system")
    parser.add_argument("--systems", nargs="+", default=list(MODES), choices=MODES)
    parser.add_argument("--seed", type=int, default=1, help="seed of the first run")
    parser.add_argument("--population", type=int, default=Settings.population)
    parser.add_argument("--offspring", type=int, default=Settings.offspring)
    parser.add_argument("--generations", type=int, default=Settings.generations)
    parser.add_argument("--samples", type=int, default=Settings.samples)
    parser.add_argument("--gain", type=float, default=0.0,
                        help="the planted mean inheritance gain of the newborns with a twin (default 0)")
    parser.add_argument("--no-twins", action="store_true", help="record no inheritance twins (a bag from before them)")
    parser.add_argument("--no-motions", action="store_true", help="record no motions (a bag of an early version)")
    parser.add_argument("--duplicate", action="store_true",
                        help="record one individual twice in each system's first run")
    parser.add_argument("--no-effect", action="store_true",
                        help="Lamarckian newborns start as Darwinian ones: no planted advantage")
    parser.add_argument("--trait-shift", nargs="+", default=[], metavar="TRAIT=VALUE",
                        help="add VALUE to TRAIT of every Lamarckian body, e.g. branching=0.3")
    args = parser.parse_args()
    if args.population < 2 or args.offspring < 1 or args.generations < 1:
        parser.error("need --population >= 2, --offspring >= 1, --generations >= 1")
    shifts = {}
    for item in args.trait_shift:
        name, _, value = item.partition("=")
        if name not in TRAIT_NAMES:
            parser.error(f"--trait-shift: unknown trait '{name}' (one of {', '.join(TRAIT_NAMES)})")
        try:
            shifts[name] = float(value)
        except ValueError:
            parser.error(f"--trait-shift: '{item}' is not TRAIT=NUMBER")
    settings = Settings(population=args.population, offspring=args.offspring,
                        generations=args.generations, samples=args.samples,
                        lamarckian_advantage=not args.no_effect, trait_shift=shifts, motions=not args.no_motions,
                        twins=not args.no_twins, gain=args.gain)
    for truth in make_bags(args.out, args.runs, args.systems, args.seed, settings,
                           args.duplicate):
        print(truth.bag)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Exports an individual of a run's bag as a robot file that `evaluate`, `learn`, `watch` and
`render` read: its body and its learned brain (or, with --inherited, the brain it was born with).

    export_robot.py RUN.bag (ID | --best) --out ROBOT.yaml [--inherited] [--config-out CONFIG.yaml]

--best takes the fittest member of the last recorded generation. --config-out writes the run's
recorded configuration, with which `rosrun lamarck_sim evaluate ROBOT.yaml --config CONFIG.yaml`
reproduces the recorded fitness (simulation is deterministic). Prints the individual's id,
generation and fitness.
"""
import argparse
import sys
from pathlib import Path

import rosbag

# The report's package sits beside this script (also when it runs through rosrun's relay).
sys.path.insert(0, str(Path(__file__).resolve().parent))
from lamarck_report.robot_files import write_robot_file  # noqa: E402


def read_bag(path):
    info, individuals, last_generation = None, {}, None
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(
                topics=["/lamarck/run_info", "/lamarck/individuals", "/lamarck/generations"]):
            if topic == "/lamarck/run_info":
                info = msg
            elif topic == "/lamarck/individuals":
                individuals.setdefault(msg.id, msg)
            elif last_generation is None or msg.index >= last_generation.index:
                last_generation = msg
    return info, individuals, last_generation


def main(argv=None):
    parser = argparse.ArgumentParser(description="Export an individual of a run's bag as a robot file.")
    parser.add_argument("bag")
    parser.add_argument("id", nargs="?", type=int, help="the individual's id")
    parser.add_argument("--best", action="store_true", help="the fittest member of the last generation")
    parser.add_argument("--out", required=True, help="robot file to write")
    parser.add_argument("--inherited", action="store_true", help="the brain at birth instead of the learned one")
    parser.add_argument("--config-out", help="also write the run's recorded configuration here")
    args = parser.parse_args(argv)
    if (args.id is None) == (not args.best):
        parser.error("give either an individual's id or --best")
    try:
        info, individuals, last = read_bag(args.bag)
    except Exception as error:  # rosbag raises unrelated types for unreadable files
        print(f"export_robot: cannot read {args.bag}: {error}", file=sys.stderr)
        return 1
    if info is None:
        print(f"export_robot: {args.bag} holds no run information; not a run of this suite", file=sys.stderr)
        return 1
    if args.best:
        members = [individuals[i] for i in (last.population if last else []) if i in individuals]
        if not members:
            print(f"export_robot: {args.bag} records no completed generation", file=sys.stderr)
            return 1
        individual = max(members, key=lambda m: (m.fitness_after, -m.id))
    else:
        individual = individuals.get(args.id)
        if individual is None:
            print(f"export_robot: {args.bag} holds no individual {args.id} (ids 0 to {max(individuals, default=-1)})",
                  file=sys.stderr)
            return 1
    body = [(m.type, m.rotation, m.parent, m.slot) for m in individual.body.modules]
    weights = individual.inherited.weights if args.inherited else individual.learned.weights
    write_robot_file(args.out, f"individual_{individual.id}", body, weights)
    if args.config_out:
        with open(args.config_out, "w") as stream:
            stream.write(info.config_yaml)
    fitness = individual.fitness_before if args.inherited else individual.fitness_after
    print(f"individual {individual.id}, generation {individual.generation}, "
          f"fitness {'before' if args.inherited else 'after'} learning {fitness:.6g}: {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

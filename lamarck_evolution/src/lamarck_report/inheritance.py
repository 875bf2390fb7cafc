"""Inheritance at birth: the newborn and the parent that gave it its brain. Per system, the share
of newborns whose developed body is their brain parent's, their tree edit distance to it, and the
inheritance gain of the newborns with their brain parent's body against the others' (each a mean
over runs with its 95% t interval: one value per run)."""

from __future__ import annotations

import json
import math
import shutil
import subprocess
from typing import TYPE_CHECKING, Optional

from .endpoints import has_twin, later_newborns
from .stats import mean_ci, mean_or_nan

if TYPE_CHECKING:
    from .runs import Notes, Robot, Run
    from .stats import System


def brain_parent(run: Run, robot: Robot, rule: str) -> Optional[Robot]:
    """The parent whose brain genotype a newborn inherited: the fitter of its two parents by
    fitness before or after learning (evolution.brain_parent), ties to the first, as the
    evolver chooses it. None without two known parents."""
    parents = [run.robots.get(p) for p in robot.parent_ids]
    if len(parents) != 2 or None in parents:
        return None
    first, second = parents
    if rule == "after_learning":
        return second if second.fitness_after > first.fitness_after else first
    return second if second.fitness_before > first.fitness_before else first


def fitter_after(run: Run, robot: Robot) -> Optional[Robot]:
    first, second = (run.robots[p] for p in robot.parent_ids)
    return second if second.fitness_after > first.fitness_after else first


def tree_distances(run: Run, pairs: list[tuple[int, int]], notes: Notes) -> list[float]:
    """Tree edit distances of (child, parent) pairs whose distance the bag does not hold, from
    the core's code (body_measures); NaN for each when it cannot run."""
    if not pairs:
        return []
    rosrun = shutil.which("rosrun")
    failure = "no rosrun"
    if rosrun:
        ids = {i for pair in pairs for i in pair}
        request = {"bodies": {str(i): [list(m) for m in run.robots[i].body] for i in ids},
                   "pairs": [list(pair) for pair in pairs], "populations": []}
        try:
            result = subprocess.run([rosrun, "lamarck_evolution", "body_measures"], input=json.dumps(request),
                                    capture_output=True, text=True, timeout=600)
            if result.returncode == 0:
                return [float(d) for d in json.loads(result.stdout)["distances"]]
            failure = (result.stderr or result.stdout).strip()[-300:]
        except (OSError, subprocess.TimeoutExpired, ValueError, KeyError) as error:
            failure = str(error)
    notes.add(f"{run.bag}: tree distances to the brain parent not computed ({failure})")
    return [math.nan] * len(pairs)


def inheritance_of_run(run: Run, notes: Notes) -> dict:
    """The run's share of newborns with their brain parent's body, mean tree distance to it, and
    mean inheritance gain of the newborns with (same) and without (other) that body."""
    evolution = run.config.get("evolution", {}) if isinstance(run.config, dict) else {}
    rule = evolution.get("brain_parent", "before_learning")
    same, distances, pending, gains = [], {}, [], {True: [], False: []}
    for robot in later_newborns(run):
        parent = brain_parent(run, robot, rule)
        if parent is None:
            continue
        equal = robot.body == parent.body
        same.append(equal)
        if has_twin(robot):
            gains[equal].append(robot.inheritance_gain)
        if equal:
            distances[robot.id] = 0.0
        elif parent is fitter_after(run, robot) and robot.tree_distance is not None:
            distances[robot.id] = float(robot.tree_distance)   # the bag's, to the same parent
        else:
            pending.append((robot.id, parent.id))
    for (child, _), distance in zip(pending, tree_distances(run, pending, notes)):
        distances[child] = distance
    return {"share": mean_or_nan([float(s) for s in same]), "distance": mean_or_nan(list(distances.values())),
            "newborns": len(same), "gain_same": mean_or_nan(gains[True]), "gain_other": mean_or_nan(gains[False])}


def inheritance(systems: dict[str, System], notes: Notes) -> dict:
    result = {}
    for name, system in systems.items():
        per_run = [inheritance_of_run(run, notes) for run in system.runs]
        column = {key: [r[key] for r in per_run] for key in ("share", "distance", "gain_same", "gain_other")}
        share_mean, share_ci, runs = mean_ci(column["share"])
        distance_mean, distance_ci, _ = mean_ci(column["distance"])
        entry = {"runs": runs, "newborns": sum(r["newborns"] for r in per_run), "same_body_share": share_mean,
                 "same_body_share_ci": share_ci, "same_body_share_per_run": column["share"],
                 "tree_distance": distance_mean, "tree_distance_ci": distance_ci,
                 "tree_distance_per_run": column["distance"]}
        for key in ("gain_same", "gain_other"):
            mean, half, count = mean_ci(column[key])
            name_of = "gain_same_body" if key == "gain_same" else "gain_other_body"
            entry.update({name_of: mean, name_of + "_ci": half, name_of + "_runs": count,
                          name_of + "_per_run": column[key]})
        result[name] = entry
    return result

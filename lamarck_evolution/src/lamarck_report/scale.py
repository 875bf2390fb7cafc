"""The fitness scale of a run's task, from its recorded configuration: what a fitness value
means in metres.

The point-navigation fitness (the core's point_navigation.cpp): for each target reached in
order, the distance from the previous waypoint (the start, then each target) to it; towards the
next target not reached, the distance gained on it; minus task.path_penalty times the length of
the path walked (the path after the last target is not counted). A target is reached when the
core is within task.target_tolerance of it in x and in y. So standing still scores 0, walking
away scores below 0, and reaching every target along the straight lines through their centres
scores (1 - path_penalty) times the length of those lines."""

from __future__ import annotations

import math
from typing import Optional, Sequence

import numpy as np
from scipy.optimize import minimize

START = (0.0, 0.0)  # the core starts at the origin (the fitness's first waypoint)


def polyline_length(points: Sequence[Sequence[float]]) -> float:
    points = np.asarray(points, dtype=float).reshape(-1, 2)
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum()) if len(points) > 1 else 0.0


def shortest_reaching_path(targets: Sequence[Sequence[float]], tolerance: float) -> float:
    """The shortest path from the start that enters each target's tolerance box in order (a convex
    problem: one waypoint per box, bounded to it)."""
    centres = np.asarray(targets, dtype=float).reshape(-1, 2)

    def length(flat: np.ndarray) -> float:
        return polyline_length(np.vstack([START, flat.reshape(-1, 2)]))

    bounds = [(c - tolerance, c + tolerance) for centre in centres for c in centre]
    result = minimize(length, centres.ravel(), bounds=bounds, method="L-BFGS-B")
    return float(min(result.fun, length(centres.ravel())))


def fitness_scale(task: dict) -> Optional[dict]:
    """The scale of a task (task.targets, task.target_tolerance, task.path_penalty); None when
    the configuration lacks one of them."""
    try:
        targets = [[float(v) for v in (t.values() if isinstance(t, dict) else t)] for t in task["targets"]]
        tolerance = float(task["target_tolerance"])
        penalty = float(task["path_penalty"])
    except (KeyError, TypeError, ValueError):
        return None
    if not targets or any(len(t) != 2 for t in targets):
        return None
    through_centres = polyline_length([START, *targets])
    shortest = shortest_reaching_path(targets, tolerance)
    return {"targets": targets, "target_tolerance": tolerance, "path_penalty": penalty,
            "distance_through_centres": through_centres,
            "all_targets_through_centres": (1.0 - penalty) * through_centres,
            "shortest_reaching_path": shortest,
            "all_targets_at_most": through_centres - penalty * shortest,
            "first_target": (1.0 - penalty) * math.hypot(targets[0][0] - START[0], targets[0][1] - START[1])}


def scale_text(scale: Optional[dict]) -> str:
    """The scale in words, for the page."""
    if scale is None:
        return ("The fitness scale is not known: the recorded configuration lacks task.targets, "
                "task.target_tolerance or task.path_penalty.")
    n = len(scale["targets"])
    both = "both targets" if n == 2 else f"all {n} targets"
    return (f"Fitness is in metres: the distance covered towards the targets, in order, minus "
            f"{scale['path_penalty']:g} × the length of the path walked. Standing still scores 0 and walking "
            f"away scores below 0; reaching the first target along the straight line scores "
            f"{scale['first_target']:.3f}, and {both} along the straight lines through their centres "
            f"({scale['distance_through_centres']:.3f} m) {scale['all_targets_through_centres']:.3f}. A target "
            f"counts as reached within {scale['target_tolerance']:g} m of it in x and y, so a path that cuts "
            f"its corners ({scale['shortest_reaching_path']:.3f} m) can score up to "
            f"{scale['all_targets_at_most']:.3f}.")

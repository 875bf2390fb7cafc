"""Pictures of the best robots, rendered from their own MuJoCo models, and the renderer's plumbing
that the videos (video.py) share.

Both use `rosrun lamarck_sim render` (MuJoCo's renderer, offscreen), under `xvfb-run` when
there is no display."""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Optional

import matplotlib.image as mpimg
import yaml

from .captions import join, run_counts, runs_text
from .figures import Figure, best_final, save, task_targets
from .plotting import plt
from .robot_files import write_robot_file

if TYPE_CHECKING:
    from .runs import Notes, Robot, Run
    from .stats import System

BEST_PICTURES = 5
RENDER_TIMEOUT = 600


def has_body(robot: Robot) -> bool:
    return bool(robot.body)


def render_command() -> Optional[list[str]]:
    """The command line that runs the renderer, or None when it cannot run here."""
    rosrun = shutil.which("rosrun")
    if rosrun is None:
        return None
    command = [rosrun, "lamarck_sim", "render"]
    try:
        probe = subprocess.run(command + ["--help"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired):
        return None
    if probe.returncode != 0:
        return None
    if not os.environ.get("DISPLAY"):
        xvfb = shutil.which("xvfb-run")
        if xvfb is None:
            return None
        command = [xvfb, "-a"] + command
    return command


def robot_file(robot: Robot, path: Path) -> None:
    """Write a robot file of the robot's body and learned brain."""
    write_robot_file(path, f"robot_{robot.id}", robot.body, robot.learned)


def robot_environment(run: Run, robot: Robot) -> Optional[dict]:
    """The ground the robot lived on: the section environment, or, under a schedule, the world
    its generation's record names (docs/environments.md); None for the flat floor of older bags."""
    config = run.config if isinstance(run.config, dict) else {}
    evolution = config.get("evolution") if isinstance(config.get("evolution"), dict) else {}
    environments = evolution.get("environments") or []
    if evolution.get("environment_schedule", "static") == "static" or not environments:
        environment = config.get("environment")
        return environment if isinstance(environment, dict) else None
    record = next((g for g in run.generations if g.index == robot.generation), None)
    index = record.environment if record is not None else 0
    return environments[index] if 0 <= index < len(environments) else None


def config_file(run: Run, robot: Robot, path: Path) -> None:
    """What a picture needs of the run: the module geometry and the ground the robot lived on
    (mass and the robot's friction do not show)."""
    config = {}
    geometry = run.config.get("robot") if isinstance(run.config, dict) else None
    if isinstance(geometry, dict):
        config["robot"] = geometry
    environment = robot_environment(run, robot)
    if environment is not None:
        config["environment"] = environment
    path.write_text(yaml.safe_dump(config, sort_keys=False))


def targets_argument(run: Run, notes: Notes) -> str:
    targets = task_targets(run.config, notes, run.bag)
    return ",".join(f"{x:.6g},{y:.6g}" for x, y in targets)


def plot_best_robots(systems: list[System], out: Path, notes: Notes) -> Optional[Figure]:
    command = render_command()
    if command is None:
        notes.add("pictures of the best robots skipped: no renderer (rosrun lamarck_sim render), or neither a "
                  "display nor xvfb-run")
        return None
    chosen = [(s, best_final(s, BEST_PICTURES, has_body)) for s in systems]
    chosen = [(s, best) for s, best in chosen if best]
    if not chosen:
        return None
    pictures_dir = out / "robots"
    pictures_dir.mkdir(exist_ok=True)
    grid = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for system, best in chosen:
            row = []
            for rank, (run, robot) in enumerate(best, start=1):
                name = f"{system.name}_{rank}.png"
                robot_path, config_path = tmp / f"{system.name}_{rank}.yaml", tmp / f"{system.name}_{rank}_config.yaml"
                robot_file(robot, robot_path)
                config_file(run, robot, config_path)
                result = subprocess.run(command + [str(robot_path), "--config", str(config_path), "--out",
                                                   str(pictures_dir / name), "--width", "480", "--height", "360"],
                                        capture_output=True, text=True, timeout=RENDER_TIMEOUT)
                if result.returncode != 0:
                    said = (result.stderr.strip() or result.stdout.strip())[-300:]
                    notes.add(f"render of {system.name} robot {robot.id} failed: {said}")
                    continue
                row.append((robot, pictures_dir / name))
            if row:
                grid.append((system, row))
    if not grid:
        return None
    columns = max(len(row) for _, row in grid)
    fig, axes = plt.subplots(len(grid), columns, figsize=(3.2 * columns, 2.7 * len(grid)), squeeze=False)
    for r, (system, row) in enumerate(grid):
        for c in range(columns):
            ax = axes[r][c]
            ax.axis("off")
            if c < len(row):
                robot, picture = row[c]
                ax.imshow(mpimg.imread(str(picture)))
                ax.set_title(f"{system.name} #{c + 1}: id {robot.id}\nfitness {robot.fitness_after:.3f}",
                             fontsize=8, color=system.color)
    bands = save(fig, out, "best_robots.png")
    shown = [system for system, _ in grid]
    return Figure("best_robots.png", "The best robots of each system",
                  join(f"The {BEST_PICTURES} fittest robots of each system's final populations (all runs "
                       "pooled), rendered by MuJoCo from the model they were simulated with, in their "
                       "starting pose; the single pictures are in robots/.", runs_text(shown)),
                  bands, run_counts(shown))

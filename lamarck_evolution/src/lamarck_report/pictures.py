"""Pictures of the best robots, rendered from their own MuJoCo models, and a video of the best
robot of each system walking its recorded path.

Both use `rosrun lamarck_sim render` (MuJoCo's renderer, offscreen), under `xvfb-run` when
there is no display. The video is drawn from the states recorded in the bag at the sample rate,
interpolated to the frame rate: nothing is simulated again."""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Optional

import matplotlib.image as mpimg
import numpy as np
import yaml

from .figures import Figure, best_final, save, task_targets
from .plotting import plt
from .robot_files import write_robot_file

if TYPE_CHECKING:
    from .runs import Notes, Robot, Run
    from .stats import System

BEST_PICTURES = 5
VIDEO_FPS = 25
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


def config_file(run: Run, path: Path) -> None:
    """The run's module geometry: all a picture needs (mass and friction do not show)."""
    robot = run.config.get("robot") if isinstance(run.config, dict) else None
    path.write_text(yaml.safe_dump({"robot": robot} if isinstance(robot, dict) else {}, sort_keys=False))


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
                config_file(run, config_path)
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
    save(fig, out, "best_robots.png")
    return Figure("best_robots.png", "The best robots of each system",
                  f"The {BEST_PICTURES} fittest robots of each system's final populations (all runs "
                  "pooled), rendered by MuJoCo from the model they were simulated with, in their "
                  "starting pose; the single pictures are in robots/.")


def interpolated_states(times: np.ndarray, qpos: Optional[np.ndarray], fps: float) -> Optional[np.ndarray]:
    """States at `fps` from samples: positions and hinge angles linearly, the core's
    orientation quaternion by normalised linear interpolation (on the shorter arc)."""
    if qpos is None or len(qpos) < 2:
        return None
    frames = np.arange(times[0], times[-1] + 1e-9, 1.0 / fps)
    out = np.empty((len(frames), qpos.shape[1]))
    for k in range(qpos.shape[1]):
        out[:, k] = np.interp(frames, times, qpos[:, k])
    index = np.clip(np.searchsorted(times, frames, side="right") - 1, 0, len(times) - 2)
    share = np.clip((frames - times[index]) / np.maximum(times[index + 1] - times[index], 1e-12), 0.0, 1.0)
    a, b = qpos[index, 3:7], qpos[index + 1, 3:7]
    b = np.where((np.sum(a * b, axis=1) < 0)[:, None], -b, b)
    quaternion = a + share[:, None] * (b - a)
    out[:, 3:7] = quaternion / np.linalg.norm(quaternion, axis=1, keepdims=True)
    return out


def write_video(systems: list[System], out: Path, notes: Notes) -> list[dict]:
    """One MP4 per system of its best robot walking the recorded path; returns the files."""
    command = render_command()
    ffmpeg = shutil.which("ffmpeg")
    if command is None or ffmpeg is None:
        notes.add("video skipped: it needs the renderer (a display or xvfb-run) and ffmpeg")
        return []
    written = []
    for system in systems:
        best = [(run, robot) for run, robot in best_final(system, BEST_PICTURES, has_body)
                if robot.qpos is not None]
        if not best:
            notes.add(f"video of {system.name} skipped: no recorded states in its bags")
            continue
        run, robot = best[0]
        states = interpolated_states(robot.times, robot.qpos, VIDEO_FPS)
        if states is None:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            robot_file(robot, tmp / "robot.yaml")
            config_file(run, tmp / "config.yaml")
            np.savetxt(tmp / "states.csv", states, delimiter=",", fmt="%.9g")
            frames = tmp / "frames"
            frames.mkdir()
            arguments = [str(tmp / "robot.yaml"), "--config", str(tmp / "config.yaml"), "--frames",
                         str(tmp / "states.csv"), "--out-dir", str(frames), "--width", "640", "--height", "480"]
            targets = targets_argument(run, notes)
            if targets:
                arguments += ["--targets", targets]
            result = subprocess.run(command + arguments, capture_output=True, text=True,
                                    timeout=max(RENDER_TIMEOUT, 2 * len(states)))
            if result.returncode != 0:
                notes.add(f"video of {system.name} failed: {result.stderr.strip()[-300:]}")
                continue
            video = out / f"best_{system.name}.mp4"
            encode = subprocess.run([ffmpeg, "-y", "-loglevel", "error", "-framerate", str(VIDEO_FPS), "-i",
                                     str(frames / "frame_%05d.png"), "-pix_fmt", "yuv420p", "-vf",
                                     "pad=ceil(iw/2)*2:ceil(ih/2)*2", str(video)],
                                    capture_output=True, text=True, timeout=RENDER_TIMEOUT)
            if encode.returncode != 0:
                notes.add(f"video of {system.name}: ffmpeg failed: {encode.stderr.strip()[-300:]}")
                continue
            written.append({"system": system.name, "file": video.name, "robot": robot.id,
                            "fitness": robot.fitness_after,
                            "seconds": float(robot.times[-1] - robot.times[0]) if len(robot.times) else math.nan})
    return written

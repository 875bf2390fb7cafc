"""A video of the best robot of each system walking its recorded motion: MuJoCo's picture of
each recorded state (`rosrun lamarck_sim render --frames`, the robot's own model), beside a map
of the core's path so far and the targets, with the simulated clock and the robot's fitness.

The frames are the samples of the individual's recorded motion (RecordedMotion, 25 Hz by
default), one frame each at the motion's rate: nothing is simulated again and nothing is
interpolated. A robot without a recorded motion (bags of versions before motions were recorded,
or recording.motion_rate 0) gets no video, and the report says so."""

from __future__ import annotations

import math
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Optional

import matplotlib.image as mpimg
import numpy as np
from matplotlib.patches import Rectangle

from .figures import best_final, task_settings
from .motions import Motion, read_motions
from .pictures import RENDER_TIMEOUT, config_file, has_body, render_command, robot_file, targets_argument
from .plotting import plt

if TYPE_CHECKING:
    from .runs import Notes, Robot, Run
    from .stats import System

RENDER_SIZE = (640, 480)   # MuJoCo's picture, pixels
MAP_WIDTH = 400            # the map beside it, pixels
DPI = 100
# The colour of the targets in MuJoCo's picture (lamarck_sim's render scene), used on the map too.
TARGET_COLOR = (0.15, 0.35, 0.95)
START_COLOR = "purple"


class FrameComposer:
    """Draws one video frame: MuJoCo's picture on the left, the map on the right, the clock and
    the fitness above. The figure is made once; each frame updates its artists."""

    def __init__(self, run: Run, robot: Robot, system: System, motion: Motion, notes: Notes):
        width, height = RENDER_SIZE[0] + MAP_WIDTH, RENDER_SIZE[1]
        self.fig = plt.figure(figsize=(width / DPI, height / DPI), dpi=DPI)
        self.picture_ax = self.fig.add_axes([0, 0, RENDER_SIZE[0] / width, 1])
        self.picture_ax.axis("off")
        self.picture = self.picture_ax.imshow(np.zeros((RENDER_SIZE[1], RENDER_SIZE[0], 3)))
        self.map_ax = self.fig.add_axes([RENDER_SIZE[0] / width + 0.06, 0.12, MAP_WIDTH / width - 0.08, 0.66])
        path = motion.qpos[:, :2]
        self.path = path
        task = task_settings(run.config)
        tolerance = float(task.get("target_tolerance", 0.1))
        targets = [(float(t[0]), float(t[1])) for t in task.get("targets", [])]
        for k, (x, y) in enumerate(targets, start=1):
            self.map_ax.add_patch(Rectangle((x - tolerance, y - tolerance), 2 * tolerance, 2 * tolerance,
                                            color=TARGET_COLOR, alpha=0.5))
            self.map_ax.annotate(str(k), (x, y), ha="center", va="center", fontsize=8, color="white")
        self.map_ax.plot(path[:, 0], path[:, 1], color="0.8", lw=1)
        self.map_ax.plot(*path[0], "s", color=START_COLOR, ms=6)
        (self.walked,) = self.map_ax.plot([], [], color=system.color, lw=1.5)
        (self.core,) = self.map_ax.plot([], [], "o", color=system.color, mec="black", ms=6)
        points = np.vstack([path] + ([np.array(targets)] if targets else []))
        low, high = points.min(axis=0), points.max(axis=0)
        margin = 0.1 * max(float(np.max(high - low)), 0.5)
        self.map_ax.set_xlim(low[0] - margin, high[0] + margin)
        self.map_ax.set_ylim(low[1] - margin, high[1] + margin)
        self.map_ax.set_aspect("equal", adjustable="datalim")
        self.map_ax.set_xlabel("x (m)", fontsize=8)
        self.map_ax.set_ylabel("y (m)", fontsize=8)
        self.map_ax.tick_params(labelsize=7)
        self.map_ax.grid(alpha=0.3)
        self.map_ax.set_title("core path (grey: all of it)", fontsize=8)
        left = RENDER_SIZE[0] / width + 0.02
        self.fig.text(left, 0.95, f"{system.name}, robot {robot.id} (seed {run.seed})", fontsize=9,
                      color=system.color, weight="bold")
        self.fig.text(left, 0.90, f"fitness {robot.fitness_after:.3f}", fontsize=9)
        self.clock = self.fig.text(left, 0.85, "", fontsize=9, family="monospace")
        self.start_time = float(motion.times[0])
        self.end_time = float(motion.times[-1])

    def draw(self, picture: np.ndarray, index: int, time: float) -> bytes:
        self.picture.set_data(picture[:, :, :3])
        self.walked.set_data(self.path[: index + 1, 0], self.path[: index + 1, 1])
        self.core.set_data([self.path[index, 0]], [self.path[index, 1]])
        self.clock.set_text(f"t = {time - self.start_time:5.2f} s of {self.end_time - self.start_time:.2f} s")
        self.fig.canvas.draw()
        return bytes(np.asarray(self.fig.canvas.buffer_rgba()))

    def size(self) -> tuple[int, int]:
        width, height = self.fig.canvas.get_width_height()
        return width, height

    def close(self) -> None:
        plt.close(self.fig)


def encode(ffmpeg: str, composer: FrameComposer, frames: Path, motion: Motion, video: Path) -> Optional[str]:
    """Compose every rendered frame and encode them at the motion's rate; an error text or None."""
    width, height = composer.size()
    command = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-s", f"{width}x{height}",
               "-framerate", f"{motion.rate:g}", "-i", "-", "-pix_fmt", "yuv420p", "-vf",
               "pad=ceil(iw/2)*2:ceil(ih/2)*2", str(video)]
    with subprocess.Popen(command, stdin=subprocess.PIPE, stderr=subprocess.PIPE) as process:
        try:
            for index, time in enumerate(motion.times):
                picture = mpimg.imread(str(frames / f"frame_{index:05d}.png"))
                process.stdin.write(composer.draw(picture, index, float(time)))
            process.stdin.close()
        except BrokenPipeError:
            pass
        error = process.stderr.read().decode(errors="replace")
        process.wait(timeout=RENDER_TIMEOUT)
    return None if process.returncode == 0 else (error.strip()[-300:] or f"exit {process.returncode}")


def write_video(systems: list[System], out: Path, notes: Notes) -> list[dict]:
    """One MP4 per system of its best robot walking its recorded motion; returns the videos."""
    command = render_command()
    ffmpeg = shutil.which("ffmpeg")
    if command is None or ffmpeg is None:
        notes.add("video skipped: it needs the renderer (a display or xvfb-run) and ffmpeg")
        return []
    written = []
    for system in systems:
        best = best_final(system, 1, has_body)
        if not best:
            notes.add(f"video of {system.name} skipped: no robot with a body in its last generations")
            continue
        run, robot = best[0]
        motion = read_motions(run.bag, [robot.id]).get(robot.id)
        if motion is None:
            notes.add(f"video of {system.name} skipped: {run.bag} holds no recorded motion of robot {robot.id} "
                      "(recorded before motions were, or with recording.motion_rate 0; replay.launch simulates it)")
            continue
        source = f"its recorded motion ({motion.rate:g} Hz)"
        video = out / f"best_{system.name}.mp4"
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            robot_file(robot, tmp / "robot.yaml")
            config_file(run, robot, tmp / "config.yaml")
            np.savetxt(tmp / "states.csv", motion.qpos, delimiter=",", fmt="%.9g")
            frames = tmp / "frames"
            frames.mkdir()
            arguments = [str(tmp / "robot.yaml"), "--config", str(tmp / "config.yaml"), "--frames",
                         str(tmp / "states.csv"), "--out-dir", str(frames), "--width", str(RENDER_SIZE[0]),
                         "--height", str(RENDER_SIZE[1])]
            targets = targets_argument(run, notes)
            if targets:
                arguments += ["--targets", targets]
            result = subprocess.run(command + arguments, capture_output=True, text=True,
                                    timeout=max(RENDER_TIMEOUT, 2 * len(motion.times)))
            if result.returncode != 0:
                notes.add(f"video of {system.name} failed: {result.stderr.strip()[-300:]}")
                continue
            composer = FrameComposer(run, robot, system, motion, notes)
            try:
                error = encode(ffmpeg, composer, frames, motion, video)
            finally:
                composer.close()
            if error:
                notes.add(f"video of {system.name}: ffmpeg failed: {error}")
                continue
        written.append({"system": system.name, "file": video.name, "robot": robot.id, "seed": run.seed,
                        "bag": run.bag, "fitness": robot.fitness_after, "rate": motion.rate,
                        "frames": int(len(motion.times)), "source": source,
                        "seconds": motion.seconds if len(motion.times) else math.nan})
    return written

#!/usr/bin/env python3
"""The render command: a picture of an example robot at the requested size that is not blank,
one frame per line of a qpos file, and clear failures for bad input. The pictures are drawn under
`xvfb-run -a` (an X server without a screen; Mesa renders in software)."""
import json
import os
import shutil
import struct
import subprocess
import tempfile
import unittest

import matplotlib

matplotlib.use("Agg")
import matplotlib.image  # noqa: E402 (after choosing the backend)
import numpy  # noqa: E402

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SPIDER = os.path.join(ROOT, "config", "robots", "spider.yaml")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def render(*args, display=True, env=None):
    """Runs the command (under xvfb-run -a when `display`) and returns the finished process."""
    command = ["rosrun", "lamarck_sim", "render"] + list(args)
    if display:
        command = ["xvfb-run", "-a"] + command
    for _ in range(2):
        done = subprocess.run(command, capture_output=True, text=True, timeout=300, env=env)
        # xvfb-run itself now and then fails to remove its temporary folder (exit 5) after the
        # command has finished; only that is tried again.
        if not (display and done.returncode == 5 and "xvfb-run: error" in done.stderr):
            break
    return done


def png_size(path):
    """Width and height from the PNG header: the IHDR chunk's first 8 bytes, at bytes 16-24."""
    with open(path, "rb") as f:
        header = f.read(24)
    assert header[:8] == PNG_SIGNATURE, path + " is not a PNG file"
    assert header[12:16] == b"IHDR", path + " has no IHDR chunk first"
    return struct.unpack(">II", header[16:24])


def colour_count(path):
    pixels = matplotlib.image.imread(path)
    return len(numpy.unique(pixels.reshape(-1, pixels.shape[-1]), axis=0))


def starting_qpos(robot):
    done = render(robot, "--print-qpos", display=False)
    assert done.returncode == 0, done.stderr
    return [float(v) for v in done.stdout.strip().splitlines()[0].split(",")]


class RenderCommandTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="test_render_")

    def tearDown(self):
        shutil.rmtree(self.folder, ignore_errors=True)

    def test_picture_of_the_starting_pose(self):
        picture = os.path.join(self.folder, "x.png")
        done = render(SPIDER, "--out", picture)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertTrue(os.path.isfile(picture))
        self.assertEqual(png_size(picture), (640, 480))
        # The ground's two checker colours, the modules' colours and their shades.
        self.assertGreater(colour_count(picture), 20)
        summary = json.loads(done.stdout.strip().splitlines()[-1])
        self.assertEqual(summary["pictures"], 1)
        self.assertEqual(summary["nq"], 15)  # the free joint's 7 and 8 hinges

    def test_requested_size_pose_and_targets(self):
        qpos = starting_qpos(SPIDER)
        qpos[7:] = [0.5] * (len(qpos) - 7)
        picture = os.path.join(self.folder, "bent.png")
        done = render(SPIDER, "--out", picture, "--width", "200", "--height", "150", "--qpos",
                      ",".join(repr(v) for v in qpos), "--targets", "0.3,-0.3")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(png_size(picture), (200, 150))
        self.assertGreater(colour_count(picture), 20)

    def test_frames_of_a_qpos_file(self):
        start = starting_qpos(SPIDER)
        self.assertEqual(len(start), 15)
        self.assertGreater(start[2], 0.0)  # dropped so that the lowest point touches the ground
        moved = list(start)
        moved[0] += 0.2
        bent = list(moved)
        bent[7:] = [0.4] * (len(bent) - 7)
        frames = os.path.join(self.folder, "qpos.csv")
        with open(frames, "w") as f:
            for qpos in (start, moved, bent):
                f.write(",".join(repr(v) for v in qpos) + "\n")
        out_dir = os.path.join(self.folder, "frames")
        done = render(SPIDER, "--frames", frames, "--out-dir", out_dir, "--width", "160", "--height", "120",
                      "--targets")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertEqual(sorted(os.listdir(out_dir)), ["frame_00000.png", "frame_00001.png", "frame_00002.png"])
        contents = []
        for name in sorted(os.listdir(out_dir)):
            path = os.path.join(out_dir, name)
            self.assertEqual(png_size(path), (160, 120))
            with open(path, "rb") as f:
                contents.append(f.read())
        # The camera follows the core, so the ground moves under it; bent hinges change the robot.
        self.assertEqual(len(set(contents)), 3)

    def test_bad_robot_path(self):
        missing = os.path.join(self.folder, "no_such_robot.yaml")
        done = render(missing, "--out", os.path.join(self.folder, "x.png"))
        self.assertEqual(done.returncode, 1)
        self.assertIn("cannot read robot file", done.stderr)
        self.assertIn(missing, done.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.folder, "x.png")))

    def test_wrong_qpos_length(self):
        done = render(SPIDER, "--out", os.path.join(self.folder, "x.png"), "--qpos", "0,0,0.1")
        self.assertEqual(done.returncode, 1)
        self.assertIn("nq = 15", done.stderr)

    def test_no_display(self):
        env = dict(os.environ)
        env.pop("DISPLAY", None)
        done = render(SPIDER, "--out", os.path.join(self.folder, "x.png"), display=False, env=env)
        self.assertEqual(done.returncode, 1)
        self.assertIn("xvfb-run -a", done.stderr)


if __name__ == "__main__":
    unittest.main()

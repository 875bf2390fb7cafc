#!/usr/bin/env python3
"""Every argument of every launch file is documented: `roslaunch --ros-args` shows no
"undocumented" (lamarck_evolution/launch is a link to launch/, so these are all of them)."""
import glob
import os
import subprocess
import unittest

LAUNCH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "launch")


class LaunchArgsTest(unittest.TestCase):
    def test_every_argument_has_a_doc(self):
        files = sorted(glob.glob(os.path.join(LAUNCH, "*.launch")))
        self.assertGreater(len(files), 5)
        for path in files:
            # mode:= for experiment.launch, whose other defaults need it.
            shown = subprocess.run(["roslaunch", "--ros-args", path, "mode:=lamarckian"], capture_output=True,
                                   text=True, timeout=60)
            self.assertEqual(shown.returncode, 0, path + ": " + shown.stdout + shown.stderr)
            self.assertIn("Arguments:", shown.stdout, path)
            self.assertNotIn("undocumented", shown.stdout, path + ":\n" + shown.stdout)

    def test_replay_takes_no_unused_best_argument(self):
        shown = subprocess.run(["roslaunch", "--ros-args", os.path.join(LAUNCH, "replay.launch")],
                               capture_output=True, text=True, timeout=60).stdout
        self.assertNotIn("best", shown)
        self.assertIn("rank", shown)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/env python3
"""Every command the packages install answers --help with its usage and exit status 0, without
a ROS master and before it reads any file (the nodes too, whose settings are parameters)."""
import os
import subprocess
import unittest

import rospkg
from catkin.find_in_workspaces import find_in_workspaces

PACKAGES = ("lamarck_sim", "lamarck_learning", "lamarck_evolution")
# At least these: a command that is dropped or renamed must be dropped here too.
EXPECTED = {
    "lamarck_sim": {"sim_server", "watch", "evaluate", "render", "export_urdf", "timestep_study",
                    "timestep_study_report.py"},
    "lamarck_learning": {"learner", "learn"},
    "lamarck_evolution": {"evolver", "replay", "export_replay", "export_urdf", "ted", "body_measures",
                          "body_variation", "report.py", "export_robot", "progress_display.py",
                          "make_test_bags.py", "compare_body_variation", "plan_study", "play_replay"},
}


def commands(package):
    found = {}
    for directory in find_in_workspaces(search_dirs=["libexec"], project=package):
        for name in sorted(os.listdir(directory)):
            path = os.path.join(directory, name)
            # test_*: GoogleTest binaries that `catkin_make tests` puts beside the commands (not installed).
            if os.path.isfile(path) and os.access(path, os.X_OK) and not name.startswith("test_"):
                found.setdefault(name, path)
    return found


def help_problem(path):
    """None, or what is wrong with the answer of `path --help`."""
    # No master: a node that looked for one would hang until the timeout.
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:1")
    try:
        out = subprocess.run([path, "--help"], capture_output=True, text=True, timeout=60, env=env,
                             stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        return "%s --help did not end within 60 s" % path
    if out.returncode != 0:
        return "%s --help: exit %d: %s%s" % (path, out.returncode, out.stdout, out.stderr)
    if "usage" not in (out.stdout + out.stderr).lower():
        return "%s --help printed no usage" % path
    return None


class HelpTest(unittest.TestCase):
    def test_every_installed_command_answers_help(self):
        problems = []
        for package in PACKAGES:
            found = commands(package)
            missing = EXPECTED[package] - set(found)
            self.assertTrue(not missing, "%s lacks %s" % (package, missing))
            problems += [p for p in (help_problem(path) for path in found.values()) if p]
        self.assertEqual(problems, [])

    def test_the_env_loader_answers_help(self):
        path = os.path.join(rospkg.RosPack().get_path("lamarck_evolution"), "scripts", "env_loader.sh")
        self.assertIsNone(help_problem(path))


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/env python3
"""Every `rosrun PACKAGE EXECUTABLE` that README.md and docs/*.md tell a user to type names an
executable installed here, without rosrun's "package not found" (`rosrun tf tf_echo` on Debian,
whose tf package is not a ROS package it finds)."""
import glob
import os
import re
import subprocess
import unittest

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


class DocCommandsTest(unittest.TestCase):
    def test_every_rosrun_of_the_docs_finds_its_executable(self):
        commands = set()
        for path in [os.path.join(ROOT, "README.md")] + glob.glob(os.path.join(ROOT, "docs", "*.md")):
            with open(path) as stream:
                commands.update(re.findall(r"rosrun ([a-z0-9_]+) ([A-Za-z0-9_.]+)", stream.read()))
        self.assertIn(("lamarck_evolution", "export_robot"), commands)
        missing = []
        for package, executable in sorted(commands):
            # --prefix true: rosrun finds the executable and runs `true` instead of it.
            found = subprocess.run(["rosrun", "--prefix", "true", package, executable], capture_output=True,
                                   text=True, timeout=60)
            # Debian's rosrun may still run an executable of that name on PATH after "package ...
            # not found": that error is what the user sees, so it counts as missing too.
            if found.returncode != 0 or "not found" in found.stderr or "Couldn't find" in found.stderr:
                missing.append("rosrun %s %s: %s" % (package, executable, found.stderr.strip()))
        self.assertEqual(missing, [])


if __name__ == "__main__":
    unittest.main()

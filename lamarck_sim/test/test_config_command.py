#!/usr/bin/env python3
"""The config command: a configuration with its base files merged and every key given, one key's
value, and exit status 2 with the reason for a bad file or a key the configuration lacks."""
import os
import subprocess
import tempfile
import unittest

import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIG = os.path.join(ROOT, "config")


def config(*args):
    return subprocess.run(["rosrun", "lamarck_sim", "config"] + list(args), capture_output=True, text=True,
                          timeout=60)


class ConfigCommandTest(unittest.TestCase):
    def test_a_file_and_its_bases_are_merged_with_every_key(self):
        done = config(os.path.join(CONFIG, "test_evolution.yaml"))
        self.assertEqual(done.returncode, 0, done.stderr)
        merged = yaml.safe_load(done.stdout)
        self.assertEqual(merged["task"]["duration"], 2.0)      # test_evolution.yaml
        self.assertEqual(merged["revde"]["iterations"], 2)     # test_evolution.yaml over test.yaml's 3
        self.assertEqual(merged["physics"]["integrator"], "Euler")  # paper.yaml, two bases down
        self.assertEqual(merged["robot"]["max_modules"], 10)   # a key no file gives: the default
        self.assertEqual(set(merged), {"robot", "physics", "environment", "cpg", "task", "brain", "cppn", "revde",
                                       "evolution", "recording"})
        self.assertEqual(merged["environment"]["kind"], "flat")  # paper.yaml

    def test_one_key(self):
        done = config(os.path.join(CONFIG, "quick.yaml"), "--key", "evolution.offspring")
        self.assertEqual((done.returncode, done.stdout.strip()), (0, "5"), done.stderr)
        done = config(os.path.join(CONFIG, "paper.yaml"), "--key", "task.duration")
        self.assertEqual(float(done.stdout), 40.0)

    def test_a_key_the_configuration_lacks_and_a_bad_file_exit_2_with_the_reason(self):
        done = config(os.path.join(CONFIG, "paper.yaml"), "--key", "task.durration")
        self.assertEqual(done.returncode, 2)
        self.assertIn("no key 'task.durration'", done.stderr)
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            f.write("evolution:\n  generations: three\n")
        try:
            done = config(f.name)
        finally:
            os.unlink(f.name)
        self.assertEqual(done.returncode, 2)
        self.assertIn("'evolution.generations' (line 2) must be an integer, not 'three'", done.stderr)
        self.assertEqual(done.stdout, "")


if __name__ == "__main__":
    unittest.main()

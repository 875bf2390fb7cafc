#!/usr/bin/env python3
"""The ted command: tree edit distance of two bracket trees or of two robot files' bodies, the
distance on the last line; malformed input gets a message and a non-zero exit."""
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ROBOTS = os.path.join(ROOT, "config", "robots")


def ted(*args):
    out = subprocess.run(["rosrun", "lamarck_evolution", "ted", *args], capture_output=True, text=True,
                         timeout=60)
    return out.returncode, out.stdout.strip().splitlines(), out.stderr


class TedCommandTest(unittest.TestCase):
    def test_bracket_trees(self):
        code, lines, err = ted("{a{b}{c}}", "{a{b}{c}}")
        self.assertEqual(code, 0, err)
        self.assertEqual(lines[-1], "0")
        self.assertEqual(ted("{a{b}{c}}", "{a{b}{d}}")[1][-1], "1")  # one relabel
        self.assertEqual(ted("{a{b}{c}}", "{a{b}{c}{d}}")[1][-1], "1")  # one insertion
        # Zhang and Shasha's example: delete c, then insert it above d.
        self.assertEqual(ted("{f{d{a}{c{b}}}{e}}", "{f{c{d{a}{b}}}{e}}")[1][-1], "2")

    def test_robot_files(self):
        plus = os.path.join(ROBOTS, "plus.yaml")
        tee = os.path.join(ROBOTS, "tee.yaml")
        code, lines, err = ted("--body", plus, plus)
        self.assertEqual(code, 0, err)
        self.assertEqual(lines[-1], "0")
        code, lines, err = ted("--body", plus, tee)
        self.assertEqual(code, 0, err)
        self.assertGreater(int(lines[-1]), 0)
        self.assertTrue(lines[0].startswith("a: {core"), lines)
        code, lines, err = ted("--body", plus, tee, "--labels", "revolve2")
        self.assertEqual(code, 0, err)
        self.assertTrue(lines[0].startswith("a: {c{"), lines)

    def test_bad_input(self):
        code, _, err = ted("{a{b}", "{a}")
        self.assertNotEqual(code, 0)
        self.assertIn("ted:", err)
        code, _, err = ted("--body", os.path.join(ROBOTS, "plus.yaml"), "/nonexistent.yaml")
        self.assertNotEqual(code, 0)
        self.assertIn("ted:", err)
        code, _, err = ted("--body", os.path.join(ROBOTS, "plus.yaml"), os.path.join(ROBOTS, "tee.yaml"),
                           "--labels", "colour")
        self.assertNotEqual(code, 0)
        self.assertIn("--labels", err)


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/env python3
"""The learn command on every shipped example robot: 280 evaluations (the paper's RevDE budget)
and a fitness after learning above the fitness before. The task is shortened to keep the test
quick (config/test_learn.yaml)."""
import glob
import json
import os
import subprocess
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CONFIG = os.path.join(ROOT, "config", "test_learn.yaml")


def learn(robot, seed=1, threads=2):
    out = subprocess.run(["rosrun", "lamarck_learning", "learn", robot, "--seed", str(seed), "--threads",
                          str(threads), "--config", CONFIG], capture_output=True, text=True, timeout=900)
    return out.returncode, json.loads(out.stdout.strip().splitlines()[-1])


class LearnCommandTest(unittest.TestCase):
    def test_every_example_learns(self):
        robots = sorted(glob.glob(os.path.join(ROOT, "config", "robots", "*.yaml")))
        self.assertGreaterEqual(len(robots), 4)
        for robot in robots:
            code, result = learn(robot)
            self.assertEqual(code, 0, result)
            self.assertEqual(result["evaluations"], 280, robot)
            self.assertTrue(result["learned"])
            self.assertGreater(result["fitness_after"], result["fitness_before"], robot)
            self.assertEqual(len(result["best_fitness_history"]), 10)

    def test_same_seed_same_result_any_threads(self):
        robot = os.path.join(ROOT, "config", "robots", "tee.yaml")
        _, a = learn(robot, seed=3, threads=1)
        _, b = learn(robot, seed=3, threads=2)
        self.assertEqual(a["weights"], b["weights"])
        self.assertEqual(a["fitness_after"], b["fitness_after"])

    def test_bad_robot_file(self):
        code, result = learn(os.path.join(ROOT, "config", "paper.yaml"))
        self.assertEqual(code, 2)
        self.assertIn("body", result["error"])


if __name__ == "__main__":
    unittest.main()

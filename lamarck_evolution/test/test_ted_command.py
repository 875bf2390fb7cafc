#!/usr/bin/env python3
"""The ted command: tree edit distance of two bracket trees or of two robot files' bodies, the
distance on the last line; malformed input gets a message and a non-zero exit. The
body_measures command, with which the report computes the morphology of older bags, and the
report's use of it."""
import json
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


def body_measures(request):
    out = subprocess.run(["rosrun", "lamarck_evolution", "body_measures"], input=json.dumps(request),
                         capture_output=True, text=True, timeout=60)
    return out.returncode, out.stdout, out.stderr


# The "+" robot: a hinge on each core slot, a brick on each hinge (type, rotation, parent, slot).
PLUS = [[0, 0, -1, 0], [2, 0, 0, 0], [2, 0, 0, 1], [2, 0, 0, 2], [2, 0, 0, 3],
        [1, 0, 1, 0], [1, 0, 2, 0], [1, 0, 3, 0], [1, 0, 4, 0]]
CORE = [[0, 0, -1, 0]]


class BodyMeasuresTest(unittest.TestCase):
    def test_traits_distances_and_diversity(self):
        code, out, err = body_measures({"bodies": {"1": PLUS, "2": CORE}, "pairs": [[1, 2], [1, 1]],
                                        "populations": [[1, 2, 2]]})
        self.assertEqual(code, 0, err)
        answer = json.loads(out)
        plus = answer["traits"]["1"]
        self.assertEqual(plus["size"], 9.0)
        self.assertAlmostEqual(plus["symmetry"], 1.0)
        self.assertAlmostEqual(plus["coverage"], 9 / 25)
        self.assertEqual(answer["distances"], [8, 0])  # eight modules inserted, then none
        self.assertAlmostEqual(answer["diversity"][0], (8 + 8 + 0) / 3)

    def test_bad_requests(self):
        code, _, err = body_measures({"bodies": {"1": [[0, 0, -1, 0], [1, 0, 5, 0]]}})
        self.assertNotEqual(code, 0)
        self.assertIn("body 1", err)
        code, _, err = body_measures({"bodies": {"1": CORE}, "pairs": [[1, 9]]})
        self.assertNotEqual(code, 0)
        self.assertIn("no body 9", err)

    def test_report_fills_in_older_bags(self):
        import numpy as np
        from lamarck_report import morphology, runs

        def robot(robot_id, generation, parents, body, fitness):
            return runs.Robot(id=robot_id, generation=generation, parent_ids=parents, fitness_before=0.0,
                              fitness_after=fitness, was_learned=True, evaluations=1, path=np.empty((0, 2)),
                              body=tuple(tuple(m) for m in body))

        robots = {0: robot(0, 0, (), PLUS, 0.5), 1: robot(1, 0, (), CORE, 0.1), 2: robot(2, 1, (1, 0), CORE, 0.2)}
        generations = [runs.GenerationRecord(index=0, population=(0, 1), offspring=(0, 1), best_fitness=0.5,
                                             mean_fitness=0.3, evaluations=2, wall_seconds=1.0),
                       runs.GenerationRecord(index=1, population=(0, 2), offspring=(2,), best_fitness=0.5,
                                             mean_fitness=0.35, evaluations=3, wall_seconds=2.0)]
        run = runs.Run(bag="old.bag", mode="lamarckian", seed=1, started="", config={}, robots=robots,
                       generations=generations)
        notes = runs.Notes()
        self.assertTrue(morphology.fill_missing(run, notes))
        self.assertEqual(run.robots[0].traits[morphology.TRAITS.index("size")], 9.0)
        self.assertEqual(run.robots[2].tree_distance, 8)  # to the fitter parent, the "+" robot
        self.assertIsNone(run.robots[0].tree_distance)
        self.assertAlmostEqual(run.generations[0].diversity, 8.0)
        self.assertIn("computed from the recorded bodies", notes.items[-1])


if __name__ == "__main__":
    unittest.main()

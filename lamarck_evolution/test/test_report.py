#!/usr/bin/env python3
"""report.py against synthetic bags: its files exist and its numbers are those of the data.

    source devel/setup.bash && /usr/bin/python3 lamarck_evolution/test/test_report.py

No ROS master needed. The bags come from make_test_bags.py, whose in-memory record of each
run (RunTruth) is the reference: the expected numbers below are computed from it directly,
not by reading the bags back.
"""

import json
import math
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from types import SimpleNamespace
from pathlib import Path

import numpy as np
from scipy import stats

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_test_helpers import SCRIPTS, load_script  # noqa: E402

REPORT = SCRIPTS / "report.py"
FIGURES = ("fitness_mean_max.png", "newborn_fitness_before.png", "parents_vs_offspring.png",
           "learning_delta.png", "trajectories.png", "traits.png", "tree_distance_vs_fitness.png",
           "tree_distance_generations.png", "diversity.png", "pca_traits.png", "best_robots.png",
           "inheritance_gain.png")


make_test_bags = load_script("make_test_bags")


def run_report(bags, out):
    return subprocess.run([sys.executable, str(REPORT), *map(str, bags), "--out", str(out)],
                          capture_output=True, text=True, timeout=300)


def by_mode(truths):
    groups = {}
    for truth in truths:
        groups.setdefault(truth.mode, []).append(truth)
    return groups


class ReportOnThreeSystems(unittest.TestCase):
    """Two runs of each system; each system's first run records one individual twice."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_report_"))
        settings = make_test_bags.Settings(population=8, offspring=4, generations=5, samples=12)
        cls.truths = make_test_bags.make_bags(cls.tmp / "bags", runs=2, seed=7,
                                              settings=settings, duplicate_first=True)
        cls.groups = by_mode(cls.truths)
        cls.out = cls.tmp / "report"
        cls.result = run_report([t.bag for t in cls.truths], cls.out)
        summary_path = cls.out / "summary.json"
        cls.summary = json.loads(summary_path.read_text()) if summary_path.exists() else None

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_succeeds_and_prints_the_table(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        for mode in make_test_bags.MODES:
            self.assertIn(f"| {mode} |", self.result.stdout)

    def test_writes_every_figure_and_page(self):
        for name in FIGURES + ("index.html", "summary.md", "summary.json"):
            path = self.out / name
            self.assertTrue(path.is_file() and path.stat().st_size > 0, f"missing {name}")
        page = (self.out / "index.html").read_text()
        for name in FIGURES:
            self.assertIn(f"src='{name}'", page)
        self.assertEqual(sorted(f["file"] for f in self.summary["figures"]), sorted(FIGURES))

    def test_best_robots_are_the_fittest_of_the_last_populations_with_their_replay(self):
        rows = self.summary["best_robots"]
        page = (self.out / "index.html").read_text()
        for mode, truths in self.groups.items():
            pool = sorted(((t.robots[i].fitness_after, t.bag, i) for t in truths for i in t.populations[-1]),
                          key=lambda item: (-item[0], item[1], item[2]))[:5]
            listed = [r for r in rows if r["system"] == mode]
            self.assertEqual([(r["fitness"], r["bag"], r["id"]) for r in listed], pool)
            self.assertEqual([r["rank"] for r in listed], list(range(1, len(pool) + 1)))
            for r in listed:
                self.assertEqual(r["replay"],
                                 f"roslaunch lamarck_evolution replay.launch bag:={r['bag']} id:={r['id']}")
                self.assertIn(f"<td title='{r['bag']}'><code>{Path(r['bag']).name}</code></td>", page)
        # The page names each bag's path once, in its list of bags, and gives the best robot's replay
        # command whole.
        for bag in {r["bag"] for r in rows}:
            self.assertEqual(page.count(f"<code>{bag}</code>"), 1, bag)
        self.assertIn(rows[0]["replay"], page)

    def test_counts(self):
        for mode, truths in self.groups.items():
            system = self.summary["systems"][mode]
            self.assertEqual(system["runs"], len(truths))
            self.assertEqual(system["generations_per_run"], [len(t.populations) for t in truths])
            self.assertEqual(system["individuals_per_run"], [len(t.robots) for t in truths])
            self.assertEqual(system["duplicates_dropped"], 1)
            not_learned = sum(1 for t in truths for r in t.newborns() if r.hinges == 0)
            self.assertEqual(system["newborns_not_learned"], not_learned)

    def test_final_fitness_is_that_of_the_last_population(self):
        for mode, truths in self.groups.items():
            system = self.summary["systems"][mode]
            best = [max(t.final_population_fitness()) for t in truths]
            mean = [float(np.mean(t.final_population_fitness())) for t in truths]
            self.assertTrue(np.allclose(system["final_best_fitness_per_run"], best))
            self.assertAlmostEqual(system["final_best_fitness"], float(np.mean(best)), places=12)
            self.assertAlmostEqual(system["final_mean_fitness"], float(np.mean(mean)), places=12)
            half = stats.t.ppf(0.975, len(best) - 1) * np.std(best, ddof=1) / math.sqrt(len(best))
            self.assertAlmostEqual(system["final_best_fitness_ci"], half, places=12)

    def test_evaluations_and_speed(self):
        for mode, truths in self.groups.items():
            system = self.summary["systems"][mode]
            evaluations = [t.evaluations[-1] for t in truths]
            rates = [t.evaluations[-1] / t.wall_seconds[-1] for t in truths]
            self.assertEqual(system["evaluations_per_run"], evaluations)
            self.assertAlmostEqual(system["evaluations"], float(np.mean(evaluations)))
            self.assertAlmostEqual(system["evaluations_per_second"], float(np.mean(rates)))

    def test_population_mean_per_generation(self):
        for mode, truths in self.groups.items():
            curve = self.summary["systems"][mode]["per_generation"]
            for g in range(len(truths[0].populations)):
                expected = np.mean([np.mean([t.robots[i].fitness_after for i in t.populations[g]])
                                    for t in truths])
                self.assertAlmostEqual(curve["population_mean_fitness"]["mean"][g], expected)

    def test_no_pooled_test_anywhere(self):
        """The run is the unit: no test over individuals pooled across runs is left in the report
        (the Mann-Whitney tests of all newborns, the trait tests of the final populations'
        members, the Pearson p of the pooled newborns), and every p a figure states is that of
        a findings row."""
        self.assertNotIn("tests", self.summary)
        self.assertNotIn("trait_tests", self.summary["morphology"])
        for fit in self.summary["morphology"]["distance_vs_fitness"].values():
            self.assertNotIn("p", fit)
        page, markdown = (self.out / "index.html").read_text(), (self.out / "summary.md").read_text()
        for text in (page, markdown):
            self.assertNotIn("Mann-Whitney", text)
            self.assertNotIn("Bonferroni", text)
            self.assertNotIn("pooled newborns)", text)
        rows = {r["id"]: r for r in self.summary["findings"]["rows"]}
        captions = {f["file"]: f["caption"] for f in self.summary["figures"]}
        r = rows["newborn_fitness_before"]
        if r.get("p_holm") is not None:
            self.assertIn(f"p = {r['p_holm']:.3g}", captions["newborn_fitness_before.png"])
        for caption in captions.values():
            for p in re.findall(r"p = ([0-9.e+-]+)", caption):
                self.assertTrue(any(f"{r.get('p_holm') or -1:.3g}" == p for r in rows.values()), (p, caption))

    def test_the_pca_figure_draws_the_sample_of_its_finding(self):
        """The PCA figure and finding (viii) take one sample, the final populations: the variance
        the figure's axes explain is the row's."""
        rows = {r["id"]: r for r in self.summary["findings"]["rows"]}
        caption = next(f["caption"] for f in self.summary["figures"] if f["file"] == "pca_traits.png")
        shown = [float(x) for x in re.findall(r"explain ([0-9.]+)% and ([0-9.]+)%", caption)[0]]
        self.assertEqual(shown, [round(100 * e, 1) for e in rows["pca"]["explained"]])
        self.assertIn("final population", caption)

    def test_tree_distance_against_fitness(self):
        """The figure's line is drawn over the pooled newborns; its r is finding (vii)'s."""
        fits = self.summary["morphology"]["distance_vs_fitness"]
        for mode, truths in self.groups.items():
            pairs = np.array([(r.tree_distance, r.fitness_after) for t in truths
                              for r in t.robots.values() if r.tree_distance >= 0])
            if np.ptp(pairs[:, 0]) == 0:
                continue
            slope, _ = np.polyfit(pairs[:, 0], pairs[:, 1], 1)
            self.assertAlmostEqual(fits[mode]["slope"], slope, places=10)
            self.assertEqual(fits[mode]["n"], len(pairs))

    def test_learning_delta_against_fixed_bodies(self):
        # One value per run (generations after the first, learned newborns), then the mean over
        # runs: the review found the percentage pooled generation 0 and bodies never learned.
        means = self.summary["learning_delta"]["mean_learning_delta"]
        for mode, truths in self.groups.items():
            expected = np.mean([np.mean([r.fitness_after - r.fitness_before for r in t.newborns()
                                         if r.generation > 0 and r.hinges > 0]) for t in truths])
            self.assertAlmostEqual(means[mode], expected, places=12)
        # Each system against its own control, never the other system's.
        for system, control in (("lamarckian", "fixed_body_lamarckian"),
                                ("darwinian", "fixed_body_darwinian")):
            percent = self.summary["learning_delta"]["percent_above_own_control"][system]
            fixed = means[control]
            self.assertAlmostEqual(percent, (means[system] - fixed) / abs(fixed) * 100)
            self.assertEqual(self.summary["learning_delta"]["control_of"][system], control)
        self.assertNotIn("fixed_body_lamarckian",
                         self.summary["learning_delta"]["percent_above_own_control"])


class SystemNames(unittest.TestCase):
    """Systems are told apart by their experiment as well as their mode."""

    @staticmethod
    def names(*runs):
        from lamarck_report.runs import name_systems
        runs = [SimpleNamespace(mode=mode, config=config) for mode, config in runs]
        name_systems(runs)
        return [run.mode for run in runs]

    @staticmethod
    def config(**evolution):
        settings = {"inheritance": "fraction", "inheritance_amount": 1.0, "generations": 5}
        settings.update(evolution)
        return {"evolution": settings, "task": {"duration": 40.0}}

    def test_one_experiment_per_mode_keeps_the_modes_names(self):
        self.assertEqual(self.names(("lamarckian", self.config()), ("darwinian", self.config(generations=9)),
                                    ("darwinian", self.config(generations=9))),
                         ["lamarckian", "darwinian", "darwinian"])

    def test_partial_inheritance_is_a_system_of_its_own(self):
        self.assertEqual(self.names(("lamarckian", self.config()), ("lamarckian", self.config(inheritance_amount=0.5)),
                                    ("darwinian", self.config(inheritance_amount=0.5))),
                         ["lamarckian", "lamarckian [evolution.inheritance=fraction, evolution.inheritance_amount=0.5]",
                          "darwinian"])
        self.assertEqual(self.names(("lamarckian", self.config(inheritance="probability", inheritance_amount=0.25))),
                         ["lamarckian [evolution.inheritance=probability, evolution.inheritance_amount=0.25]"])

    def test_runs_of_one_mode_under_other_experiments_are_named_by_what_differs(self):
        self.assertEqual(self.names(("darwinian", self.config(schedule="static")),
                                    ("darwinian", self.config(schedule="switch")),
                                    ("darwinian", self.config(schedule="switch"))),
                         ["darwinian [evolution.schedule=static]", "darwinian [evolution.schedule=switch]",
                          "darwinian [evolution.schedule=switch]"])


class PictureGround(unittest.TestCase):
    """A best robot is pictured on the ground it lived on."""

    def test_the_world_of_the_robots_generation(self):
        from lamarck_report.pictures import robot_environment
        rough = {"kind": "rough", "seed": 4, "amplitude": 0.03}
        scheduled = {"evolution": {"environment_schedule": "alternate", "environment_period": 2,
                                   "environments": [{"kind": "flat"}, rough]}}
        generations = [SimpleNamespace(index=g, environment=(g // 2) % 2) for g in range(6)]
        run = SimpleNamespace(config=scheduled, generations=generations)
        self.assertEqual(robot_environment(run, SimpleNamespace(generation=2)), rough)
        self.assertEqual(robot_environment(run, SimpleNamespace(generation=5)), {"kind": "flat"})
        slope = {"kind": "slope", "angle": 0.1}
        static = SimpleNamespace(config={"environment": slope}, generations=generations)
        self.assertEqual(robot_environment(static, SimpleNamespace(generation=3)), slope)
        older = SimpleNamespace(config={"robot": {}}, generations=generations)  # a bag before environments
        self.assertIsNone(robot_environment(older, SimpleNamespace(generation=3)))


class ReportOnOneSystem(unittest.TestCase):
    """A single Lamarckian run: no tests, no comparison, the figures it allows."""

    def test_single_run(self):
        with tempfile.TemporaryDirectory() as tmp:
            settings = make_test_bags.Settings(population=4, offspring=2, generations=3,
                                               samples=5)
            truths = make_test_bags.make_bags(Path(tmp) / "bags", runs=1,
                                              systems=("lamarckian",), settings=settings)
            result = run_report([truths[0].bag], Path(tmp) / "out")
            self.assertEqual(result.returncode, 0, result.stderr)
            summary = json.loads((Path(tmp) / "out" / "summary.json").read_text())
            self.assertEqual(list(summary["systems"]), ["lamarckian"])
            self.assertNotIn("tests", summary)
            self.assertIsNone(summary["systems"]["lamarckian"]["final_best_fitness_ci"])
            self.assertAlmostEqual(summary["systems"]["lamarckian"]["final_best_fitness"],
                                   max(truths[0].final_population_fitness()))
            self.assertTrue((Path(tmp) / "out" / "fitness_mean_max.png").is_file())


class ReportOnBadInput(unittest.TestCase):

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def assert_fails(self, bag, words):
        result = run_report([bag], self.dir / "out")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn(str(bag), result.stderr)
        for word in words:
            self.assertIn(word, result.stderr)
        self.assertNotIn("Traceback", result.stderr)

    def test_corrupt_file(self):
        bag = self.dir / "corrupt.bag"
        bag.write_bytes(bytes(np.random.default_rng(3).integers(0, 256, 4096, dtype=np.uint8)))
        self.assert_fails(bag, ["cannot read bag"])

    def test_missing_file(self):
        self.assert_fails(self.dir / "absent.bag", ["cannot read bag"])

    def test_bag_without_run_info(self):
        import rosbag
        from genpy import Time
        from lamarck_msgs.msg import Generation

        bag = self.dir / "no_run_info.bag"
        with rosbag.Bag(str(bag), "w") as writer:
            writer.write("/lamarck/generations", Generation(index=0), Time(1))
        self.assert_fails(bag, ["/lamarck/run_info"])


if __name__ == "__main__":
    unittest.main()

#!/usr/bin/env python3
"""The report's findings against synthetic bags whose answer is known: an effect planted in the
bags is found with its sign and the verdict "as in the paper"; where none is planted, none is
found ("not resolved at this scale", p not small). And the statistics under it, on numbers
worked by hand or by scipy directly.

    source devel/setup.bash && /usr/bin/python3 lamarck_evolution/test/test_findings.py

No ROS master needed. The expected values are computed from make_test_bags' in-memory record of
each run (RunTruth), not by reading the bags back.
"""

import json
import math
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import numpy as np
from lamarck_report import findings, stats
from lamarck_report.runs import Notes, read_run
from scipy import stats as scipy_stats

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_test_helpers import SCRIPTS, load_script  # noqa: E402


make_test_bags = load_script("make_test_bags")

DIRECTIONAL = ("final_mean_fitness", "final_best_fitness", "efficiency", "newborn_fitness_before")


def study(directory, runs, settings, systems=make_test_bags.MODES, seed=11):
    """Bags of `runs` runs per system, their truths, and the findings section the report makes."""
    truths = make_test_bags.make_bags(directory, runs=runs, systems=systems, seed=seed, settings=settings)
    notes = Notes()
    systems = stats.group_systems([read_run(Path(t.bag), notes) for t in truths])
    return truths, findings.findings_summary(systems, notes), notes


def truth_values(truths, mode, value):
    return [value(t) for t in truths if t.mode == mode]


def newborn_before(truth):
    """The mean fitness before learning of a run's newborns after generation 0, from the truth."""
    return float(np.mean([r.fitness_before for r in truth.newborns() if r.generation > 0]))


def final_trait(k):
    return lambda truth: float(np.mean([truth.robots[i].traits[k] for i in truth.populations[-1]]))


class PlantedEffects(unittest.TestCase):
    """Eight runs of every system; Lamarckian newborns start from their parents' learned fitness
    (the model's inheritance), and every Lamarckian body has 0.4 more branching."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_findings_"))
        settings = make_test_bags.Settings(population=8, offspring=4, generations=8, samples=4,
                                           trait_shift={"branching": 0.4})
        cls.truths, cls.summary, cls.notes = study(cls.tmp, 8, settings)
        cls.rows = {r["id"]: r for r in cls.summary["rows"]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_finding_has_a_row(self):
        expected = {"final_mean_fitness", "final_best_fitness", "efficiency", "newborn_fitness_before",
                    "learning_delta_lamarckian_vs_control", "learning_delta_darwinian_vs_control",
                    "morphological_intelligence_amplified", "diversity_lamarckian", "diversity_darwinian",
                    "tree_distance_vs_fitness", "pca"} | {f"trait_{t}" for t in make_test_bags.TRAIT_NAMES}
        self.assertEqual(set(self.rows), expected)
        self.assertEqual([r["finding"] for r in self.summary["rows"]][0], "i")
        for r in self.summary["rows"]:
            self.assertIn(r["verdict"], (findings.AS_IN_PAPER, findings.OPPOSITE, findings.NOT_RESOLVED), r["id"])
            self.assertTrue(r["paper"] and r["test"] and r["statistic"], r["id"])

    def test_newborns_before_learning_as_planted(self):
        r = self.rows["newborn_fitness_before"]
        lam = truth_values(self.truths, "lamarckian", newborn_before)
        dar = truth_values(self.truths, "darwinian", newborn_before)
        self.assertAlmostEqual(r["values"]["lamarckian"]["mean"], np.mean(lam), places=12)
        self.assertAlmostEqual(r["values"]["darwinian"]["mean"], np.mean(dar), places=12)
        self.assertEqual(r["runs"], {"lamarckian": 8, "darwinian": 8})
        self.assertGreater(r["difference"], 0)
        self.assertGreater(r["effect"], 1)
        self.assertLess(r["effect_ci"][0], r["effect"])
        self.assertGreater(r["effect_ci"][1], r["effect"])
        welch = scipy_stats.ttest_ind(lam, dar, equal_var=False).pvalue
        self.assertAlmostEqual(r["p"], welch, delta=1e-12 + 1e-9 * welch)
        self.assertLess(r["p_bonferroni"], 0.05)
        self.assertEqual(r["verdict"], findings.AS_IN_PAPER)

    def test_planted_trait_difference_is_found_with_its_sign(self):
        r = self.rows["trait_branching"]
        k = make_test_bags.TRAIT_NAMES.index("branching")
        lam = truth_values(self.truths, "lamarckian", final_trait(k))
        dar = truth_values(self.truths, "darwinian", final_trait(k))
        self.assertAlmostEqual(r["difference"], np.mean(lam) - np.mean(dar), places=12)
        low, high = r["difference_ci"]
        self.assertLess(low, 0.4)
        self.assertGreater(high, 0.4)
        self.assertGreater(low, 0)
        self.assertEqual(r["verdict"], findings.AS_IN_PAPER)   # the paper: branching differs

    def test_fitness_and_learning_follow_the_model(self):
        # Lamarckian newborns start high, so the runs end higher; fixed bodies learn 0.15 as much.
        self.assertEqual(self.rows["final_mean_fitness"]["verdict"], findings.AS_IN_PAPER)
        self.assertGreater(self.rows["final_mean_fitness"]["relative_percent"], 0)
        for key in ("learning_delta_lamarckian_vs_control", "learning_delta_darwinian_vs_control"):
            self.assertEqual(self.rows[key]["verdict"], findings.AS_IN_PAPER, key)
            self.assertEqual(self.rows[key]["groups"], 2)
        self.assertEqual(self.rows["efficiency"]["claim"], findings.LOWER)
        self.assertLess(self.rows["efficiency"]["difference"], 0)

    def test_bonferroni_over_the_rows_tested(self):
        tested = [r for r in self.summary["rows"] if np.isfinite(r["p"])]
        m = len(tested)
        self.assertEqual(self.summary["method"]["bonferroni_m"], m)
        self.assertEqual(m, len(self.summary["rows"]))
        for r in tested:
            self.assertAlmostEqual(r["p_bonferroni"], min(1.0, r["p"] * m), places=12)

    def test_unresolved_rows_name_the_runs_that_would_resolve_them(self):
        for r in self.summary["rows"]:
            if r["verdict"] == findings.NOT_RESOLVED and r.get("seeds_to_resolve"):
                self.assertIn(r["resolve_by"], ("to show the difference", "to show equivalence"))
                if r["resolve_by"] == "to show the difference":
                    self.assertEqual(r["seeds_to_resolve"],
                                     stats.seeds_to_detect(abs(r["effect"]), r["bonferroni_m"], r["groups"]))

    def test_brain_parent_bodies_and_distances(self):
        """make_test_bags' bodies are a core with k hinges on its first k slots, so two bodies
        are equal when their hinge counts are, and their tree distance is the difference."""
        for mode in make_test_bags.MODES:
            shares, distances = [], []
            for truth in (t for t in self.truths if t.mode == mode):
                same, distance = [], []
                for child in (r for r in truth.newborns() if r.generation > 0):
                    first, second = (truth.robots[p] for p in child.parents)
                    parent = second if second.fitness_before > first.fitness_before else first
                    same.append(child.hinges == parent.hinges)
                    distance.append(abs(child.hinges - parent.hinges))
                shares.append(np.mean(same))
                distances.append(np.mean(distance))
            got = self.summary["inheritance"][mode]
            self.assertTrue(np.allclose(got["same_body_share_per_run"], shares), mode)
            self.assertTrue(np.allclose(got["tree_distance_per_run"], distances), mode)
            self.assertAlmostEqual(got["same_body_share"], np.mean(shares), places=12)
        self.assertEqual(self.notes.items, [])


class NoEffect(unittest.TestCase):
    """The same model without the Lamarckian advantage and without controls: the two systems
    differ only by chance."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_findings_none_"))
        settings = make_test_bags.Settings(population=8, offspring=4, generations=8, samples=4,
                                           lamarckian_advantage=False)
        cls.truths, cls.summary, _ = study(cls.tmp, 8, settings, systems=("lamarckian", "darwinian"))
        cls.rows = {r["id"]: r for r in cls.summary["rows"]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_nothing_is_found(self):
        for key in DIRECTIONAL + ("trait_branching", "trait_limbs", "trait_symmetry"):
            r = self.rows[key]
            self.assertEqual(r["verdict"], findings.NOT_RESOLVED, key)
            self.assertGreater(r["p_bonferroni"], 0.05, key)
        r = self.rows["newborn_fitness_before"]
        self.assertGreater(r["p"], 0.05)
        self.assertLess(abs(r["effect"]), 1.5)
        # The runs that would resolve it are many more than the 8 here.
        self.assertGreater(r["seeds_to_resolve"], 8)

    def test_rows_without_their_systems_are_not_tested(self):
        for key in ("learning_delta_lamarckian_vs_control", "learning_delta_darwinian_vs_control",
                    "morphological_intelligence_amplified"):
            self.assertEqual(self.rows[key]["verdict"], findings.NOT_TESTED, key)
            self.assertIn("fixed_body", self.rows[key]["note"])
            self.assertTrue(math.isnan(self.rows[key]["p"]))
        tested = sum(1 for r in self.summary["rows"] if np.isfinite(r["p"]))
        self.assertEqual(self.summary["method"]["bonferroni_m"], tested)


class Statistics(unittest.TestCase):

    def test_cohens_d_by_hand(self):
        # Means 2 and 4, both standard deviations 1: d = -2.
        self.assertAlmostEqual(stats.cohens_d([1, 2, 3], [3, 4, 5]), -2.0)
        self.assertEqual(stats.cohens_d([1, 1], [1, 1]), 0.0)
        self.assertEqual(stats.cohens_d([2, 2], [1, 1]), math.inf)
        self.assertTrue(math.isnan(stats.cohens_d([1], [2])))

    def test_welch_is_scipys(self):
        a, b = [0.1, 0.4, 0.35, 0.8], [0.9, 1.3, 0.7]
        self.assertAlmostEqual(stats.welch(a, b)[0], scipy_stats.ttest_ind(a, b, equal_var=False).pvalue, places=12)
        self.assertTrue(math.isnan(stats.welch([1], [1, 2])[0]))

    def test_power(self):
        # The textbook case: d = 1, alpha 0.05, power 0.8 takes 17 per group with the t-test.
        self.assertEqual(stats.seeds_to_detect(1.0, 1), 17)
        self.assertGreater(stats.t_test_power(1.0, 17, 2, 0.05), 0.8)
        self.assertLess(stats.t_test_power(1.0, 16, 2, 0.05), 0.8)
        # A Bonferroni family of 19 and a smaller effect need more; one group needs fewer.
        self.assertGreater(stats.seeds_to_detect(1.0, 19), 17)
        self.assertGreater(stats.seeds_to_detect(0.5, 1), stats.seeds_to_detect(1.0, 1))
        self.assertLess(stats.seeds_to_detect(1.0, 1, groups=1), 17)
        self.assertIsNone(stats.seeds_to_detect(0.0, 1))
        self.assertIsNone(stats.seeds_for_equivalence(0.6, 1))
        self.assertGreater(stats.seeds_for_equivalence(0.2, 1), stats.seeds_for_equivalence(0.0, 1))

    def test_equivalence(self):
        rng = np.random.default_rng(4)
        same = rng.normal(0, 1, 200), rng.normal(0, 1, 200)
        far = rng.normal(0, 1, 200), rng.normal(2, 1, 200)
        self.assertLess(stats.welch_equivalence(*same), 0.01)
        self.assertGreater(stats.welch_equivalence(*far), 0.99)
        # Runs without spread (e.g. every body at the module limit): equal, or not.
        self.assertEqual(stats.welch_equivalence([10, 10, 10], [10, 10, 10]), 0.0)
        self.assertEqual(stats.welch_equivalence([10, 10], [9, 9]), 1.0)

    def test_bootstrap_is_seeded(self):
        a, b = np.array([1.0, 2.0, 4.0]), np.array([0.5, 0.7, 0.9])
        first = stats.percentile_interval(stats.bootstrap((a, b), lambda x, y: x.mean() - y.mean()))
        second = stats.percentile_interval(stats.bootstrap((a, b), lambda x, y: x.mean() - y.mean()))
        self.assertEqual(first, second)
        self.assertLessEqual(first[0], a.mean() - b.mean())
        self.assertGreaterEqual(first[1], a.mean() - b.mean())

    def test_hotelling(self):
        rng = np.random.default_rng(5)
        apart = findings.hotelling(rng.normal(0, 1, (10, 2)), rng.normal(3, 1, (10, 2)))
        together = findings.hotelling(rng.normal(0, 1, (10, 2)), rng.normal(0, 1, (10, 2)))
        self.assertLess(apart[0], 1e-4)
        self.assertGreater(together[0], 0.01)
        self.assertGreater(apart[1], together[1])


class InTheReport(unittest.TestCase):
    """The section on the page, in summary.md and in summary.json."""

    def test_report_has_the_findings_section(self):
        with tempfile.TemporaryDirectory() as tmp:
            settings = make_test_bags.Settings(population=6, offspring=3, generations=4, samples=4)
            truths = make_test_bags.make_bags(Path(tmp) / "bags", runs=2, settings=settings)
            out = Path(tmp) / "report"
            result = subprocess.run([sys.executable, str(SCRIPTS / "report.py"), *[t.bag for t in truths],
                                     "--out", str(out), "--no-pictures"], capture_output=True, text=True, timeout=600)
            self.assertEqual(result.returncode, 0, result.stderr)
            summary = json.loads((out / "summary.json").read_text())
            self.assertEqual(len(summary["findings"]["rows"]), 19)
            self.assertEqual(set(summary["findings"]["inheritance"]), set(make_test_bags.MODES))
            page, markdown = (out / "index.html").read_text(), (out / "summary.md").read_text()
            for text in (page, markdown):
                self.assertIn("The paper's findings, one by one", text)
                self.assertIn("Bodies at birth", text)
                self.assertIn("Final mean fitness", text)
            self.assertIn("href='#findings'", page)
            self.assertIn("| (i) Final mean fitness |", result.stdout)


if __name__ == "__main__":
    unittest.main()

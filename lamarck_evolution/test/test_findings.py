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
from lamarck_report import findings, inference, power, stats, verdicts
from lamarck_report.runs import Notes, read_run
from scipy import stats as scipy_stats
from statsmodels.stats.multitest import multipletests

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


def run_gain(truth):
    """A run's mean inheritance gain by the definition, from the truth's twins: with the brain
    parent's learned change minus without it (Lamarckian: before - twin; Darwinian: twin - before)."""
    lamarckian = truth.mode in ("lamarckian", "fixed_body_lamarckian")
    return float(np.mean([(r.fitness_before - r.fitness_twin) if lamarckian else (r.fitness_twin - r.fitness_before)
                          for r in truth.newborns() if r.generation > 0 and r.fitness_twin is not None]))


def final_trait(k):
    return lambda truth: float(np.mean([truth.robots[i].traits[k] for i in truth.populations[-1]]))


class PlantedEffects(unittest.TestCase):
    """Eight runs of every system; Lamarckian newborns start from their parents' learned fitness
    (the model's inheritance), every Lamarckian body has 0.4 more branching, and every newborn
    with a twin gains 0.05 from its brain parent's learned change."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_findings_"))
        settings = make_test_bags.Settings(population=8, offspring=4, generations=8, samples=4,
                                           trait_shift={"branching": 0.4}, gain=0.05)
        cls.truths, cls.summary, cls.notes = study(cls.tmp, 8, settings)
        cls.rows = {r["id"]: r for r in cls.summary["rows"]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_every_finding_has_a_row(self):
        expected = {"final_mean_fitness", "final_best_fitness", "efficiency", "newborn_fitness_before",
                    "learning_delta_lamarckian_vs_control", "learning_delta_darwinian_vs_control",
                    "morphological_intelligence_amplified", "diversity_lamarckian", "diversity_darwinian",
                    "tree_distance_vs_fitness", "tree_distance_vs_fitness_darwinian",
                    "tree_distance_vs_fitness_lamarckian_vs_darwinian", "inheritance_gain",
                    "inheritance_gain_lamarckian", "inheritance_gain_darwinian",
                    "inheritance_gain_lamarckian_vs_darwinian", "pca"} | {
                        f"trait_{t}" for t in make_test_bags.TRAIT_NAMES}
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
        self.assertEqual(r["family"], verdicts.PRIMARY)
        self.assertGreater(r["difference"], 0)
        self.assertGreater(r["effect"], 1)
        self.assertLess(r["effect_ci"][0], r["effect"])
        self.assertGreater(r["effect_ci"][1], r["effect"])
        # Seed by seed (make_test_bags gives run k of every system the same seed): the paired
        # t-test, the signed-rank test beside it, and Welch's as the independent view.
        self.assertEqual(r["pairs"], 8)
        paired = scipy_stats.ttest_rel(lam, dar).pvalue
        self.assertAlmostEqual(r["p"], paired, delta=1e-12 + 1e-9 * paired)
        self.assertAlmostEqual(r["p_wilcoxon"], scipy_stats.wilcoxon(np.subtract(lam, dar)).pvalue, places=12)
        welch = scipy_stats.ttest_ind(lam, dar, equal_var=False).pvalue
        self.assertAlmostEqual(r["p_independent"], welch, delta=1e-12 + 1e-9 * welch)
        self.assertLess(r["p_holm"], 0.05)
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

    def test_holm_within_each_family(self):
        """The primary endpoints are one Holm family, every other row the other; a family holds
        each row's p and, for a claim of (no) difference, its equivalence p."""
        rows = self.summary["rows"]
        primary = [r["id"] for r in rows if r["family"] == verdicts.PRIMARY]
        self.assertEqual(primary, list(verdicts.PRIMARY_ROWS))
        for family in (verdicts.PRIMARY, verdicts.SECONDARY):
            slots = [(r, key) for r in rows if r["family"] == family for key in ("p", "p_equivalence")
                     if np.isfinite(r[key])]
            expected = multipletests([r[key] for r, key in slots], method="holm")[1]
            for (r, key), value in zip(slots, expected):
                self.assertAlmostEqual(r[key + "_holm"], value, places=12)
            self.assertEqual(self.summary["method"]["families"][family], len(slots))
            self.assertFalse(any("p_bonferroni" in r for r in rows))

    def test_unresolved_rows_name_the_runs_that_would_resolve_them(self):
        for r in self.summary["rows"]:
            if r["verdict"] == findings.NOT_RESOLVED and r.get("seeds_to_resolve"):
                self.assertIn(r["resolve_by"], ("to show the difference", "to show equivalence"))
                self.assertLessEqual(r["seeds_to_resolve"], power.MAX_RUNS)
                if r["resolve_by"] == "to show the difference" and r["power_kind"] != power.HOTELLING:
                    self.assertEqual(r["seeds_to_resolve"], power.runs_to_detect(
                        r["effect"], r["power_kind"], inference.ALPHA / r["family_m"]))

    def test_planted_inheritance_gain_is_found(self):
        gains = {mode: truth_values(self.truths, mode, run_gain) for mode in ("lamarckian", "darwinian")}
        r = self.rows["inheritance_gain"]
        self.assertEqual(r["family"], verdicts.PRIMARY)
        # Both systems together: one value per seed, the mean of its two runs (they share generation 0).
        by_seed = {}
        for t in self.truths:
            if t.mode in ("lamarckian", "darwinian"):
                by_seed.setdefault(t.seed, []).append(run_gain(t))
        together = [float(np.mean(v)) for _, v in sorted(by_seed.items())]
        self.assertEqual(r["seeds"], len(together))
        self.assertAlmostEqual(r["difference"], np.mean(together), places=12)
        self.assertAlmostEqual(r["p"], scipy_stats.ttest_1samp(together, 0).pvalue, places=12)
        low, high = r["difference_ci"]
        self.assertLess(low, 0.05)
        self.assertGreater(high, 0.05)
        self.assertEqual(r["verdict"], findings.AS_IN_PAPER)
        for mode in ("lamarckian", "darwinian"):
            self.assertEqual(self.rows[f"inheritance_gain_{mode}"]["verdict"], findings.AS_IN_PAPER, mode)
            self.assertAlmostEqual(self.rows[f"inheritance_gain_{mode}"]["difference"], np.mean(gains[mode]))
        self.assertEqual(self.rows["inheritance_gain_lamarckian_vs_darwinian"]["pairs"], 8)

    def test_gain_by_body_in_the_inheritance_table(self):
        got = self.summary["inheritance"]["lamarckian"]
        self.assertEqual(got["gain_same_body_runs"], 8)
        self.assertGreater(got["gain_same_body"], 0)
        self.assertGreater(got["gain_other_body"], 0)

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
        for key in DIRECTIONAL + ("trait_branching", "trait_limbs", "trait_symmetry", "inheritance_gain"):
            r = self.rows[key]
            self.assertEqual(r["verdict"], findings.NOT_RESOLVED, key)
            self.assertGreater(r["p_holm"], 0.05, key)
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
        tested = sum(1 + (r["claim"] in (findings.SAME, findings.DIFFERS)) for r in self.summary["rows"]
                     if r["family"] == verdicts.SECONDARY and r["verdict"] != findings.NOT_TESTED)
        self.assertEqual(self.summary["method"]["families"]["secondary"], tested)


class NoSpreadAndNoTwins(unittest.TestCase):
    """Two runs per system without inheritance twins (bags from before them)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_findings_twinless_"))
        settings = make_test_bags.Settings(population=6, offspring=3, generations=4, samples=4, twins=False)
        cls.truths, cls.summary, _ = study(cls.tmp, 2, settings, systems=("lamarckian", "darwinian"))
        cls.rows = {r["id"]: r for r in cls.summary["rows"]}

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_gain_rows_say_there_is_no_twin(self):
        for key in ("inheritance_gain", "inheritance_gain_lamarckian", "inheritance_gain_darwinian",
                    "inheritance_gain_lamarckian_vs_darwinian"):
            self.assertEqual(self.rows[key]["verdict"], findings.NOT_TESTED, key)
            self.assertEqual(findings.verdict_text(self.rows[key]), "not tested: " + findings.NO_TWIN, key)

    def test_size_at_one_value_is_not_equivalence(self):
        """Every body of make_test_bags' model has at most 5 modules; a row whose runs all give one
        value (as the size trait at its module cap) says so, and is never "equivalent"."""
        r = dict(self.rows["trait_size"])
        values = {"lamarckian": {1: 10.0, 2: 10.0}, "darwinian": {1: 10.0, 2: 10.0}}
        system = {name: FakeSystem(name, [FakeRun(seed, v) for seed, v in by_seed.items()])
                  for name, by_seed in values.items()}
        row = findings.two_sample("trait_size", "v", r["title"], r["paper"], findings.SAME, system,
                                  "lamarckian", "darwinian", lambda run: run.value)
        verdicts.resolve([row])
        self.assertEqual(row["verdict"], findings.NOT_RESOLVED)
        self.assertEqual(findings.verdict_text(row), "not resolved: no spread between runs")
        self.assertTrue(math.isnan(row["p_equivalence"]))

    def test_two_runs_without_spread_are_not_as_in_the_paper(self):
        system = {"lamarckian": FakeSystem("lamarckian", [FakeRun(1, 0.25), FakeRun(2, 0.25)]),
                  "darwinian": FakeSystem("darwinian", [FakeRun(1, 0.20), FakeRun(2, 0.20)])}
        row = findings.two_sample("final_mean_fitness", "i", "Final mean fitness", "higher", findings.HIGHER,
                                  system, "lamarckian", "darwinian", lambda run: run.value)
        verdicts.resolve([row])
        self.assertEqual(findings.verdict_text(row), "not resolved: no spread between runs")
        self.assertTrue(math.isnan(row["p"]))

    def test_seeds_of_one_system_only_are_counted_not_paired(self):
        lam = {1: 0.50, 2: 0.61, 3: 0.42, 4: 0.58, 5: 0.9}
        dar = {1: 0.31, 2: 0.40, 3: 0.30, 4: 0.45, 8: 0.2, 9: 0.25}
        system = {"lamarckian": FakeSystem("lamarckian", [FakeRun(k, v) for k, v in lam.items()]),
                  "darwinian": FakeSystem("darwinian", [FakeRun(k, v) for k, v in dar.items()])}
        row = findings.two_sample("final_mean_fitness", "i", "Final mean fitness", "higher", findings.HIGHER,
                                  system, "lamarckian", "darwinian", lambda run: run.value)
        self.assertEqual(row["pairs"], 4)
        self.assertEqual(row["unpaired"], {"lamarckian": 1, "darwinian": 2})
        shared = [1, 2, 3, 4]
        self.assertAlmostEqual(row["p"], scipy_stats.ttest_rel([lam[k] for k in shared],
                                                               [dar[k] for k in shared]).pvalue, places=12)
        self.assertAlmostEqual(row["p_independent"], scipy_stats.ttest_ind(list(lam.values()), list(dar.values()),
                                                                           equal_var=False).pvalue, places=12)
        self.assertEqual(row["runs"], {"lamarckian": 5, "darwinian": 6})
        verdicts.resolve([row])
        self.assertIn("3 unpaired left out", findings.finding_cells(row)[7])

    def test_one_run_per_system_gives_no_interval_and_no_test(self):
        system = {"lamarckian": FakeSystem("lamarckian", [FakeRun(1, 0.3)]),
                  "darwinian": FakeSystem("darwinian", [FakeRun(1, 0.2)])}
        row = findings.two_sample("final_mean_fitness", "i", "Final mean fitness", "higher", findings.HIGHER,
                                  system, "lamarckian", "darwinian", lambda run: run.value)
        verdicts.resolve([row])
        self.assertEqual(findings.verdict_text(row), "not resolved: " + inference.ONE_RUN)
        self.assertTrue(all(math.isnan(v) for v in row["difference_ci"] + row["effect_ci"]))


class FakeRun:
    def __init__(self, seed, value):
        self.seed, self.value = seed, value


class FakeSystem:
    def __init__(self, name, runs):
        self.name, self.runs = name, runs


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
            self.assertEqual(len(summary["findings"]["rows"]), 25)
            self.assertEqual(set(summary["findings"]["inheritance"]), set(make_test_bags.MODES))
            page, markdown = (out / "index.html").read_text(), (out / "summary.md").read_text()
            for text in (page, markdown):
                self.assertIn("The paper's findings, one by one", text)
                self.assertIn("Bodies at birth", text)
                self.assertIn("Final mean fitness", text)
                self.assertIn("Holm", text)
                self.assertNotIn("Bonferroni", text)
                self.assertNotIn("Mann-Whitney", text)
            self.assertIn("href='#findings'", page)
            self.assertIn("| (i) Final mean fitness |", result.stdout)


if __name__ == "__main__":
    unittest.main()

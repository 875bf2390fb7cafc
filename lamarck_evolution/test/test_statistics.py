#!/usr/bin/env python3
"""The statistics under the report's findings, without ROS or bags: against published values,
scipy and statsmodels directly, and seeded simulations of their coverage and error rates.

    PYTHONPATH=lamarck_evolution/src /usr/bin/python3 lamarck_evolution/test/test_statistics.py
"""

import math
import unittest
from types import SimpleNamespace

import numpy as np
from lamarck_report import endpoints, findings, inference, pca, power, verdicts
from scipy import stats
from statsmodels.stats.power import TTestIndPower, TTestPower

SIMULATIONS = 4000       # seeded simulations of an interval's coverage: a standard error of 0.35%
COVERAGE_SLACK = 0.015   # about 4 standard errors of a coverage estimated from SIMULATIONS


def coverage(n, interval, seed):
    """Share of SIMULATIONS pairs of normal samples of n runs whose interval of the difference of
    the means holds the true difference 0."""
    rng = np.random.default_rng(seed)
    hits = 0
    for _ in range(SIMULATIONS):
        low, high = interval(rng.normal(0, 1, n), rng.normal(0, 1, n))
        hits += low <= 0 <= high
    return hits / SIMULATIONS


class EffectSizes(unittest.TestCase):

    def test_hedges_j_against_published_values(self):
        # Hedges and Olkin (1985), table 2: J(2) = 0.5642, J(10) = 0.9227; Borenstein et al. (2009),
        # section 4: d = 0.5970 with 50 + 50 runs (df 98) gives J = 0.9923 and g = 0.5924.
        self.assertAlmostEqual(inference.hedges_j(2), 0.5642, places=4)
        self.assertAlmostEqual(inference.hedges_j(10), 0.9227, places=4)
        self.assertAlmostEqual(inference.hedges_j(98), 0.9923, places=4)
        self.assertAlmostEqual(0.5970 * inference.hedges_j(98), 0.5924, places=4)
        self.assertTrue(math.isnan(inference.hedges_j(1)))   # no unbiased effect on 1 df

    def test_g_is_d_corrected(self):
        a, b = [1.0, 2.0, 3.0], [3.0, 4.0, 5.0]     # d = -2, df 4
        result = inference.welch(a, b)
        self.assertAlmostEqual(result["g"], -2.0 * inference.hedges_j(4), places=12)
        self.assertLess(abs(result["g"]), 2.0)

    def test_effect_interval_inverts_the_noncentral_t(self):
        t, df = 2.5, 12
        low, high = inference.noncentrality_interval(t, df)
        self.assertAlmostEqual(stats.nct.cdf(t, df, low), 0.975, places=8)
        self.assertAlmostEqual(stats.nct.cdf(t, df, high), 0.025, places=8)
        # The noncentral t interval of a one-sample g with 3 runs is wider than the normal
        # approximation (Hedges and Olkin's) promises: the old interval was too narrow.
        a = np.array([0.2, 0.5, 0.9])
        result = inference.one_sample(a)
        d = a.mean() / a.std(ddof=1)
        normal_half = 1.96 * math.sqrt(1 / 3 + d * d / 6)
        self.assertGreater(result["g_ci"][1] - result["g_ci"][0], 2 * normal_half)


class Tests(unittest.TestCase):

    def test_welch_is_scipys(self):
        a, b = [0.1, 0.4, 0.35, 0.8], [0.9, 1.3, 0.7]
        result = inference.welch(a, b)
        self.assertAlmostEqual(result["p"], stats.ttest_ind(a, b, equal_var=False).pvalue, places=12)
        self.assertEqual(inference.welch([1], [1, 2])["reason"], inference.ONE_RUN)

    def test_no_spread_is_not_certainty(self):
        """Two runs at 0.25 against two at 0.20: the old tests said p = 0 ("as in the paper")."""
        for result in (inference.welch([0.25, 0.25], [0.20, 0.20]),
                       inference.paired({1: 0.25, 2: 0.25}, {1: 0.20, 2: 0.20}),
                       inference.one_sample([0.05, 0.05])):
            self.assertEqual(result["reason"], inference.NO_SPREAD)
            self.assertTrue(math.isnan(result["p"]))
        # Rounding is not spread: means at a module cap summed in another order.
        rounded = [10.000000000000002, 10.0, 10.0]
        self.assertEqual(inference.welch(rounded, [10.0, 10.0, 10.0])["reason"], inference.NO_SPREAD)
        self.assertEqual(inference.paired(dict(enumerate(rounded)), {0: 10.0, 1: 10.0, 2: 10.0})["reason"],
                         inference.NO_SPREAD)
        self.assertTrue(math.isnan(inference.equivalence_independent(rounded, [10.0, 10.0, 10.0])))
        self.assertTrue(math.isnan(inference.equivalence_independent([10, 10, 10], [10, 10, 10])))
        self.assertTrue(math.isnan(inference.equivalence_paired({1: 10, 2: 10}, {1: 10, 2: 10})))

    def test_contrast_reduces_to_welch(self):
        """The contrast of four means (no library has it): with the two controls constant at 0 it
        is Welch's test of the other two, so scipy's p and Welch's interval."""
        a, c = np.array([0.5, 0.7, 0.65, 0.9]), np.array([0.3, 0.45, 0.2])
        zero = np.zeros(3)
        result = findings.contrast_test([a, zero, c, zero], float(a.mean() - c.mean()))
        self.assertAlmostEqual(result["p"], stats.ttest_ind(a, c, equal_var=False).pvalue, places=12)
        self.assertEqual(result["difference_ci"], inference.welch(a, c)["ci"])

    def test_paired_by_seed(self):
        a = {1: 0.5, 2: 0.9, 3: 0.4, 4: 0.8, 7: 2.0}
        b = {1: 0.3, 2: 0.6, 3: 0.35, 4: 0.5, 9: 0.1}
        result = inference.paired(a, b)
        x, y = [0.5, 0.9, 0.4, 0.8], [0.3, 0.6, 0.35, 0.5]
        self.assertEqual((result["pairs"], result["unpaired_a"], result["unpaired_b"]), (4, 1, 1))
        self.assertAlmostEqual(result["p"], stats.ttest_rel(x, y).pvalue, places=12)
        self.assertAlmostEqual(result["p_wilcoxon"], stats.wilcoxon(np.subtract(x, y)).pvalue, places=12)
        low, high = result["ci"]
        self.assertLess(low, result["difference"])
        self.assertGreater(high, result["difference"])

    def test_equivalence_is_statsmodels_tost(self):
        rng = np.random.default_rng(4)
        same = rng.normal(0, 1, 200), rng.normal(0, 1, 200)
        far = rng.normal(0, 1, 200), rng.normal(2, 1, 200)
        self.assertLess(inference.equivalence_independent(*same), 0.01)
        self.assertGreater(inference.equivalence_independent(*far), 0.99)

    def test_holm_is_statsmodels(self):
        adjusted = inference.holm([0.01, math.nan, 0.04, 0.03])
        self.assertAlmostEqual(adjusted[0], 0.03)
        self.assertTrue(math.isnan(adjusted[1]))
        self.assertAlmostEqual(adjusted[2], 0.06)
        self.assertAlmostEqual(adjusted[3], 0.06)


class RunIsTheUnit(unittest.TestCase):

    def test_run_level_test_keeps_its_false_positives(self):
        """Runs of 10 individuals with a within-run correlation of 0.2, 3 runs per system and no
        difference: a test of the pooled individuals rejected in about 26% of the studies, the
        test of the run means at most about 5%."""
        rng = np.random.default_rng(12)
        run_sd, individual_sd, runs, size, studies = math.sqrt(0.2), math.sqrt(0.8), 3, 10, 2000
        pooled = run_level = 0
        for _ in range(studies):
            systems = [rng.normal(0, run_sd, (runs, 1)) + rng.normal(0, individual_sd, (runs, size)) for _ in "ab"]
            pooled += stats.ttest_ind(systems[0].ravel(), systems[1].ravel()).pvalue < 0.05
            run_level += inference.welch(systems[0].mean(axis=1), systems[1].mean(axis=1))["p"] < 0.05
        self.assertGreater(pooled / studies, 0.2)
        self.assertLess(run_level / studies, inference.ALPHA + 0.01)

    def test_paired_equivalence_margin_is_in_units_of_g_z(self):
        a = {1: 1.0, 2: 2.0, 3: 3.0, 4: 4.0}
        b = {1: 1.1, 2: 1.9, 3: 3.05, 4: 4.1}
        result = inference.paired(a, b)
        x, y = np.array(list(a.values())), np.array(list(b.values()))
        self.assertAlmostEqual(result["equivalence_bound_z"],
                               0.5 * inference.pooled_sd(x, y) / np.std(x - y, ddof=1), places=12)


class Coverage(unittest.TestCase):
    """What the intervals promise: 95%."""

    def test_t_interval_covers_at_two_three_and_five_runs(self):
        # The percentile bootstrap covered 68%, 74% and 88% here (the review's simulation); Welch's
        # t interval covers at least 95% (more at 2 runs, where its few degrees of freedom are
        # conservative for equal spreads), and the t interval of one mean exactly 95%.
        for n in (2, 3, 5):
            got = coverage(n, lambda a, b: inference.welch(a, b)["ci"], seed=n)
            self.assertGreaterEqual(got, inference.CONFIDENCE - COVERAGE_SLACK, n)
            got = coverage(n, lambda a, b: inference.one_sample(a - b)["ci"], seed=n)
            self.assertAlmostEqual(got, inference.CONFIDENCE, delta=COVERAGE_SLACK, msg=n)

    def test_bca_coverage_is_what_the_report_states(self):
        rng = np.random.default_rng(7)
        hits, simulations = 0, 400
        for k in range(simulations):
            a, b = rng.normal(0, 1, inference.BCA_MIN_RUNS), rng.normal(0, 1, inference.BCA_MIN_RUNS)
            low, high = stats.bootstrap((a, b), lambda x, y, axis=-1: x.mean(axis) - y.mean(axis), method="BCa",
                                        n_resamples=999, random_state=np.random.default_rng(k)).confidence_interval
            hits += low <= 0 <= high
        # 400 simulations: a standard error of about 1.3%.
        self.assertAlmostEqual(hits / simulations, inference.BCA_COVERAGE, delta=0.04)
        self.assertEqual(inference.bca_interval((np.arange(3.0), np.arange(3.0)), lambda x, y: 0.0),
                         inference.NAN_PAIR)
        # The report's interval is that BCa: scipy's, seeded, on the runs' indices.
        a, b = rng.normal(0, 1, inference.BCA_MIN_RUNS), rng.normal(1, 1, inference.BCA_MIN_RUNS)
        ours = inference.bca_interval((a, b), lambda x, y: x.mean() - y.mean())
        direct = stats.bootstrap((a, b), lambda x, y: x.mean() - y.mean(), vectorized=False, method="BCa",
                                 n_resamples=inference.BOOTSTRAP_REPLICATES,
                                 random_state=np.random.default_rng(inference.BOOTSTRAP_SEED)).confidence_interval
        self.assertAlmostEqual(ours[0], direct.low, delta=0.05)
        self.assertAlmostEqual(ours[1], direct.high, delta=0.05)


class Power(unittest.TestCase):

    def test_textbook_run_counts(self):
        # Cohen (1988): d = 0.5, alpha 0.05, power 0.8 takes 64 per group, 34 for one sample or pairs.
        self.assertEqual(power.runs_to_detect(0.5, power.TWO_SAMPLE), 64)
        self.assertEqual(power.runs_to_detect(0.5, power.PAIRED), 34)
        self.assertEqual(power.runs_to_detect(1.0, power.TWO_SAMPLE),
                         math.ceil(TTestIndPower().solve_power(1.0, alpha=0.05, power=0.8)))
        self.assertEqual(power.runs_to_detect(1.0, power.ONE_SAMPLE),
                         math.ceil(TTestPower().solve_power(1.0, alpha=0.05, power=0.8)))
        self.assertGreater(power.runs_to_detect(1.0, power.TWO_SAMPLE, alpha=0.05 / 19),
                           power.runs_to_detect(1.0, power.TWO_SAMPLE))

    def test_no_effect_worth_a_study(self):
        self.assertIsNone(power.runs_to_detect(0.005, power.TWO_SAMPLE))    # would be ~600,000 runs
        self.assertIsNone(power.runs_to_detect(0.0, power.TWO_SAMPLE))
        row = {"reason": "", "p": 0.9, "p_holm": 1.0, "p_equivalence_holm": math.nan, "claim": verdicts.HIGHER,
               "difference": 0.001, "effect": 0.003, "power_kind": power.TWO_SAMPLE, "note": ""}
        self.assertEqual(verdicts.verdict_of(row, 0.05)["resolve_by"], verdicts.NO_STUDY)

    def test_equivalence_runs_use_z_of_one_minus_half_beta(self):
        z = stats.norm.ppf(0.95) + stats.norm.ppf(0.9)
        self.assertEqual(power.runs_for_equivalence(0.0, power.TWO_SAMPLE), math.ceil(2 * z * z / 0.25))
        self.assertIsNone(power.runs_for_equivalence(0.6, power.TWO_SAMPLE))

    def test_hotelling_power_in_one_dimension_is_the_t_tests(self):
        for d, n in ((1.0, 10), (0.6, 30)):
            self.assertAlmostEqual(power.hotelling_power(d * d, n, 1, 0.05), TTestIndPower().power(d, n, 0.05),
                                   places=6)

    def test_unbiased_mahalanobis(self):
        rng = np.random.default_rng(3)
        values = [power.unbiased_mahalanobis2(findings.hotelling(rng.normal(0, 1, (8, 2)),
                                                                 rng.normal([1, 0], 1, (8, 2)))["d2"], 8, 8, 2)
                  for _ in range(2000)]
        raw = [findings.hotelling(rng.normal(0, 1, (8, 2)), rng.normal([1, 0], 1, (8, 2)))["d2"] for _ in range(2000)]
        self.assertAlmostEqual(np.mean(values), 1.0, delta=0.12)   # the true D^2; clipped at 0 only rarely
        self.assertGreater(np.mean(raw), 1.5)
        paired = [power.unbiased_mahalanobis2_paired(
            pca.hotelling_paired(rng.normal([1, 0], 1, (10, 2)))["d2"], 10, 2) for _ in range(2000)]
        self.assertAlmostEqual(np.mean(paired), 1.0, delta=0.1)


class Hotelling(unittest.TestCase):

    def test_separated_and_not(self):
        rng = np.random.default_rng(5)
        apart = findings.hotelling(rng.normal(0, 1, (10, 2)), rng.normal(3, 1, (10, 2)))
        together = findings.hotelling(rng.normal(0, 1, (10, 2)), rng.normal(0, 1, (10, 2)))
        self.assertLess(apart["p"], 1e-4)
        self.assertGreater(together["p"], 0.01)
        self.assertGreater(apart["distance"], together["distance"])

    def test_statsmodels_two_sample_t2_is_the_formula(self):
        rng = np.random.default_rng(8)
        a, b = rng.normal(0, 1, (7, 2)), rng.normal(0.8, 1, (9, 2))
        result = findings.hotelling(a, b)
        t2 = 7 * 9 / 16 * result["d2"]
        self.assertAlmostEqual(result["p"], stats.f.sf(t2 * 13 / (2 * 14), 2, 13), places=10)

    def test_paired_t2_is_the_one_sample_formula(self):
        # T^2 = n D_z^2 and (n - p) / (p (n - 1)) T^2 ~ F(p, n - p) (Hotelling 1931).
        rng = np.random.default_rng(9)
        differences = rng.normal([0.5, 0.2], 1, (8, 2))
        result = pca.hotelling_paired(differences)
        self.assertAlmostEqual(result["p"], stats.f.sf(6 / (2 * 7) * 8 * result["d2"], 2, 6), places=10)
        self.assertAlmostEqual(power.hotelling_power(0.49, 12, 1, 0.05, paired=True),
                               TTestPower().power(0.7, 12, 0.05), places=6)
        self.assertTrue(pca.hotelling_paired(np.array([[1.0, 1.0], [2.0, 2.0], [3.0, 3.0], [4.0, 4.0]]))["singular"])

    def test_singular_covariance_is_not_distance_zero(self):
        """Two groups on parallel lines, perfectly separated across them: the pseudo-inverse gave
        D = 0 (the difference lies where the pooled covariance has no variance)."""
        a = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])
        result = findings.hotelling(a, a + np.array([1.0, -1.0]))
        self.assertTrue(result["singular"])
        self.assertTrue(math.isnan(result["distance"]))


def fake_run(generations):
    """A run whose generation g holds newborns with these (tree distance, fitness after) pairs."""
    records = [SimpleNamespace(index=g) for g in range(len(generations))]
    robots = {g: [SimpleNamespace(tree_distance=d, fitness_after=f) for d, f in pairs]
              for g, pairs in enumerate(generations)}
    return SimpleNamespace(generations=records, newborns=lambda g: robots[g])


class WithinGenerations(unittest.TestCase):

    def test_drift_between_generations_is_not_a_correlation(self):
        # Within each generation the closer are fitter (r = -1); across them distance and fitness
        # both grow, so a correlation of the pooled newborns would be positive.
        generations = [[(0, 0.0)] * 4] + [[(g + k, g - 0.1 * k) for k in range(5)] for g in range(1, 6)]
        run = fake_run(generations)
        self.assertAlmostEqual(endpoints.distance_fitness_correlation(run), -1.0, places=6)
        pooled = np.array([p for gen in generations[1:] for p in gen], dtype=float)
        self.assertGreater(np.corrcoef(pooled[:, 0], pooled[:, 1])[0, 1], 0)

    def test_fisher_z_weighted_by_n_minus_3(self):
        rng = np.random.default_rng(2)
        first = [(float(d), float(d) + rng.normal(0, 2)) for d in range(10)]
        second = [(float(d), -float(d) + rng.normal(0, 1)) for d in range(5)]
        small = [(1.0, 1.0), (2.0, 0.5), (3.0, 0.7)]           # 3 newborns: no weight, left out
        run = fake_run([[(0, 0.0)] * 4, first, second, small])
        r1, r2 = (np.corrcoef(np.array(g).T)[0, 1] for g in (first, second))
        expected = math.tanh((7 * math.atanh(r1) + 2 * math.atanh(r2)) / 9)
        self.assertAlmostEqual(endpoints.distance_fitness_correlation(run), expected, places=12)


class SeveralSystemsTogether(unittest.TestCase):

    def test_one_value_per_seed_the_mean_of_its_systems(self):
        # Two systems of three seeds: tested together, the three seeds' means, not six runs as if
        # independent (the systems of one seed share generation 0).
        values = {"lamarckian": [0.1, 0.3, 0.2], "darwinian": [0.3, 0.1, 0.6]}
        systems = {name: SimpleNamespace(runs=[SimpleNamespace(seed=s + 1, value=v) for s, v in enumerate(vs)])
                   for name, vs in values.items()}
        row = findings.one_group("gain", "iii", "together", "", verdicts.HIGHER, systems,
                                 ("lamarckian", "darwinian"), lambda run: run.value, lambda values: "")
        seeds = np.array([0.2, 0.2, 0.4])
        self.assertEqual(row["seeds"], 3)
        self.assertAlmostEqual(row["p"], stats.ttest_1samp(seeds, 0.0).pvalue, places=12)
        self.assertAlmostEqual(row["p_wilcoxon"], stats.wilcoxon(seeds).pvalue, places=12)
        self.assertAlmostEqual(row["difference"], seeds.mean(), places=12)


class EfficiencySentence(unittest.TestCase):

    def test_both_systems_are_measured_the_same_way(self):
        # Both reach the Darwinian final value at generation 0: no saving may be claimed against
        # the Darwinian final generation's evaluations.
        from lamarck_report import page
        summary = {"systems": {}, "findings": {"rows": []}, "learning_delta": {"percent_above_own_control": {}},
                   "efficiency": {"darwinian_final_generation": 4, "darwinian_final_mean_max_fitness": 0.3,
                                  "darwinian_final_evaluations": 1500.0, "lamarckian_generation_reaching_it": 0,
                                  "lamarckian_evaluations_by_then": 700.0, "darwinian_generation_reaching_it": 0,
                                  "darwinian_evaluations_by_then": 700.0}}
        sentence = next(line for line in page.findings(summary) if "Darwinian final value" in line)
        self.assertIn("at generation 0 in the Lamarckian runs, after 700 evaluations per run", sentence)
        self.assertIn("at generation 0 in the Darwinian runs, after 700", sentence)
        self.assertNotIn("1,500", sentence)


class LearningDeltaSentence(unittest.TestCase):

    def test_a_delta_below_the_control_is_lower_not_negatively_higher(self):
        from lamarck_report import page
        summary = {"systems": {}, "findings": {"rows": []}, "efficiency": None,
                   "learning_delta": {"percent_above_own_control": {"lamarckian": 14.0, "darwinian": -15.2},
                                      "control_of": {"lamarckian": "fixed_body_lamarckian",
                                                     "darwinian": "fixed_body_darwinian"}}}
        lines = page.findings(summary)
        self.assertIn("Mean learning delta of lamarckian (mean over runs) is 14% higher than that of its "
                      "fixed-body control (fixed_body_lamarckian).", lines)
        self.assertIn("Mean learning delta of darwinian (mean over runs) is 15% lower than that of its "
                      "fixed-body control (fixed_body_darwinian).", lines)


if __name__ == "__main__":
    unittest.main()

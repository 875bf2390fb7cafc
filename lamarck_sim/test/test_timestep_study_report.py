#!/usr/bin/env python3
"""timestep_study_report.py on a small synthetic study: Spearman's rho with tied fitness values,
the noise floor and the pass line, a setting failing each of the three criteria alone, the choice
being the fastest passing setting, the armature table, "choice: none" with exit status 1, and
exit status 2 for a CSV that is no study. Then the whole study (timestep_study.sh: the program's
CSV and this report) at a duration short enough for a test."""
import importlib.util
import io
import math
import os
import subprocess
import tempfile
import unittest
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"
ROOT = Path(__file__).resolve().parents[2]


def load_script(name):
    spec = importlib.util.spec_from_file_location(name, SCRIPTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


report = load_script("timestep_study_report")

META = {"seed": 7, "threads": 2, "duration": 40, "config": "config/paper.yaml", "bodies_screened": 12,
        "brains_per_body": 3, "moving_distance": 0.1, "screen_timestep": 0.0005, "screen_integrator": "Euler"}
ROBOTS = [("plus", "file"), ("snake", "file"), ("random_3_0", "random"), ("random_5_1", "random"),
          ("random_8_0", "random"), ("random_9_2", "random")]
# The reference's fitness values, two of them tied: ranks 1, 2.5, 2.5, 4, 5, 6.
REF = [0.1, 0.2, 0.2, 0.3, 0.4, 0.5]
NOISE = [0.001, 0.002, 0.002, 0.001, 0.003, 0.001]  # median 0.0015: the pass line is 0.0045


def shifted(deltas):
    return [f + d for f, d in zip(REF, deltas)]


def outcomes(fitness, seconds, distances=None, unstable=()):
    rows = []
    for r, f in enumerate(fitness):
        bad = r in unstable
        rows.append(dict(fitness=math.nan if bad else f, distance=(distances or [0.5] * len(fitness))[r],
                         stable=0 if bad else 1, seconds=seconds / 10 if bad else seconds,
                         problem="MuJoCo warning: Nan; Inf or huge value in QACC" if bad else ""))
    return rows


# (timestep, integrator, armature, role, outcomes)
SETTINGS = [
    (0.0005, "RK4", 0, "reference", outcomes(REF, 4.0, distances=[0.05, 0.3, 0.2, 0.01, 0.5, 0.6])),
    (0.00025, "RK4", 0, "noise", outcomes(shifted(NOISE), 8.0)),
    # passes: order and tie kept, median |dF| 0.0015
    (0.001, "RK4", 0, "candidate", outcomes(shifted([0.002, 0.001, 0.001, -0.002, 0.002, 0.001]), 2.0)),
    # passes, and is the fastest that does: the choice
    (0.0005, "Euler", 0, "candidate", outcomes(shifted([0.003] * 6), 1.0)),
    # fails (a) alone: the last two robots swap places (rho 16/17), median |dF| 0
    (0.002, "Euler", 0, "candidate", outcomes(REF[:4] + [0.46, 0.44], 0.3)),
    # fails (b) alone: every fitness 0.01 higher (rho 1)
    (0.004, "Euler", 0, "candidate", outcomes(shifted([0.01] * 6), 0.2)),
    # fails (c) alone: one robot unstable, the others as the reference; one core flew away
    (0.004, "implicit", 0, "candidate", outcomes(REF, 0.1, distances=[0.5, 0.5, 20.0, 0.5, 0.5, 0.5], unstable={0})),
    # the armature's reference, and a setting at its armature equal to it
    (0.0005, "RK4", 0.002, "armature_reference", outcomes(shifted([0.02] * 6), 4.4)),
    (0.004, "RK4", 0.002, "candidate", outcomes(shifted([0.02] * 6), 0.5)),
]


def study_csv(settings=SETTINGS, meta=META):
    lines = ["# %s: %s" % (k, v) for k, v in meta.items()]
    lines.append(",".join(report.COLUMNS))
    for s, (timestep, integrator, armature, role, rows) in enumerate(settings):
        for (robot, origin), o in zip(ROBOTS, rows):
            lines.append("%d,%s,%r,%s,%r,%s,%s,5,2,%r,%r,%d,%r,%s" % (
                s, role, timestep, integrator, armature, robot, origin, o["fitness"], o["distance"], o["stable"],
                o["seconds"], o["problem"]))
    return "\n".join(lines) + "\n"


def evaluate(text):
    warnings = io.StringIO()
    study = report.read_study(io.StringIO(text))
    return study, report.evaluate(study, warnings), warnings.getvalue()


def run_main(text):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "study.csv")
        with open(path, "w") as f:
            f.write(text)
        out, err = io.StringIO(), io.StringIO()
        with redirect_stdout(out), redirect_stderr(err):
            status = report.main([path])
    return status, out.getvalue(), err.getvalue()


class ReportTest(unittest.TestCase):
    def setUp(self):
        self.study, self.report, self.warnings = evaluate(study_csv())
        self.rows = {row.setting.label(): row for row in self.report.rows}

    def test_spearman_uses_average_ranks_for_ties(self):
        self.assertAlmostEqual(self.rows["Euler 0.002 s"].rho, 16.0 / 17.0, places=12)
        self.assertAlmostEqual(report.spearman([1, 2, 2, 3], [1, 2, 2, 3]), 1.0, places=12)
        # ranks 1, 2.5, 2.5, 4 against 1, 2, 3, 4: 4.5 / sqrt(4.5 * 5)
        self.assertAlmostEqual(report.spearman([1, 2, 2, 3], [1, 2, 3, 4]), 4.5 / math.sqrt(4.5 * 5.0), places=12)
        self.assertTrue(math.isnan(report.spearman([1, 1, 1], [1, 2, 3])))
        self.assertTrue(math.isnan(report.spearman([1], [1])))

    def test_noise_floor_and_pass_line(self):
        self.assertAlmostEqual(self.report.noise_floor, 0.0015, places=12)
        self.assertAlmostEqual(self.report.threshold, 0.0045, places=12)
        self.assertEqual((self.report.comparable, self.report.moving), (6, 4))

    def test_each_criterion_fails_a_setting_alone(self):
        rho = self.rows["Euler 0.002 s"]
        self.assertEqual((rho.passed, rho.median_diff, rho.unstable), (False, 0.0, 0))
        diff = self.rows["Euler 0.004 s"]
        self.assertFalse(diff.passed)
        self.assertAlmostEqual(diff.rho, 1.0, places=12)
        self.assertAlmostEqual(diff.median_diff, 0.01, places=12)
        unstable = self.rows["implicit 0.004 s"]
        self.assertFalse(unstable.passed)
        self.assertEqual((unstable.unstable, unstable.flown_off, unstable.compared), (1, 1, 5))
        self.assertAlmostEqual(unstable.rho, 1.0, places=12)
        self.assertEqual(unstable.median_diff, 0.0)
        self.assertEqual(unstable.cost, 0.1)  # the unstable run's shorter time is not the cost
        self.assertTrue(self.rows["RK4 0.001 s"].passed)
        self.assertAlmostEqual(self.rows["RK4 0.001 s"].median_diff, 0.0015, places=12)

    def test_the_choice_is_the_fastest_passing_setting(self):
        passing = [row.setting.label() for row in self.report.rows if row.passed]
        self.assertEqual(passing, ["RK4 0.0005 s", "RK4 0.00025 s", "RK4 0.001 s", "Euler 0.0005 s"])
        self.assertEqual(self.report.choice.setting.label(), "Euler 0.0005 s")
        self.assertEqual(self.rows["Euler 0.0005 s"].speedup, 4.0)
        self.assertEqual(report.choice_line(self.report.choice), "choice: timestep 0.0005 integrator Euler armature 0")

    def test_armature_settings_against_their_own_reference(self):
        self.assertEqual(len(self.report.armature_tables), 1)
        base, rows = self.report.armature_tables[0]
        self.assertEqual(base.label(), "RK4 0.0005 s, armature 0.002")
        self.assertEqual([row.setting.label() for row in rows],
                         ["RK4 0.0005 s, armature 0.002", "RK4 0.004 s, armature 0.002"])
        self.assertEqual([row.median_diff for row in rows], [0.0, 0.0])
        self.assertEqual(rows[1].speedup, 8.0)  # still against the reference without armature
        self.assertFalse(self.rows["RK4 0.004 s, armature 0.002"].passed)

    def test_the_printed_report(self):
        status, out, err = run_main(study_csv())
        self.assertEqual((status, err), (0, ""))
        lines = out.splitlines()
        self.assertEqual(lines[0], "# Physics timestep study")
        self.assertIn("- robots: 6 (2 example robot files, 4 random bodies with N(0, 1) CPG brains, seed 7; 12 random "
                      "bodies screened at Euler 0.0005 s, up to 3 brains each, keeping those that end > 0.1 m from "
                      "the start)", lines)
        self.assertIn("- moving > 0.1 m in the reference: 4 of 6", lines)
        self.assertIn("- pass: Spearman >= 0.95, median |dF| <= min(3 x noise floor, 0.05) = 0.00450, no unstable "
                      "robot", lines)
        self.assertIn("| Euler 0.002 s | 0.300 | 13.33 | 0.9412 | 0.0000 | 0.0600 | 0 | 0 | no |", lines)
        self.assertIn("| implicit 0.004 s | 0.100 | 40.00 | 1.0000 | 0.0000 | 0.0000 | 1 | 1 | no |", lines)
        self.assertIn("| RK4 0.004 s, armature 0.002 | 0.500 | 8.00 | 1.0000 | 0.0000 | 0.0000 | 0 | 0 |", lines)
        self.assertEqual(lines[-1], "choice: timestep 0.0005 integrator Euler armature 0")

    def test_an_unstable_reference_robot_is_left_out_and_named(self):
        settings = list(SETTINGS)
        timestep, integrator, armature, role, rows = settings[0]
        settings[0] = (timestep, integrator, armature, role, outcomes(REF, 4.0, unstable={5}))
        study, result, warnings = evaluate(study_csv(settings))
        self.assertIn("the reference is unstable for random_9_2: MuJoCo warning", warnings)
        self.assertEqual(result.comparable, 5)
        self.assertEqual(result.rows[0].unstable, 1)
        self.assertFalse(result.rows[0].passed)
        self.assertEqual(result.rows[2].compared, 5)

    def test_no_passing_setting_is_exit_status_1(self):
        # No noise floor (the finer step unstable for every robot): nothing can pass (b).
        settings = list(SETTINGS)
        settings[1] = (0.00025, "RK4", 0, "noise", outcomes(REF, 8.0, unstable=set(range(6))))
        status, out, _ = run_main(study_csv(settings))
        self.assertEqual(status, 1)
        self.assertIn("noise floor, median |F(RK4 0.00025 s) - F(reference)|: n/a", out)
        self.assertEqual(out.splitlines()[-1], "choice: none (not even the reference passed)")

    def test_a_csv_that_is_no_study_is_exit_status_2(self):
        meta = dict(META)
        del meta["threads"]
        status, out, err = run_main(study_csv(meta=meta))
        self.assertEqual((status, out), (2, ""))
        self.assertIn("no '# threads: ...' line", err)
        status, _, err = run_main(study_csv().replace("noise", "candidate"))
        self.assertEqual(status, 2)
        self.assertIn("0 settings have the role 'noise'", err)
        status, _, err = run_main(study_csv().replace(",fitness,", ",F,"))
        self.assertEqual(status, 2)
        self.assertIn("the header is not", err)


class WholeStudyTest(unittest.TestCase):
    """timestep_study.sh end to end: the example robots at every setting for 0.5 s each."""

    def test_the_study_writes_its_csv_and_prints_a_choice(self):
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "study.csv")
            done = subprocess.run([str(SCRIPTS / "timestep_study.sh"), "--robots", "1", "--duration", "0.5",
                                   "--details", path], capture_output=True, text=True, timeout=600)
            self.assertIn(done.returncode, (0, 1), done.stderr)
            with open(path) as f:
                study = report.read_study(f)
        self.assertEqual(study.settings[0].label(), "RK4 0.0005 s")
        self.assertEqual([s.role for s in study.settings].count("armature_reference"), 1)
        robots = len(study.outcomes[0])
        self.assertGreaterEqual(robots, 1)
        self.assertTrue(all(len(rows) == robots for rows in study.outcomes))
        self.assertEqual(study.meta["duration"], "0.5")
        lines = done.stdout.splitlines()
        self.assertEqual(lines[0], "# Physics timestep study")
        self.assertTrue(lines[-1].startswith("choice: "), done.stdout)
        self.assertEqual(done.returncode == 0, not lines[-1].startswith("choice: none"))


if __name__ == "__main__":
    unittest.main()

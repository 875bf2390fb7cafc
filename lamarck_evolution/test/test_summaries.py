#!/usr/bin/env python3
"""Run summaries (lamarck_report.summaries, scripts/run_summary): a summary read back is the run
its bag holds, the report's findings from summaries equal those from the bags, a summary names
its run's identity and cost, `run_summary compare` names every value two summaries of one run
disagree on (timings aside), and `run_summary state` knows a finished run of a study's
configuration from another run or configuration.

    source devel/setup.bash && /usr/bin/python3 lamarck_evolution/test/test_summaries.py

Synthetic bags (make_test_bags.py); no ROS master.
"""

import json
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from report_test_helpers import SCRIPTS, load_script  # noqa: E402

from lamarck_report import command, summaries  # noqa: E402
from lamarck_report.runs import Notes, ReportError, read_run  # noqa: E402

make_test_bags = load_script("make_test_bags")
RUN_SUMMARY = SCRIPTS / "run_summary"


def run_summary(*arguments):
    return subprocess.run([sys.executable, str(RUN_SUMMARY), *map(str, arguments)], capture_output=True, text=True,
                          timeout=120)


class Summaries(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_summaries_"))
        settings = make_test_bags.Settings(population=6, offspring=3, generations=4, samples=4, motions=False)
        cls.truths = make_test_bags.make_bags(cls.tmp / "bags", runs=3, systems=("lamarckian", "darwinian"),
                                              seed=5, settings=settings)
        cls.bags = [Path(t.bag) for t in cls.truths]
        cls.dir = cls.tmp / "summaries"
        for bag in cls.bags:
            result = run_summary("write", bag, "--out", cls.dir / (bag.stem + ".json"), "--commit", "abc123")
            assert result.returncode == 0, result.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_a_summary_read_back_is_the_run_of_its_bag(self):
        for bag in self.bags:
            from_bag = read_run(bag, Notes())
            from_summary = summaries.summary_to_run(summaries.read_summary(self.dir / (bag.stem + ".json")), "x")
            self.assertEqual((from_summary.mode, from_summary.seed, from_summary.config),
                             (from_bag.mode, from_bag.seed, from_bag.config))
            self.assertEqual(from_summary.generations, from_bag.generations)
            self.assertEqual(sorted(from_summary.robots), sorted(from_bag.robots))
            for i, robot in from_bag.robots.items():
                kept = from_summary.robots[i]
                for field in ("generation", "parent_ids", "fitness_before", "fitness_after", "was_learned",
                              "evaluations", "traits", "tree_distance", "body", "written_back", "learning_curve",
                              "fitness_twin", "inheritance_gain"):
                    self.assertEqual(getattr(kept, field), getattr(robot, field), f"{bag.name} {i} {field}")

    def test_findings_from_summaries_equal_those_from_the_bags(self):
        from_bags = command.make_report(self.bags, self.tmp / "report_bags", robot_pictures=False)
        from_summaries = command.make_report([self.dir], self.tmp / "report_summaries", from_summaries=True)
        self.assertEqual(json.dumps(from_summaries["findings"], sort_keys=True),
                         json.dumps(from_bags["findings"], sort_keys=True))
        self.assertEqual(from_summaries["systems"].keys(), from_bags["systems"].keys())

    def test_the_report_command_takes_summaries(self):
        out = self.tmp / "cli_report"
        result = subprocess.run([sys.executable, str(SCRIPTS / "report.py"), "--summaries", str(self.dir),
                                 "--out", str(out)], capture_output=True, text=True, timeout=600)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("Final mean fitness", result.stdout)
        self.assertTrue((out / "summary.json").is_file())

    def test_a_summary_names_its_run_and_its_cost(self):
        bag = self.bags[0]
        doc = summaries.read_summary(self.dir / (bag.stem + ".json"))
        run = read_run(bag, Notes())
        self.assertEqual((doc["mode"], doc["seed"], doc["commit"]), (run.mode, run.seed, "abc123"))
        self.assertEqual(doc["bag"]["sha256"], summaries.file_digest(bag))
        self.assertEqual(doc["evaluations"], run.final.evaluations)
        self.assertEqual(doc["wall_seconds"], run.final.wall_seconds)
        self.assertEqual(len(doc["config_digest"]), 64)
        self.assertAlmostEqual(doc["values"]["final_mean_fitness"], run.final.mean_fitness, places=12)
        self.assertIn("inheritance_gain", doc["values"])
        self.assertLess((self.dir / (bag.stem + ".json")).stat().st_size, 64 * 1024)

    def test_timing_aside_two_summaries_of_one_run_are_equal(self):
        doc = summaries.read_summary(self.dir / (self.bags[0].stem + ".json"))
        other = json.loads(json.dumps(doc))
        other["wall_seconds"] += 5.0
        other["started"] = "another day"
        other["generation_records"][0]["wall_seconds"] += 1.0
        self.assertEqual(summaries.comparable(other), summaries.comparable(doc))
        other["robots"][0]["fitness_after"] += 1e-9
        self.assertNotEqual(summaries.comparable(other), summaries.comparable(doc))

    def test_compare_names_each_value_that_differs_and_no_timing(self):
        bag = self.bags[0]
        summary = self.dir / (bag.stem + ".json")
        doc = summaries.read_summary(summary)
        again = json.loads(json.dumps(doc))
        again["wall_seconds"] += 5.0
        again["commit"] = "def456"
        again["generation_records"][1]["wall_seconds"] += 1.0
        made_again = self.tmp / "made_again.json"
        made_again.write_text(json.dumps(again))
        for other in (made_again, bag):  # a bag is summarised on the fly
            result = run_summary("compare", summary, other)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            self.assertTrue(result.stdout.startswith(f"the same run: {doc['mode']} seed {doc['seed']}"), result.stdout)
        # The count is of the leaves compared: every value of maps and lists, timings aside.
        self.assertEqual(summaries.value_count({"a": [1, {"b": 2, "c": [3, 4]}], "d": None}), 5)
        self.assertIn(f"{summaries.value_count(summaries.comparable(doc))} values equal", result.stdout)
        again["robots"][2]["fitness_after"] += 1e-12
        again["values"]["final_mean_fitness"] = None
        del again["generation_records"][-1]
        made_again.write_text(json.dumps(again))
        found = {path for path, _, _ in summaries.summary_differences(doc, again)}
        self.assertEqual(found, {"robots[2].fitness_after", "values.final_mean_fitness",
                                 "generation_records (length)"})
        result = run_summary("compare", summary, made_again)
        self.assertEqual(result.returncode, 1)
        self.assertIn("3 values differ", result.stdout)
        self.assertIn("robots[2].fitness_after", result.stdout)
        # An int where a float was is a difference too: the run must repeat every bit.
        self.assertEqual([p for p, _, _ in summaries.differences({"a": 1}, {"a": 1.0})], ["a"])
        self.assertEqual(list(summaries.differences({"r": float("nan")}, {"r": float("nan")})), [])
        missing = run_summary("compare", summary, self.tmp / "none.json")
        self.assertEqual(missing.returncode, 1)
        self.assertEqual(len(missing.stderr.strip().splitlines()), 1, missing.stderr)

    def test_state_knows_a_finished_run_of_the_study(self):
        bag = self.bags[0]
        run = read_run(bag, Notes())
        plan = self.tmp / "plan.json"
        plan.write_text(json.dumps({"config": run.config}))
        summary = self.dir / (bag.stem + ".json")
        for path in (summary, bag):
            result = run_summary("state", path, "--mode", run.mode, "--seed", run.seed, "--plan", plan)
            self.assertEqual(result.stdout.strip(), "finished", result.stderr)
            other_seed = run_summary("state", path, "--mode", run.mode, "--seed", run.seed + 100, "--plan", plan)
            self.assertTrue(other_seed.stdout.startswith("foreign a run of mode"), other_seed.stdout)
        changed = json.loads(json.dumps(run.config))
        changed["evolution"]["population"] = run.config["evolution"]["population"] + 1
        plan.write_text(json.dumps({"config": changed}))
        result = run_summary("state", summary, "--mode", run.mode, "--seed", run.seed, "--plan", plan)
        self.assertTrue(result.stdout.startswith("foreign recorded with evolution.population"), result.stdout)
        missing = run_summary("state", self.tmp / "none.json", "--mode", run.mode, "--seed", 1, "--plan", plan)
        self.assertEqual(missing.stdout.strip(), "missing")

    def test_cpu_use_from_the_times_of_bash(self):
        use = summaries.cpu_use("1m30.5s 0m9.5s", 50.0, 2)
        self.assertEqual(use["cpu_seconds"], 100.0)
        self.assertEqual(use["share"], 1.0)
        with self.assertRaises(ReportError):
            summaries.cpu_use("90 seconds", 50.0, 2)

    def test_bad_summaries_are_refused_in_one_line(self):
        bad = self.tmp / "bad"
        bad.mkdir(exist_ok=True)
        (bad / "garbage.json").write_text("{not json")
        with self.assertRaises(ReportError):
            summaries.read_runs([bad])
        (bad / "garbage.json").write_text(json.dumps({"format": 99}))
        with self.assertRaises(ReportError):
            summaries.read_runs([bad])
        with self.assertRaises(ReportError):
            summaries.read_runs([self.tmp / "nowhere"])
        result = run_summary("write", self.tmp / "nowhere.bag", "--out", self.tmp / "x.json")
        self.assertEqual(result.returncode, 1)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse((self.tmp / "x.json").exists())
        # A plan that is not plan_study's JSON: one line, no traceback.
        (bad / "plan.json").write_text("")
        result = run_summary("state", bad / "garbage.json", "--mode", "lamarckian", "--seed", 1, "--plan",
                             bad / "plan.json")
        self.assertEqual(result.returncode, 1)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("not the JSON of plan_study --json", result.stderr)


if __name__ == "__main__":
    unittest.main()

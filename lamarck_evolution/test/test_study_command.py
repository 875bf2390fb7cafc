#!/usr/bin/env python3
"""scripts/run_study.sh and plan_study on a tiny configuration (config/test_evolution.yaml: 4 + 2
bodies of 16 evaluations of 2 s): the study runs its systems, writes their bags and the report
with the findings, prints its progress line, skips finished runs when started again, and exits
non-zero, naming the run, when a run fails, after the others have finished. plan_study counts
the configuration's evaluations and measures its physics.

    source devel/setup.bash && /usr/bin/python3 lamarck_evolution/test/test_study_command.py

Starts real roslaunch runs (each with its own master on a free port); about a minute.
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from pathlib import Path

from lamarck_report import summaries
from lamarck_report.runs import Notes, read_run

REPO = Path(__file__).resolve().parents[2]
STUDY = REPO / "scripts" / "run_study.sh"
PLAN = REPO / "lamarck_evolution" / "scripts" / "plan_study"
TINY = REPO / "config" / "test_evolution.yaml"
# TINY in a world that changes: its list of environments names only some keys of each.
CHANGING = REPO / "config" / "test_environment.yaml"


def study(config, out, *arguments, timeout=600):
    environment = dict(os.environ, LAMARCK_STUDY_PROGRESS_INTERVAL="1", LAMARCK_PROGRESS_DISPLAY="0")
    return subprocess.run(["bash", str(STUDY), str(config), str(out), *arguments, "--no-pictures"],
                          capture_output=True, text=True, timeout=timeout, env=environment)


class StudyCommand(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_study_"))
        cls.out = cls.tmp / "study"
        cls.first = study(TINY, cls.out, "--seeds", "1", "--systems", "lamarckian,darwinian")
        cls.second = study(TINY, cls.out, "--seeds", "1", "--systems", "lamarckian,darwinian")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_runs_every_system_and_reports(self):
        self.assertEqual(self.first.returncode, 0, self.first.stdout + self.first.stderr)
        for mode in ("lamarckian", "darwinian"):
            bag = self.out / f"{mode}_1.bag"
            self.assertTrue(bag.is_file(), bag)
            run = read_run(bag, Notes())
            self.assertEqual((run.mode, run.seed), (mode, 1))
            self.assertEqual(len(run.generations), 2)           # the configuration's generations
            self.assertTrue((self.out / "logs" / f"{mode}_1.log").is_file())
            self.assertIn(f"finished {mode} seed 1", self.first.stdout)
        summary = json.loads((self.out / "report" / "summary.json").read_text())
        self.assertEqual(sorted(summary["systems"]), ["darwinian", "lamarckian"])
        self.assertEqual(len(summary["findings"]["rows"]), 25)   # (iii) gain: 4 rows, (vii): 3
        self.assertTrue((self.out / "report" / "index.html").is_file())
        self.assertIn("report: ", self.first.stdout)

    def test_prints_one_progress_line_for_the_study(self):
        lines = [line for line in self.first.stdout.splitlines() if line.startswith("study: ")]
        progress = [line for line in lines
                    if re.match(r"study: \d+/2 runs done, \d+ running \| [\d.]+ evaluations/s \| "
                                r".* left \| .* so far$", line)]
        self.assertTrue(progress, self.first.stdout)
        self.assertTrue(progress[-1].startswith("study: 2/2 runs done, 0 running"), progress[-1])
        self.assertNotIn("evolver: ", self.first.stdout)       # the runs' own lines go to their logs

    def test_started_again_skips_finished_runs(self):
        self.assertEqual(self.second.returncode, 0, self.second.stdout + self.second.stderr)
        for mode in ("lamarckian", "darwinian"):
            self.assertIn(f"skipped {mode} seed 1: its bag is finished", self.second.stdout)
        self.assertNotIn("started ", self.second.stdout)


class StudyInAChangingWorld(unittest.TestCase):

    def test_a_finished_run_with_a_list_of_sections_is_known_as_finished(self):
        with tempfile.TemporaryDirectory(prefix="test_study_changing_") as tmp:
            first = study(CHANGING, Path(tmp) / "out", "--seeds", "1", "--systems", "darwinian")
            self.assertEqual(first.returncode, 0, first.stdout + first.stderr)
            self.assertIn("finished darwinian seed 1", first.stdout)
            again = study(CHANGING, Path(tmp) / "out", "--seeds", "1", "--systems", "darwinian")
            self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
            self.assertIn("skipped darwinian seed 1: its bag is finished", again.stdout)


class StudyFailures(unittest.TestCase):

    def setUp(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="test_study_fail_"))

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def test_a_run_that_fails_is_named_and_fails_the_study(self):
        # The evolver refuses a population of 1: its run dies at once, and leaves no bag.
        broken = self.tmp / "broken.yaml"
        broken.write_text(f"base: {TINY}\nevolution:\n  population: 1\n  offspring: 1\n")
        result = study(broken, self.tmp / "out", "--seeds", "1", "--systems", "darwinian")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("FAILED: darwinian seed 1: roslaunch exit", result.stderr)
        self.assertIn("no bag", result.stderr)
        self.assertIn("1 of 1 runs failed", result.stderr)

    def test_the_others_finish_and_are_reported(self):
        # A bag of another seed where darwinian_1.bag belongs: that run is refused, the other runs.
        out = self.tmp / "out"
        first = study(TINY, self.tmp / "seed2", "--seeds", "2", "--systems", "darwinian", "--parallel", "1")
        self.assertEqual(first.returncode, 0, first.stdout + first.stderr)
        out.mkdir()
        shutil.copy(self.tmp / "seed2" / "darwinian_2.bag", out / "darwinian_1.bag")
        result = study(TINY, out, "--seeds", "1", "--systems", "lamarckian,darwinian")
        self.assertEqual(result.returncode, 1, result.stdout + result.stderr)
        self.assertIn("FAILED: darwinian seed 1", result.stderr)
        self.assertIn("seed 2", result.stderr)
        self.assertIn("finished lamarckian seed 1", result.stdout)
        self.assertIn("the report covers the 1 finished runs only", result.stderr)
        summary = json.loads((out / "report" / "summary.json").read_text())
        self.assertEqual(summary["bags"], [str(out / "lamarckian_1.bag")])

    def test_bad_arguments(self):
        for arguments in ((), ("--systems", "lamarckian"), ("--seeds", "1", "--systems", "baldwinian"),
                          ("--seeds", "0"), ("--seeds", "5-3"), ("--seeds", "1,,2"), ("--seeds", "a")):
            result = study(TINY, self.tmp / "out", *arguments, timeout=60)
            self.assertEqual(result.returncode, 2, arguments)
            self.assertIn("run_study.sh", result.stderr)


def processes_with(marker):
    """The pids of the processes whose environment holds `marker` (inherited by everything a study
    starts, also the nodes roslaunch puts in sessions of their own)."""
    found = []
    for entry in Path("/proc").iterdir():
        try:
            if entry.name.isdigit() and marker.encode() in (entry / "environ").read_bytes():
                found.append(int(entry.name))
        except OSError:      # gone meanwhile, or not ours to read
            pass
    return found


class StudyStoppedByCtrlC(unittest.TestCase):
    """Ctrl-C (SIGINT to the study's process group, as a terminal sends it) while a run is starting
    up, at moments from the instant the run is started to the middle of its first generation:
    the study exits 130 and leaves no process behind (before, a master started within the first
    seconds stayed up for good)."""

    DELAYS = (0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0)   # s after "started"

    def test_leaves_no_process_behind(self):
        for delay in self.DELAYS:
            with self.subTest(delay=delay), tempfile.TemporaryDirectory(prefix="test_study_stop_") as tmp:
                tag = f"{os.getpid()}_{delay}"
                marker = f"LAMARCK_STOP_TEST={tag}"
                environment = dict(os.environ, LAMARCK_STUDY_PROGRESS_INTERVAL="1", LAMARCK_PROGRESS_DISPLAY="0",
                                   LAMARCK_STOP_TEST=tag)
                process = subprocess.Popen(["bash", str(STUDY), str(TINY), str(Path(tmp) / "out"), "--seeds", "1",
                                            "--systems", "darwinian", "--no-pictures"],
                                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                           env=environment, start_new_session=True,
                                           preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
                output = []
                for line in process.stdout:
                    output.append(line)
                    if line.startswith("started darwinian seed 1"):
                        break
                time.sleep(delay)
                os.killpg(process.pid, signal.SIGINT)
                rest, _ = process.communicate(timeout=120)   # the graces: 60 s for a launch, 10 for a master
                output.append(rest)
                self.assertEqual(process.returncode, 130, "".join(output))
                left = []
                for _ in range(50):      # a killed process may need a moment to be gone from /proc
                    left = processes_with(marker)
                    if not left:
                        break
                    time.sleep(0.1)
                leftover = []
                for pid in left:
                    try:
                        leftover.append(Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode(
                            errors="replace"))
                        os.kill(pid, signal.SIGKILL)
                    except OSError:      # gone meanwhile
                        pass
                self.assertEqual(leftover, [], "".join(output))


class StudyHelp(unittest.TestCase):
    def test_help_prints_the_usage_and_succeeds(self):
        for flag in ("--help", "-h"):
            result = subprocess.run(["bash", str(STUDY), flag], capture_output=True, text=True, timeout=60)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertTrue(result.stdout.startswith("usage: run_study.sh CONFIG OUT_DIR --seeds SEEDS"),
                            result.stdout)
            self.assertEqual(result.stderr, "")


class StudySeedsAndSummaries(unittest.TestCase):
    """--seeds as a range, run summaries beside the bags and in --summaries DIR, a study that meets
    its runs there, and a run made again from its seed with the same summary."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="test_study_summaries_"))
        cls.shared = cls.tmp / "summaries"
        cls.first = study(TINY, cls.tmp / "first", "--seeds", "4-5", "--systems", "darwinian",
                          "--summaries", str(cls.shared))
        cls.second = study(TINY, cls.tmp / "second", "--seeds", "4,5", "--systems", "darwinian",
                           "--summaries", str(cls.shared))
        cls.again = study(TINY, cls.tmp / "again", "--seeds", "5-5", "--systems", "darwinian")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_a_range_runs_exactly_its_seeds(self):
        self.assertEqual(self.first.returncode, 0, self.first.stdout + self.first.stderr)
        self.assertEqual(sorted(p.name for p in (self.tmp / "first").glob("*.bag")),
                         ["darwinian_4.bag", "darwinian_5.bag"])
        self.assertIn("seeds 4-5 (2)", self.first.stdout)

    def test_every_finished_run_leaves_its_summary(self):
        for directory in (self.tmp / "first", self.shared):
            self.assertEqual(sorted(p.name for p in directory.glob("*.json")),
                             ["darwinian_4.json", "darwinian_5.json"])
        doc = summaries.read_summary(self.shared / "darwinian_4.json")
        self.assertEqual((doc["mode"], doc["seed"], doc["generations_completed"]), ("darwinian", 4, 2))
        # Its CPU use: the run's processes' CPU seconds over the launch's wall time and the cores.
        cpu = doc["cpu"]
        self.assertEqual(cpu["cores"], os.cpu_count())
        self.assertGreater(cpu["cpu_seconds"], 0.0)
        self.assertAlmostEqual(cpu["share"], cpu["cpu_seconds"] / (cpu["launch_seconds"] * cpu["cores"]))
        self.assertLess(cpu["share"], 1.5)

    def test_runs_whose_summaries_are_there_are_not_run_again(self):
        self.assertEqual(self.second.returncode, 0, self.second.stdout + self.second.stderr)
        for seed in (4, 5):
            self.assertIn(f"skipped darwinian seed {seed}: its summary is in {self.shared}", self.second.stdout)
        self.assertNotIn("started ", self.second.stdout)
        # The report is made from the summaries: no bag of these runs is in this study's directory.
        report = json.loads((self.tmp / "second" / "report" / "summary.json").read_text())
        self.assertEqual(report["bags"], [str(self.shared / f"darwinian_{seed}.json") for seed in (4, 5)])
        self.assertEqual(list(report["systems"]), ["darwinian"])

    def test_a_run_made_again_from_its_seed_gives_its_summary(self):
        self.assertEqual(self.again.returncode, 0, self.again.stdout + self.again.stderr)
        made_again = summaries.read_summary(self.tmp / "again" / "darwinian_5.json")
        first = summaries.read_summary(self.shared / "darwinian_5.json")
        self.assertEqual(summaries.comparable(made_again), summaries.comparable(first))


class PlanStudy(unittest.TestCase):

    def plan(self, *arguments):
        result = subprocess.run([sys.executable, str(PLAN), str(TINY), *arguments], capture_output=True, text=True,
                                timeout=300)
        self.assertEqual(result.returncode, 0, result.stderr)
        return result.stdout

    def test_counts_from_the_configuration(self):
        plan = json.loads(self.plan("--seeds", "3", "--systems", "lamarckian,fixed_body_darwinian",
                                    "--seconds-per-evaluation", "0.5", "--cores", "4", "--json"))
        # test_evolution.yaml: 4 + 1 x 2 bodies; RevDE 4 + (2 - 1) x 3 x 4 = 16 evaluations, and the
        # recording simulation (recording.motion_rate 25 from paper.yaml).
        self.assertEqual(plan["bodies_per_run"], 6)
        self.assertEqual(plan["evaluations_per_learning"], 16)
        self.assertEqual(plan["runs"], 6)
        self.assertEqual(plan["evaluations"], 6 * 6 * 16)
        self.assertEqual(plan["simulations"], 6 * 6 * 17)
        self.assertTrue(plan["upper_bound"])
        four = plan["cores"]["on 4 cores"]
        self.assertAlmostEqual(four["core_hours_upper"], 6 * 6 * 17 * 0.5 / 3600)
        # 612 simulations x 0.5 s over 4 cores, more than one run's chain (2 x (2 + 1) x 0.5 s).
        self.assertAlmostEqual(four["wall_seconds_upper"], 6 * 6 * 17 * 0.5 / 4)

    def test_text_says_the_count_is_an_upper_bound(self):
        text = self.plan("--seeds", "20", "--cores", "128", "--seconds-per-evaluation", "1.0")
        self.assertIn("80 runs", text)
        self.assertIn("upper bounds: a body without hinges is not learned", text)
        self.assertIn("on 128 cores:", text)

    def test_measures_the_physics_here(self):
        plan = json.loads(self.plan("--seeds", "1", "--repeat", "1", "--json"))
        self.assertGreater(plan["seconds_per_evaluation"], 0)
        self.assertEqual(plan["measurement"]["robots"], ["plus", "snake", "spider", "tee"])
        self.assertEqual(plan["measurement"]["concurrent"], os.cpu_count())
        # The machine's load before the measurement, and whether it was busy (the figure then too high).
        self.assertEqual(plan["measurement"]["busy"], plan["measurement"]["load_before"] > 0.25 * os.cpu_count())


if __name__ == "__main__":
    unittest.main()

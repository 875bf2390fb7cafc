#!/usr/bin/env python3
"""A node parameter of the wrong type or out of range is refused before the node does any work:
the node exits non-zero with one fatal line naming the parameter, the value given and what it
expects. Also through the launch files: seed:=abc or seed:=-3 make no namespace of their own
(every node would abort on an invalid name) and the evolver refuses the seed by name. Starts its
own master on a free port."""
import os
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from own_master import start_master  # noqa: E402


class NodeParametersTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.port, cls.env, cls.master = start_master()
        cls.work = tempfile.TemporaryDirectory()
        cls.config = os.path.join(rospkg.RosPack().get_path("lamarck_core"), "config", "test.yaml")

    @classmethod
    def tearDownClass(cls):
        cls.master.terminate()
        cls.master.wait(timeout=60)
        cls.work.cleanup()

    def refused(self, package, node, params, expected):
        bag = os.path.join(self.work.name, "run.bag")
        args = ["rosrun", package, node, "__name:=%s_%d" % (node, time.monotonic_ns())]
        args += ["_%s:=%s" % kv for kv in params]
        if node == "evolver":
            args += ["_bag:=" + bag, "_config:=" + self.config]
        run = subprocess.run(args, env=self.env, capture_output=True, text=True, timeout=60)
        self.assertNotEqual(run.returncode, 0, run.stdout + run.stderr)
        lines = [line for line in run.stderr.splitlines() if expected in line]
        self.assertEqual(len(lines), 1, "expected one line with %r in:\n%s" % (expected, run.stderr))
        self.assertNotIn("Traceback", run.stderr)
        self.assertFalse(os.path.exists(bag), "the evolver began a run")

    def test_evolver_refuses_a_seed_that_is_not_a_non_negative_integer(self):
        self.refused("lamarck_evolution", "evolver", [("seed", "abc")],
                     '~seed is "abc" (text); expected an integer >= 0')
        self.refused("lamarck_evolution", "evolver", [("seed", "-3")], "~seed is -3; expected an integer >= 0")
        self.refused("lamarck_evolution", "evolver", [("seed", "1.5")], "~seed is 1.5; expected an integer >= 0")

    def test_evolver_refuses_its_other_parameters(self):
        self.refused("lamarck_evolution", "evolver", [("max_in_flight", "-1")],
                     "~max_in_flight is -1; expected an integer >= 0")
        self.refused("lamarck_evolution", "evolver", [("learn_deadline_factor", "0.5")],
                     "~learn_deadline_factor is 0.5; expected a finite number >= 1")
        self.refused("lamarck_evolution", "evolver", [("progress_max_interval", "soon")],
                     '~progress_max_interval is "soon" (text); expected a number > 0')
        self.refused("lamarck_evolution", "evolver", [("mode", "lamarck")], "~mode: unknown evolution mode 'lamarck'")
        self.refused("lamarck_evolution", "evolver", [("open_call_wait", "-1")],
                     "~open_call_wait is -1; expected a finite number >= 0")

    def test_sim_server_refuses_bad_parameters(self):
        self.refused("lamarck_sim", "sim_server", [("threads", "abc")],
                     '~threads is "abc" (text); expected an integer >= 0')
        self.refused("lamarck_sim", "sim_server", [("threads", "-2")], "~threads is -2; expected an integer >= 0")
        self.refused("lamarck_sim", "sim_server", [("frame_rate", "0")],
                     "~frame_rate is 0; expected a finite number > 0")
        self.refused("lamarck_sim", "sim_server", [("parallel_requests", "0")],
                     "~parallel_requests is 0; expected an integer >= 1")
        self.refused("lamarck_sim", "sim_server", [("config", "1")], "~config is 1; expected text")

    def test_learner_refuses_bad_parameters(self):
        self.refused("lamarck_learning", "learner", [("calls_per_server", "0")],
                     "~calls_per_server is 0; expected an integer >= 1")
        self.refused("lamarck_learning", "learner", [("sim_servers", "7")],
                     '~sim_servers is 7; expected a list of names or one text "a,b"')
        self.refused("lamarck_learning", "learner", [("master_probe_period", "abc")],
                     '~master_probe_period is "abc" (text); expected a number > 0')

    def launch_refused(self, seed):
        bag = os.path.join(self.work.name, "launched.bag")
        run = subprocess.run(["roslaunch", "-p", str(self.port), "lamarck_evolution", "lamarckian.launch",
                              "seed:=" + seed, "config:=" + self.config, "bag:=" + bag],
                             env=self.env, capture_output=True, text=True, timeout=120)
        output = run.stdout + run.stderr
        self.assertIn("~seed is ", output)
        self.assertIn("expected an integer >= 0", output)
        self.assertNotIn("InvalidName", output)
        self.assertFalse(os.path.exists(bag), "the evolver began a run")

    def test_launch_refuses_an_invalid_seed_by_name(self):
        self.launch_refused("abc")
        self.launch_refused("-3")

    def test_launch_refuses_invalid_threads_before_it_starts_anything(self):
        # The sim server would refuse them, but it restarts (respawn) and logs to a file: unseen.
        for threads in ("abc", "-2"):
            run = subprocess.run(["roslaunch", "-p", str(self.port), "lamarck_evolution", "lamarckian.launch",
                                  "threads:=" + threads, "config:=" + self.config,
                                  "bag:=" + os.path.join(self.work.name, "threads.bag")],
                                 env=self.env, capture_output=True, text=True, timeout=120)
            self.assertNotEqual(run.returncode, 0)
            self.assertIn("threads must be an integer >= 0, not " + threads, run.stdout + run.stderr)
            self.assertNotIn("process[", run.stdout, "roslaunch started a node")


if __name__ == "__main__":
    unittest.main()

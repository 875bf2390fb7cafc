#!/usr/bin/env python3
"""rostest: Learn deadlines that know a learner's queue. Three learners that serve one request at
a time get a whole generation at once (~max_in_flight: the population), so most requests wait in
a learner's queue for several learnings' time: a request's deadline runs from when its learner
starts it (the learner names the requests it serves on its evaluations_done topic), so none is
sent twice, although its deadline is shorter than the waits. A learner frozen with SIGSTOP falls
silent (its heartbeat stops) and is set aside within the silence limit; its requests go to the
others."""
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from lamarck_msgs.msg import EvaluationCount

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import node_binary, read_run_bag  # noqa: E402

LEARNERS = ("l1", "l2", "l3")
SILENCE_LIMIT = 4.0  # s: the evolver's ~learn_silence_limit in the frozen run


class LearnerQueueTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_learner_queue")
        cls.config = rospy.get_param("~config")
        cls.dir = tempfile.mkdtemp(prefix="lamarck_learner_queue_")
        cls.learners = {}
        cls.reports = {ns: [] for ns in LEARNERS}  # (time received, EvaluationCount) per learner
        cls.subscribers = []
        for ns in LEARNERS:
            cls.learners[ns] = subprocess.Popen(
                [node_binary("lamarck_learning", "learner"), "__name:=learner", "__ns:=/" + ns,
                 "_sim_servers:=[/evaluate]", "_parallel_requests:=1"],
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            rospy.wait_for_service("/%s/learn" % ns, timeout=60.0)
            cls.subscribers.append(rospy.Subscriber(
                "/%s/evaluations_done" % ns, EvaluationCount,
                lambda msg, ns=ns: cls.reports[ns].append((time.time(), msg)), queue_size=10000))

    @classmethod
    def tearDownClass(cls):
        for process in cls.learners.values():
            process.send_signal(signal.SIGCONT)
            process.kill()
            process.wait()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def config_file(self, name, population, generations):
        path = os.path.join(self.dir, name + ".yaml")
        with open(path, "w") as stream:
            stream.write("base: %s\nevolution:\n  population: %d\n  offspring: 3\n  generations: %d\n"
                         % (self.config, population, generations))
        return path

    def evolve(self, name, population, generations, *params):
        bag = os.path.join(self.dir, name + ".bag")
        process = subprocess.Popen(
            [node_binary("lamarck_evolution", "evolver"), "__name:=evolver_" + name,
             "_config:=" + self.config_file(name, population, generations), "_mode:=lamarckian", "_seed:=3",
             "_bag:=" + bag, "_learners:=[%s]" % ",".join("/%s/learn" % ns for ns in LEARNERS),
             "_max_in_flight:=%d" % population, *params], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        return process, bag

    def one_learning_time(self):
        """Seconds one learning takes while each of the three learners serves one: the longest a
        request of a small run was named as started by its learner."""
        since = time.time()
        process, _ = self.evolve("calibration", 3, 1)
        _, errors = process.communicate(timeout=300)
        self.assertEqual(process.returncode, 0, errors[-2000:])
        longest = 0.0
        for reports in self.reports.values():
            began = {}
            for received, msg in reports:
                if received < since:
                    continue
                for key in msg.started:
                    began.setdefault(key, received)
                for key in [k for k in began if k not in msg.started]:
                    longest = max(longest, received - began.pop(key))
        self.assertGreater(longest, 0.0)
        return longest

    def starts(self, since):
        """How often each request key was started, over all learners, after `since`."""
        counts = {}
        for reports in self.reports.values():
            serving = set()
            for received, msg in reports:
                if received < since:
                    continue
                now = set(msg.started)
                for key in now - serving:
                    counts[key] = counts.get(key, 0) + 1
                serving = now
        return counts

    def test_a_request_waiting_in_a_learners_queue_is_never_sent_again(self):
        learning = self.one_learning_time()
        # 24 newborns at once over three learners of one request each: a learner's queue holds several
        # learnings (the bodies without hinges take none). The deadline, three learnings (and 1
        # times the slowest call timed), is longer than a learning and shorter than the wait of
        # the fourth in a queue: timed from when a call is sent, it and those after it would miss
        # it.
        floor = 3.0 * learning
        since = time.time()
        process, bag = self.evolve("queued", 24, 2, "_learn_first_deadline:=%g" % floor,
                                   "_learn_deadline_floor:=%g" % floor, "_learn_deadline_factor:=1")
        _, errors = process.communicate(timeout=600)
        self.assertEqual(process.returncode, 0, errors[-2000:])
        self.assertNotIn("set aside", errors)
        starts = self.starts(since)
        _, individuals, _ = read_run_bag(bag)
        learned = [i for i in individuals.values() if i.was_learned]
        self.assertGreater(len(learned), 3)
        self.assertGreaterEqual(len(starts), len(learned))
        self.assertEqual({k: n for k, n in starts.items() if n > 1}, {}, "requests started more than once")
        # Work spread over the learners: each served some.
        for ns in LEARNERS:
            self.assertTrue(any(msg.started for received, msg in self.reports[ns] if received >= since), ns)

    def test_a_frozen_learner_is_noticed_within_its_silence_limit(self):
        since = time.time()
        process, bag = self.evolve("frozen", 24, 2, "_learn_silence_limit:=%g" % SILENCE_LIMIT)
        frozen = self.learners["l3"]
        # Frozen once it serves its second request of the run: by then the evolver has long been
        # subscribed to its heartbeat (a learner frozen before an evolver ever heard it is
        # noticed by the deadline from the call's start instead, as one without a heartbeat).
        deadline = time.time() + 120
        while time.time() < deadline and len({key for received, msg in self.reports["l3"] if received >= since
                                              for key in msg.started}) < 2:
            time.sleep(0.02)
        frozen.send_signal(signal.SIGSTOP)
        stopped_at = time.time()
        try:
            _, errors = process.communicate(timeout=600)
        finally:
            frozen.send_signal(signal.SIGCONT)
        self.assertEqual(process.returncode, 0, errors[-2000:])
        lines = [line for line in errors.splitlines() if "/l3/learn set aside: not heard from" in line]
        self.assertTrue(lines, errors[-3000:])
        noticed_at = float(re.search(r"\[(\d+\.\d+)\]", lines[0]).group(1))
        self.assertLess(noticed_at - stopped_at, SILENCE_LIMIT + 3.0)
        self.assertGreaterEqual(noticed_at - stopped_at, SILENCE_LIMIT - 1.5)
        _, individuals, generations = read_run_bag(bag)
        self.assertEqual(len(individuals), 24 + 3)
        self.assertEqual(sorted(generations), [0, 1])


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "learner_queue", LearnerQueueTest)

#!/usr/bin/env python3
"""rostest: a learning survives a sim server that dies or freezes for good.

Two sim servers of one thread each and a learner over both; the same learning on the remaining
server alone is the yardstick. One server is killed (SIGKILL), and in another learning frozen
(SIGSTOP, never continued), a second or two into it: each learning still finishes within 1.5
times the time the remaining server takes alone, with the same result."""
import os
import signal
import subprocess
import sys
import threading
import time
import unittest

import rospy
import rostest
from lamarck_msgs.srv import Learn, LearnRequest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import load_robot, load_settings, load_task  # noqa: E402

FAULT_AFTER = 1.5  # seconds into a learning
DEADLINES = ["_deadline_floor:=1.0", "_deadline_factor:=3.0", "_probe_period:=0.5"]


def start(*command):
    return subprocess.Popen(["rosrun", *command], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


class LearnerFaultTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_learner_faults")
        cls.processes = []
        cls.servers = {}
        for name in ("fa", "fb"):
            cls.servers[name] = cls.sim_server(name)
        cls.both = cls.learner("both", "/fa/evaluate,/fb/evaluate")
        cls.alone = cls.learner("alone", "/fb/evaluate")
        config = rospy.get_param("~config")
        cls.task = load_task(config)
        # About 160 evaluations: long enough that a deadline of about a second is a small part.
        cls.settings = load_settings(config, revde={"iterations": 6})
        _, cls.body, cls.brain = load_robot(os.path.join(rospy.get_param("~robots"), "spider.yaml"))
        start_alone = time.monotonic()
        cls.reference = cls.alone(cls.request(seed=11))
        cls.alone_seconds = time.monotonic() - start_alone
        assert cls.reference.success, cls.reference.message

    @classmethod
    def tearDownClass(cls):
        for process in cls.processes:
            if process.poll() is None:
                process.send_signal(signal.SIGCONT)
                process.kill()
                process.wait()

    @classmethod
    def sim_server(cls, name):
        process = start("lamarck_sim", "sim_server", "__name:=sim_server", "__ns:=/" + name, "_threads:=1")
        cls.processes.append(process)
        rospy.wait_for_service("/%s/server_info" % name, timeout=60.0)
        return process

    @classmethod
    def learner(cls, name, servers):
        cls.processes.append(start("lamarck_learning", "learner", "__name:=learner", "__ns:=/" + name,
                                   "_sim_servers:=" + servers, *DEADLINES))
        rospy.wait_for_service("/%s/learn" % name, timeout=60.0)
        return rospy.ServiceProxy("/%s/learn" % name, Learn)

    @classmethod
    def request(cls, seed):
        return LearnRequest(settings=cls.settings, body=cls.body, inherited=cls.brain, seed=seed, task=cls.task)

    def learn_with_fault(self, fault):
        result = {}

        def run():
            began = time.monotonic()
            result["response"] = self.both(self.request(seed=11))
            result["seconds"] = time.monotonic() - began

        learning = threading.Thread(target=run)
        learning.start()
        time.sleep(FAULT_AFTER)
        fault()
        learning.join(timeout=10 * self.alone_seconds + 60)
        self.assertFalse(learning.is_alive(), "the learning never ended")
        return result["response"], result["seconds"]

    def assert_same_learning(self, response):
        self.assertTrue(response.success, response.message)
        self.assertEqual(list(response.weights.weights), list(self.reference.weights.weights))
        self.assertEqual(response.fitness_after, self.reference.fitness_after)
        self.assertEqual(list(response.best_fitness_history), list(self.reference.best_fitness_history))

    def test_1_undisturbed_two_servers_give_the_same_learning(self):
        response = self.both(self.request(seed=11))
        self.assert_same_learning(response)
        self.assertTrue(all(count > 0 for count in response.evaluations_per_server), response.evaluations_per_server)

    def test_2_a_killed_server(self):
        server = self.servers["fa"]
        response, seconds = self.learn_with_fault(server.kill)
        self.assert_same_learning(response)
        print("learning: %.1f s with a killed server, %.1f s on the other alone" % (seconds, self.alone_seconds))
        self.assertLessEqual(seconds, 1.5 * self.alone_seconds,
                             "%.1f s with a killed server, %.1f s on the other alone" % (seconds, self.alone_seconds))
        server.wait()

    def test_3_a_server_frozen_for_good(self):
        # A new server under the killed one's name: the learner probes it back, then it freezes.
        server = self.sim_server("fa")
        self.servers["fa"] = server
        warm = self.both(self.request(seed=12))
        self.assertTrue(warm.success, warm.message)
        response, seconds = self.learn_with_fault(lambda: server.send_signal(signal.SIGSTOP))
        self.assert_same_learning(response)
        print("learning: %.1f s with a frozen server, %.1f s on the other alone" % (seconds, self.alone_seconds))
        self.assertLessEqual(seconds, 1.5 * self.alone_seconds,
                             "%.1f s with a frozen server, %.1f s on the other alone" % (seconds, self.alone_seconds))
        # Later learnings do not wait for the frozen server either.
        began = time.monotonic()
        self.assert_same_learning(self.both(self.request(seed=11)))
        self.assertLessEqual(time.monotonic() - began, 1.5 * self.alone_seconds)


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "learner_faults", LearnerFaultTest)

#!/usr/bin/env python3
"""rostest: a learner with two sim servers learns a robot, both servers get work, and the result
equals that of a learner with one server; bad requests get an error and the learner keeps serving."""
import copy
import os
import sys
import time
import unittest

import rospy
import rostest
from lamarck_msgs.msg import CpgWeights, RobotBody, Module
from lamarck_msgs.srv import Learn, LearnRequest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import load_robot, load_settings, load_task  # noqa: E402


class LearnerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_learner")
        for name in ("/two/learn", "/one/learn", "/sim_a/evaluate", "/sim_b/evaluate"):
            rospy.wait_for_service(name, timeout=60.0)
        cls.two = rospy.ServiceProxy("/two/learn", Learn)
        cls.one = rospy.ServiceProxy("/one/learn", Learn)
        cls.task = load_task(rospy.get_param("~config"))
        cls.settings = load_settings(rospy.get_param("~config"))
        _, cls.body, cls.brain = load_robot(os.path.join(rospy.get_param("~robots"), "spider.yaml"))

    def learn(self, proxy, body=None, brain=None, seed=5):
        return proxy(LearnRequest(settings=self.settings, body=body or self.body, inherited=brain or self.brain,
                                  seed=seed, task=self.task))

    def assert_keeps_serving(self):
        response = self.learn(self.two, seed=9)
        self.assertTrue(response.success, response.message)

    def test_two_servers_share_and_match_one(self):
        two = self.learn(self.two)
        self.assertTrue(two.success, two.message)
        self.assertTrue(two.learned)
        self.assertEqual(two.evaluations, 70)
        self.assertEqual(len(two.evaluations_per_server), 2)
        self.assertEqual(sum(two.evaluations_per_server), 70)
        self.assertTrue(all(count > 0 for count in two.evaluations_per_server), two.evaluations_per_server)
        self.assertGreaterEqual(two.fitness_after, two.fitness_before)
        self.assertEqual(len(two.weights.weights), len(self.brain.weights))
        self.assertEqual(len(two.trajectory.core), int(round(self.task.duration * self.task.sample_rate)) + 1)
        one = self.learn(self.one)
        self.assertTrue(one.success, one.message)
        self.assertEqual(list(one.evaluations_per_server), [70])
        self.assertEqual(list(one.weights.weights), list(two.weights.weights))
        self.assertEqual(one.fitness_after, two.fitness_after)
        self.assertEqual(one.fitness_before, two.fitness_before)
        self.assertEqual(list(one.best_fitness_history), list(two.best_fitness_history))
        # Both state the settings they ran: the same ones.
        self.assertEqual(len(two.settings_digest), 16)
        self.assertEqual(one.settings_digest, two.settings_digest)

    def test_other_seed_other_result(self):
        a = self.learn(self.two, seed=1)
        b = self.learn(self.two, seed=2)
        self.assertTrue(a.success and b.success)
        self.assertNotEqual(list(a.weights.weights), list(b.weights.weights))
        self.assertEqual(a.fitness_before, b.fitness_before)  # the same inherited brain

    def test_body_without_hinges(self):
        body = RobotBody(modules=[Module(type=Module.CORE, parent=-1), Module(type=Module.BRICK, parent=0, slot=0)])
        response = self.learn(self.two, body=body, brain=CpgWeights(weights=[]))
        self.assertTrue(response.success, response.message)
        self.assertFalse(response.learned)
        self.assertEqual(response.fitness_after, 0.0)
        self.assertEqual(response.evaluations, 0)

    def test_bad_requests(self):
        short = CpgWeights(weights=self.brain.weights[:-1])
        response = self.learn(self.two, brain=short)
        self.assertFalse(response.success)
        self.assertIn("values but this body's CPG needs", response.message)
        self.assert_keeps_serving()

        nan = CpgWeights(weights=list(self.brain.weights))
        nan.weights[0] = float("nan")
        response = self.learn(self.two, brain=nan)
        self.assertFalse(response.success)
        self.assertIn("not finite", response.message)
        self.assert_keeps_serving()

        cyclic = copy.deepcopy(self.body)
        cyclic.modules[1].parent = 5
        response = self.learn(self.two, body=cyclic)
        self.assertFalse(response.success)
        self.assertIn("cycle", response.message)
        self.assert_keeps_serving()

        task = copy.deepcopy(self.task)
        task.duration = -1.0
        response = self.two(LearnRequest(settings=self.settings, body=self.body, inherited=self.brain, seed=1,
                                         task=task))
        self.assertFalse(response.success)
        self.assertIn("duration", response.message)
        self.assertEqual(response.failure, response.BAD_REQUEST)
        self.assert_keeps_serving()

        task = copy.deepcopy(self.task)
        task.kind = "swim"
        response = self.two(LearnRequest(settings=self.settings, body=self.body, inherited=self.brain, seed=1,
                                         task=task))
        self.assertFalse(response.success)
        self.assertIn("kind is 'swim'", response.message)
        self.assertEqual(response.failure, response.BAD_REQUEST)
        self.assert_keeps_serving()

        # The settings come with the request: none, malformed, or not matching their digest.
        for settings, digest, expected in (("", "", "no settings"), ("physics: {timestep: -1}", "", "timestep"),
                                           (self.settings, "0123456789abcdef", "garbled")):
            response = self.two(LearnRequest(settings=settings, settings_digest=digest, body=self.body,
                                             inherited=self.brain, seed=1, task=self.task))
            self.assertFalse(response.success)
            self.assertIn(expected, response.message)
            self.assertEqual(response.failure, response.BAD_REQUEST)
        self.assert_keeps_serving()

    def test_a_learning_beyond_the_step_budget_is_refused_at_once(self):
        config = rospy.get_param("~config")
        for overrides in ({"revde": {"iterations": 1000000000}}, {"revde": {"population": 1000000}},
                          {"physics": {"timestep": 1e-9}},
                          {"revde": {"iterations": 1000000000, "population": 1000000}, "physics": {"timestep": 1e-9}}):
            started = time.time()
            response = self.two(LearnRequest(settings=load_settings(config, **overrides), body=self.body,
                                             inherited=self.brain, seed=1, task=self.task))
            took = time.time() - started
            self.assertFalse(response.success, overrides)
            self.assertEqual(response.failure, response.BAD_REQUEST)
            self.assertIn("~max_learning_steps", response.message)
            self.assertLess(took, 1.0, "a refusal took %.2f s" % took)
        self.assert_keeps_serving()


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "learner_learn", LearnerTest)

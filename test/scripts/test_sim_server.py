#!/usr/bin/env python3
"""rostest: sim_server answers Evaluate for the example robots, rejects malformed requests with
a message naming the problem, and keeps serving afterwards."""
import copy
import glob
import math
import os
import sys
import unittest

import rospy
import rostest
from lamarck_msgs.msg import CpgWeights, Module
from lamarck_msgs.srv import Evaluate, EvaluateRequest, ServerInfo, Watch, WatchRequest
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker, MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import load_robot, load_settings, load_task  # noqa: E402


class SimServerTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_server")
        rospy.wait_for_service("evaluate", timeout=60.0)
        cls.evaluate = rospy.ServiceProxy("evaluate", Evaluate)
        rospy.wait_for_service("watch", timeout=60.0)
        cls.watch = rospy.ServiceProxy("watch", Watch)
        cls.task = load_task(rospy.get_param("~config"))
        cls.robots = [load_robot(p) for p in sorted(glob.glob(os.path.join(rospy.get_param("~robots"), "*.yaml")))]
        cls.plus = next(r for r in cls.robots if r[0] == "plus")

    def request(self, body, brains):
        return EvaluateRequest(body=body, brains=brains, task=self.task)

    def assert_rejected(self, request, *words):
        response = self.evaluate(request)
        self.assertFalse(response.success, "accepted a bad request")
        for word in words:
            self.assertIn(word, response.message)
        self.assertEqual(len(response.fitness), 0)
        # The server keeps serving good requests.
        self.assert_good(self.plus)

    def assert_good(self, robot, copies=1):
        name, body, brain = robot
        response = self.evaluate(self.request(body, [brain] * copies))
        self.assertTrue(response.success, name + ": " + response.message)
        self.assertEqual(len(response.fitness), copies)
        self.assertTrue(all(math.isfinite(f) for f in response.fitness), name)
        self.assertEqual(len(set(response.fitness)), 1, name + ": copies of one brain differ")
        samples = int(round(self.task.duration * self.task.sample_rate)) + 1
        self.assertEqual(len(response.trajectories[0].core), samples)
        return response

    def test_examples(self):
        self.assertGreaterEqual(len(self.robots), 4)
        for robot in self.robots:
            self.assert_good(robot, copies=2)

    def test_cyclic_body(self):
        _, body, brain = copy.deepcopy(self.plus)
        body.modules[1].parent = 5  # hinge 1 under brick 5, which hangs from hinge 1
        self.assert_rejected(self.request(body, [brain]), "cycle")

    def test_too_many_modules(self):
        _, body, brain = copy.deepcopy(self.plus)
        body.modules.append(Module(type=Module.BRICK, parent=5, slot=0))
        body.modules.append(Module(type=Module.BRICK, parent=9, slot=0))
        self.assertEqual(len(body.modules), 11)
        self.assert_rejected(self.request(body, [brain]), "11 modules")

    def test_unknown_module_type(self):
        _, body, brain = copy.deepcopy(self.plus)
        body.modules[5].type = 7
        self.assert_rejected(self.request(body, [brain]), "unknown module type 7")

    def test_slot_used_twice(self):
        _, body, brain = copy.deepcopy(self.plus)
        body.modules[2].slot = 0  # the core's front slot already holds hinge 1
        self.assert_rejected(self.request(body, [brain]), "used twice")

    def test_wrong_weight_length(self):
        _, body, brain = self.plus
        short = CpgWeights(weights=brain.weights[:-1])
        self.assert_rejected(self.request(body, [brain, short]), "vector 1", "values but this body's CPG needs")

    def test_nan_weights(self):
        _, body, brain = self.plus
        bad = CpgWeights(weights=list(brain.weights))
        bad.weights[3] = float("nan")
        self.assert_rejected(self.request(body, [bad]), "not finite")

    def test_empty_batch(self):
        _, body, _ = self.plus
        self.assert_rejected(self.request(body, []), "no weight vectors")

    def test_settings_come_with_the_request_and_the_response_states_them(self):
        free = rospy.ServiceProxy("/free/evaluate", Evaluate)
        rospy.wait_for_service("/free/evaluate", timeout=60.0)
        name, body, brain = self.plus
        config = rospy.get_param("~config")
        # Without settings, a server that is not pinned to any cannot know what to simulate.
        response = free(self.request(body, [brain]))
        self.assertFalse(response.success)
        self.assertIn("no settings", response.message)
        own = free(EvaluateRequest(settings=load_settings(config), body=body, brains=[brain], task=self.task))
        self.assertTrue(own.success, own.message)
        pinned = self.evaluate(self.request(body, [brain]))
        self.assertEqual(own.settings_digest, pinned.settings_digest)
        self.assertEqual(own.fitness, pinned.fitness)
        other = load_settings(config, physics={"timestep": 0.001})
        moved = free(EvaluateRequest(settings=other, body=body, brains=[brain], task=self.task))
        self.assertTrue(moved.success, moved.message)
        self.assertNotEqual(moved.settings_digest, own.settings_digest)
        # The pinned server refuses other settings, and says which ones it is pinned to.
        refused = self.evaluate(EvaluateRequest(settings=other, body=body, brains=[brain], task=self.task))
        self.assertFalse(refused.success)
        self.assertIn("pinned", refused.message)
        self.assertEqual(refused.settings_digest, pinned.settings_digest)
        self.assert_good(self.plus)

    def test_requests_beyond_the_limits_are_refused(self):
        free = rospy.ServiceProxy("/free/evaluate", Evaluate)
        info = rospy.ServiceProxy("/free/server_info", ServerInfo)
        rospy.wait_for_service("/free/server_info", timeout=60.0)
        limits = info()
        self.assertEqual((limits.threads, limits.max_vectors, limits.max_simulated_seconds, limits.pinned_digest),
                         (1, 8, 12.0, ""))
        self.assertEqual(len(rospy.ServiceProxy("server_info", ServerInfo)().pinned_digest), 16)
        _, body, brain = self.plus
        settings = load_settings(rospy.get_param("~config"))
        response = free(EvaluateRequest(settings=settings, body=body, brains=[brain] * 9, task=self.task))
        self.assertFalse(response.success)
        self.assertIn("at most 8", response.message)
        long_task = copy.deepcopy(self.task)
        long_task.duration = 5.0  # 3 x 5 s > 12 simulated seconds
        response = free(EvaluateRequest(settings=settings, body=body, brains=[brain] * 3, task=long_task))
        self.assertFalse(response.success)
        self.assertIn("simulated seconds", response.message)
        response = free(EvaluateRequest(settings=settings, body=body, brains=[brain] * 2, task=self.task))
        self.assertTrue(response.success, response.message)

    def test_watch_publishes_frames_and_markers(self):
        frames, arrays = set(), []
        tf_sub = rospy.Subscriber("/tf", TFMessage, lambda m: frames.update(t.child_frame_id for t in m.transforms))
        marker_sub = rospy.Subscriber("robot_markers", MarkerArray, arrays.append)
        rospy.sleep(1.0)
        name, body, brain = self.plus
        response = self.watch(WatchRequest(body=body, brain=brain, task=self.task, speed=4.0))
        rospy.sleep(1.0)
        tf_sub.unregister()
        marker_sub.unregister()
        self.assertTrue(response.success, response.message)
        # The watched evaluation is the evaluation: same fitness as through Evaluate.
        evaluated = self.evaluate(self.request(body, [brain]))
        self.assertEqual(response.fitness, evaluated.fitness[0])
        self.assertEqual(frames, {"module_%d" % i for i in range(len(body.modules))})
        # A frame every 1/30 s of simulated time, at 4x real time.
        self.assertGreater(len(arrays), self.task.duration * 30 * 0.5)
        last = arrays[-1].markers
        # Every array replaces the whole scene: it starts by deleting what was there.
        self.assertTrue(all(a.markers[0].action == Marker.DELETEALL for a in arrays))
        boxes = [m for m in last if m.ns == "modules" and m.type == Marker.CUBE]
        self.assertEqual(len(boxes), 1 + 3 * 4 + 4)  # core, 3 boxes per hinge, 4 bricks
        self.assertEqual(len([m for m in last if m.ns == "targets"]), len(self.task.targets))
        path = [m for m in last if m.ns == "path"]
        self.assertEqual(len(path), 1)
        self.assertGreater(len(path[0].points), 10)

    def test_watch_rejects_bad_request(self):
        _, body, brain = self.plus
        bad = CpgWeights(weights=list(brain.weights))
        bad.weights[0] = float("inf")
        response = self.watch(WatchRequest(body=body, brain=bad, task=self.task, speed=0.0))
        self.assertFalse(response.success)
        self.assertIn("not finite", response.message)
        self.assert_good(self.plus)


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "sim_server_evaluate", SimServerTest)

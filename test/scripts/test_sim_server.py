#!/usr/bin/env python3
"""rostest: sim_server answers Evaluate for the example robots, rejects malformed requests with
a message naming the problem, and keeps serving afterwards."""
import copy
import glob
import math
import os
import sys
import time
import unittest

import rospy
import rostest
from lamarck_msgs.msg import CpgWeights, Module
from lamarck_msgs.srv import Evaluate, EvaluateRequest, ServerInfo, Watch, WatchRequest
from sensor_msgs.msg import JointState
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
        self.assertEqual((limits.threads, limits.max_vectors, limits.max_simulated_seconds, limits.max_steps,
                          limits.pinned_digest), (1, 8, 12.0, 20000.0, ""))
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

    def test_requests_beyond_the_step_limit_are_refused_at_once(self):
        # test.yaml: 4 s at 0.0005 s = 8000 steps a brain; the free server takes 20000 a request.
        free = rospy.ServiceProxy("/free/evaluate", Evaluate)
        defaults = rospy.ServiceProxy("/defaults/evaluate", Evaluate)
        rospy.wait_for_service("/defaults/evaluate", timeout=60.0)
        self.assertEqual(rospy.ServiceProxy("/defaults/server_info", ServerInfo)().max_steps, 1e8)
        _, body, brain = self.plus
        config = rospy.get_param("~config")
        settings = load_settings(config)
        tiny_step = load_settings(config, physics={"timestep": 1e-9})  # valid, but 4e9 steps a brain
        fine_step = load_settings(config, physics={"timestep": 0.0001})  # 40000 steps a brain
        long_task = copy.deepcopy(self.task)
        long_task.duration = 5.0
        cases = [
            (free, settings, 3, self.task, "physics steps"),  # 24000 steps: only the step limit
            (free, fine_step, 1, self.task, "physics steps"),
            (free, tiny_step, 9, long_task, "at most 8"),  # every limit at once: the first named
            (free, tiny_step, 3, long_task, "simulated seconds"),
            (defaults, tiny_step, 1, self.task, "physics steps"),  # the default limit (1e8)
        ]
        for proxy, request_settings, copies, task, words in cases:
            started = time.time()
            response = proxy(EvaluateRequest(settings=request_settings, body=body, brains=[brain] * copies, task=task))
            took = time.time() - started
            self.assertFalse(response.success, words)
            self.assertIn(words, response.message)
            self.assertLess(took, 1.0, "a refusal took %.2f s" % took)
            if words == "physics steps":
                self.assertIn("~max_steps", response.message)
        response = free(EvaluateRequest(settings=settings, body=body, brains=[brain] * 2, task=self.task))
        self.assertTrue(response.success, response.message)
        response = defaults(EvaluateRequest(settings=settings, body=body, brains=[brain], task=self.task))
        self.assertTrue(response.success, response.message)
        # A walk to watch is held to the same limit.
        watch = rospy.ServiceProxy("/defaults/watch", Watch)(
            WatchRequest(settings=tiny_step, body=body, brain=brain, task=self.task, speed=0.0))
        self.assertFalse(watch.success)
        self.assertIn("~max_steps", watch.message)

    def test_watch_publishes_the_robot_for_robot_state_publisher(self):
        frames, joint_states, arrays = set(), [], []
        tf_sub = rospy.Subscriber("/tf", TFMessage, lambda m: frames.update(t.child_frame_id for t in m.transforms))
        joints_sub = rospy.Subscriber("joint_states", JointState, joint_states.append)
        marker_sub = rospy.Subscriber("robot_markers", MarkerArray, arrays.append)
        rospy.sleep(1.0)
        name, body, brain = self.plus
        response = self.watch(WatchRequest(body=body, brain=brain, task=self.task, speed=4.0))
        rospy.sleep(1.0)
        for subscriber in (tf_sub, joints_sub, marker_sub):
            subscriber.unregister()
        self.assertTrue(response.success, response.message)
        # The watched evaluation is the evaluation: same fitness as through Evaluate.
        evaluated = self.evaluate(self.request(body, [brain]))
        self.assertEqual(response.fitness, evaluated.fitness[0])
        # The floating base only: robot_state_publisher computes the links from the URDF.
        self.assertEqual(frames, {"core"})
        description = rospy.get_param("robot_description")
        for m in range(len(body.modules)):
            self.assertIn('<link name="module_%d"/>' % m, description)
        hinges = ["hinge_%d" % i for i, m in enumerate(body.modules) if m.type == Module.HINGE]
        # A frame every 1/30 s of simulated time, at 4x real time.
        self.assertGreater(len(joint_states), self.task.duration * 30 * 0.5)
        self.assertTrue(all(sorted(j.name) == sorted(hinges) and len(j.position) == len(hinges) for j in joint_states))
        self.assertGreater(max(abs(p) for j in joint_states for p in j.position), 0.01, "the hinges never moved")
        # The markers are sent incrementally: a clear and the targets first, then a path segment
        # per frame, the targets again once a second; no robot boxes.
        self.assertEqual(arrays[0].markers[0].action, Marker.DELETEALL)
        markers = [m for a in arrays for m in a.markers]
        self.assertEqual(sum(m.action == Marker.DELETEALL for m in markers), 1)
        self.assertEqual({m.ns for m in markers if m.action == Marker.ADD}, {"path", "targets"})
        segments = [m for m in markers if m.ns == "path"]
        self.assertEqual(len(segments), len(joint_states) - 1)
        self.assertTrue(all(len(m.points) == 2 for m in segments))
        self.assertEqual(len({m.id for m in segments}), len(segments))
        for before, after in zip(segments, segments[1:]):
            self.assertEqual(before.points[1], after.points[0])
        targets = [m for m in markers if m.ns == "targets"]
        self.assertGreaterEqual(len(targets), len(self.task.targets))
        self.assertLess(len(targets), len(self.task.targets) * (self.task.duration + 2))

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

#!/usr/bin/env python3
"""rostest: a tiny run whose environment switches from flat to rough ground after generation 0,
over two sim servers behind one learner. The bag records each generation's environment and the
survivors' re-evaluation in the new one; newborns' recorded fitness is their generation's
world's; a replay of an individual of a rough generation publishes the terrain's triangles, one
of generation 0 none; watch on a slope publishes the tilted plate."""
import json
import math
import os
import sys
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
import yaml
from lamarck_msgs.srv import Watch, WatchRequest
from visualization_msgs.msg import Marker, MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import load_robot, load_settings, load_task  # noqa: E402


def read_bag(path):
    individuals, generations = {}, {}
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/lamarck/individuals", "/lamarck/generations"]):
            if topic == "/lamarck/individuals":
                individuals.setdefault(msg.id, msg)
            else:
                generations.setdefault(msg.index, msg)
    return individuals, generations


class EnvironmentTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_environment")
        rospy.wait_for_service("/learn", timeout=60.0)
        cls.dir = tempfile.mkdtemp(prefix="lamarck_environment_test_")
        cls.bag = os.path.join(cls.dir, "switch.bag")
        out = subprocess.run(["rosrun", "lamarck_evolution", "evolver", "__name:=evolver_environment_test",
                              "_config:=" + rospy.get_param("~config"), "_mode:=lamarckian", "_seed:=3",
                              "_bag:=" + cls.bag, "_learners:=/learn"], capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stderr[-3000:]
        cls.log = out.stdout + out.stderr
        cls.individuals, cls.generations = read_bag(cls.bag)

    def test_each_generation_records_its_environment(self):
        self.assertEqual(sorted(self.generations), [0, 1, 2])
        self.assertEqual([self.generations[g].environment for g in range(3)], [0, 1, 1])

    def test_survivors_are_evaluated_again_in_the_new_environment_only(self):
        first, changed, same = (self.generations[g] for g in range(3))
        self.assertFalse(first.survivors_reevaluated)
        self.assertTrue(changed.survivors_reevaluated)
        self.assertEqual(sorted(changed.reevaluated), sorted(first.population))
        self.assertEqual(len(changed.reevaluated_fitness), len(changed.reevaluated))
        self.assertFalse(same.survivors_reevaluated)
        self.assertEqual(list(same.reevaluated), [])
        # On bumps the learned brains do not walk as they did on flat ground.
        moved = [i for i, f in zip(changed.reevaluated, changed.reevaluated_fitness)
                 if self.individuals[i].was_learned and f != self.individuals[i].fitness_after]
        self.assertTrue(moved, "no survivor's fitness changed in the new environment")
        # Selection used the new fitnesses: the survivors kept are the best of them.
        new_fitness = dict(zip(changed.reevaluated, changed.reevaluated_fitness))
        kept = [i for i in changed.population if i in new_fitness]
        dropped = [i for i in first.population if i not in changed.population]
        self.assertEqual(len(kept), 2)
        self.assertLessEqual(max(new_fitness[i] for i in dropped), min(new_fitness[i] for i in kept))
        self.assertIn("evaluating the 4 survivors again", self.log)

    def evaluate(self, individual, config_edit=None):
        robot = os.path.join(self.dir, "robot_%d.yaml" % individual)
        config = os.path.join(self.dir, "config_%d.yaml" % individual)
        subprocess.run(["rosrun", "lamarck_evolution", "export_robot", self.bag, str(individual), "--out", robot,
                        "--config-out", config, "--force"], check=True, capture_output=True, timeout=60)
        if config_edit:
            with open(config) as stream:
                data = yaml.safe_load(stream)
            config_edit(data)
            with open(config, "w") as stream:
                yaml.safe_dump(data, stream)
        out = subprocess.run(["rosrun", "lamarck_sim", "evaluate", robot, "--config", config],
                             capture_output=True, text=True, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        return json.loads(out.stdout.strip().splitlines()[-1])["fitness"]

    def test_newborns_learn_in_their_generations_environment(self):
        # The exported configuration of a newborn of a rough generation is that world: evaluated
        # there its learned brain scores its recorded fitness, on flat ground another.
        born = [i for i in self.generations[1].offspring if self.individuals[i].was_learned]
        self.assertTrue(born, "no newborn of generation 1 has hinges")
        recorded = self.individuals[born[0]].fitness_after
        self.assertEqual(self.evaluate(born[0]), recorded)

        def flat(config):
            config["environment"] = {"kind": "flat"}
        self.assertNotEqual(self.evaluate(born[0], flat), recorded)
        # And one of generation 0, learned on flat ground, scores its own there.
        first = [i for i in self.generations[0].offspring if self.individuals[i].was_learned][0]
        self.assertEqual(self.evaluate(first), self.individuals[first].fitness_after)

    def test_watch_draws_the_requests_ground(self):
        config = rospy.get_param("~config")
        _, body, brain = load_robot(os.path.join(os.path.dirname(config), "robots", "spider.yaml"))
        task = load_task(config)
        task.duration = 0.4
        arrays = []
        subscriber = rospy.Subscriber("/a/environment_markers", MarkerArray, arrays.append)
        settings = load_settings(config, environment={"kind": "slope", "angle": 0.2, "direction": 0.0})
        response = rospy.ServiceProxy("/a/watch", Watch)(
            WatchRequest(settings=settings, body=body, brain=brain, task=task, speed=0.0))
        self.assertTrue(response.success, response.message)
        deadline = time.time() + 10.0
        while not arrays and time.time() < deadline:
            time.sleep(0.1)
        subscriber.unregister()
        self.assertTrue(arrays, "watch published no environment markers")
        plates = [m for m in arrays[-1].markers if m.action == Marker.ADD]
        self.assertEqual([m.type for m in plates], [Marker.CUBE])
        # Tilted by 0.2 rad about -y (uphill toward +x): the quaternion's half angle.
        q = plates[0].pose.orientation
        self.assertAlmostEqual(q.w, math.cos(0.1))
        self.assertAlmostEqual(q.y, -math.sin(0.1))
        self.assertAlmostEqual(q.x, 0.0)

    def replay_markers(self, individual):
        arrays = []
        subscriber = rospy.Subscriber("/replay_env/environment_markers", MarkerArray, arrays.append)
        out = subprocess.run(["rosrun", "lamarck_evolution", "replay", self.bag, "--id", str(individual),
                              "--rate", "0", "__ns:=/replay_env"], capture_output=True, text=True, timeout=120)
        deadline = time.time() + 10.0
        while not arrays and time.time() < deadline:
            time.sleep(0.1)
        subscriber.unregister()
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertTrue(arrays, "the replay published no environment markers")
        return [m for m in arrays[-1].markers if m.action == Marker.ADD]

    def test_the_replay_draws_its_generations_ground(self):
        rough = [i for i in self.generations[2].population if self.individuals[i].generation >= 1][0]
        terrain = self.replay_markers(rough)
        self.assertEqual(len(terrain), 1)
        self.assertEqual(terrain[0].type, Marker.TRIANGLE_LIST)
        self.assertEqual(terrain[0].ns, "replay_env/environment")
        self.assertEqual(len(terrain[0].points) % 3, 0)
        heights = [p.z for p in terrain[0].points]
        self.assertGreater(max(heights) - min(heights), 0.01)
        self.assertLessEqual(max(abs(h) for h in heights), 0.03)
        xs = [p.x for p in terrain[0].points]
        self.assertAlmostEqual(min(xs), -3.0)
        self.assertAlmostEqual(max(xs), 3.0)
        # Generation 0 walked on flat ground: nothing to draw but rviz's grid.
        flat = min(self.generations[0].population)
        self.assertEqual(self.replay_markers(flat), [])


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "environments", EnvironmentTest)

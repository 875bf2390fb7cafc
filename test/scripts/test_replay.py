#!/usr/bin/env python3
"""rostest: replaying a run's individuals from its bag, without simulation.

A tiny Lamarckian run through the real nodes gives a bag with motions. The replay node on it
sets the body's URDF as robot_description, and its floating base (world -> NS/core) follows the
recorded trajectory sample for sample; on a copy of the bag without motions it simulates again
(and says so) with the same result. export_replay writes each walk's URDF, joint states and
base in simulated time, and play_replay of it (robot_state_publisher per walk, rosbag play
--clock) gives a tf listener every module's frame and /clock the bag's times. rviz with the
shipped configuration (a RobotModel display), under Xvfb, shows the module colours during a
replay.launch. The module poses themselves are compared with the simulator's in
robot_state.test."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import matplotlib.image
import numpy
import rosbag
import rospy
import rostest
import tf2_ros
from rosgraph_msgs.msg import Clock
from tf2_msgs.msg import TFMessage

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import start_xvfb  # noqa: E402

MOTIONS = "/lamarck/motions"
FRAME_RATE = 25.0  # replay frames per simulated second: the recorded motion rate, so frames fall on samples


def read_run(path):
    info, individuals, generations, motions = None, {}, {}, {}
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages():
            if topic == "/lamarck/run_info":
                info = msg
            elif topic == "/lamarck/individuals":
                individuals[msg.id] = msg
            elif topic == "/lamarck/generations":
                generations[msg.index] = msg
            elif topic == MOTIONS:
                motions[msg.id] = msg.motion
    return info, individuals, generations, motions


def fittest(individuals, generations):
    last = generations[max(generations)]
    return sorted(last.population, key=lambda i: (-individuals[i].fitness_after, i))


class FrameRecorder:
    """Every transform of one child frame seen on /tf, in arrival order."""

    def __init__(self, child):
        self.child = child
        self.seen = []
        self.subscriber = rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=1000)

    def on_tf(self, msg):
        for t in msg.transforms:
            if t.child_frame_id == self.child:
                p = t.transform.translation
                self.seen.append((t.header.stamp.to_sec(), (p.x, p.y, p.z)))

    def close(self):
        self.subscriber.unregister()


class ReplayTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_replay")
        rospy.wait_for_service("/a/learn", timeout=60.0)
        cls.dir = tempfile.mkdtemp(prefix="lamarck_replay_test_")
        # The tests replay the two fittest individuals' recorded motions, so they need a run
        # whose two fittest were learned (bodies with hinges): the first such seed from 2 on.
        for seed in range(2, 12):
            cls.bag = os.path.join(cls.dir, "run_%d.bag" % seed)
            subprocess.run(["rosrun", "lamarck_evolution", "evolver", "__name:=evolver_replay_test_%d" % seed,
                            "_config:=" + rospy.get_param("~config"), "_mode:=lamarckian", "_seed:=%d" % seed,
                            "_bag:=" + cls.bag, "_learners:=/a/learn"], check=True, timeout=300)
            cls.info, cls.individuals, cls.generations, cls.motions = read_run(cls.bag)
            top = fittest(cls.individuals, cls.generations)[:2]
            if all(i in cls.motions for i in top):
                break
        cls.tf = tf2_ros.Buffer(cache_time=rospy.Duration(600))
        cls.listener = tf2_ros.TransformListener(cls.tf)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def replay(self, bag, ns, *args):
        recorder = FrameRecorder(ns + "/core")
        time.sleep(0.5)
        out = subprocess.run(["rosrun", "lamarck_evolution", "replay", bag, *args, "--frame-rate", str(FRAME_RATE),
                              "__ns:=/" + ns], capture_output=True, text=True, timeout=120)
        time.sleep(0.5)
        recorder.close()
        self.assertEqual(out.returncode, 0, out.stderr)
        return out.stdout, recorder.seen

    def assert_follows_recording(self, individual, motion, seen, rate):
        """Frame k of the replay shows the recorded sample k; the recorded trajectory (at the
        task's sample rate) is every few frames of it."""
        self.assertGreater(len(seen), 0.8 * len(motion.time), "too few core frames arrived")
        width = motion.qpos_width
        # Stamps follow the replay's schedule (t / rate after its start): place each frame on the
        # frame grid, and anchor the grid at the frame whose position matches a sample exactly.
        first_stamp = seen[0][0]
        offsets = [round((stamp - first_stamp) * rate * FRAME_RATE) for stamp, _ in seen]
        start = None
        for k in range(len(motion.time)):
            if tuple(motion.qpos[k * width:k * width + 3]) == seen[0][1]:
                start = k
                break
        self.assertIsNotNone(start, "the first core frame is none of the recorded samples")
        for offset, (_, position) in zip(offsets, seen):
            k = start + offset
            self.assertLess(k, len(motion.time))
            for axis in range(3):
                self.assertAlmostEqual(position[axis], motion.qpos[k * width + axis], places=12)
        trajectory = individual.trajectory
        samples_per_point = round(FRAME_RATE / (len(trajectory.time) - 1) * trajectory.time[-1])
        by_frame = {start + offset: position for offset, (_, position) in zip(offsets, seen)}
        checked = 0
        for j, point in enumerate(trajectory.core):
            frame = j * samples_per_point
            if frame in by_frame:
                self.assertAlmostEqual(by_frame[frame][0], point.x, places=12)
                self.assertAlmostEqual(by_frame[frame][1], point.y, places=12)
                self.assertAlmostEqual(by_frame[frame][2], point.z, places=12)
                checked += 1
        self.assertGreater(checked, 0.8 * len(trajectory.core))

    def test_bag_records_a_motion_per_learned_individual(self):
        learned = {i for i, ind in self.individuals.items() if ind.was_learned}
        self.assertEqual(set(self.motions), learned)
        for i in learned:
            motion = self.motions[i]
            self.assertEqual(motion.rate, 25.0)
            self.assertEqual(len(motion.qpos), len(motion.time) * motion.qpos_width)
            self.assertAlmostEqual(motion.time[-1], self.individuals[i].trajectory.time[-1])

    def test_replay_of_the_best_publishes_every_module_and_the_recorded_path(self):
        best = fittest(self.individuals, self.generations)[0]
        individual = self.individuals[best]
        out, seen = self.replay(self.bag, "replay_best", "--best", "--rate", "2")
        self.assertIn("individual %d of generation %d" % (best, individual.generation), out)
        self.assertIn("no simulation", out)
        description = rospy.get_param("/replay_best/robot_description")
        for m in range(len(individual.body.modules)):
            self.assertIn('<link name="replay_best/module_%d"/>' % m, description)
        self.assert_follows_recording(individual, self.motions[best], seen, 2.0)

    def test_replay_by_id_and_rank_and_a_clear_error(self):
        ranking = fittest(self.individuals, self.generations)
        out, _ = self.replay(self.bag, "replay_rank", "--rank", "2", "--rate", "0")
        self.assertIn("individual %d of generation" % ranking[1], out)
        out, _ = self.replay(self.bag, "replay_id", "--id", "0", "--rate", "0")
        self.assertIn("individual 0 of generation 0", out)
        missing = subprocess.run(["rosrun", "lamarck_evolution", "replay", self.bag, "--id", "999"],
                                 capture_output=True, text=True, timeout=60)
        self.assertNotEqual(missing.returncode, 0)
        self.assertIn("no individual 999", missing.stderr)

    def test_a_bag_without_motions_is_simulated_again_with_the_same_path(self):
        old = os.path.join(self.dir, "without_motions.bag")
        with rosbag.Bag(self.bag) as source, rosbag.Bag(old, "w") as target:
            for topic, msg, stamp in source.read_messages(raw=True):
                if topic != MOTIONS:
                    target.write(topic, msg, stamp, raw=True)
        best = fittest(self.individuals, self.generations)[0]
        out, seen = self.replay(old, "replay_old", "--best", "--rate", "2")
        self.assertIn("simulated again", out)
        self.assert_follows_recording(self.individuals[best], self.motions[best], seen, 2.0)

    def test_export_replay_bag_plays_with_robot_state_publisher(self):
        out_bag = os.path.join(self.dir, "replay.bag")
        subprocess.run(["rosrun", "lamarck_evolution", "export_replay", self.bag, "--best", "2", "--out", out_bag,
                        "--prefix", "exported/"], check=True, timeout=120)
        ranking = fittest(self.individuals, self.generations)
        counts, end, descriptions = {}, 0.0, {}
        with rosbag.Bag(out_bag) as bag:
            for topic, msg, stamp in bag.read_messages():
                counts[topic] = counts.get(topic, 0) + 1
                end = stamp.to_sec()
                if topic == "/tf":
                    self.assertEqual(len(msg.transforms), 1)
                    for t in msg.transforms:
                        self.assertEqual(t.header.stamp, stamp)
                        self.assertTrue(t.child_frame_id.endswith("/core"), t.child_frame_id)
                elif topic.endswith("/robot_description"):
                    descriptions[topic] = msg.data
        walks = [len(self.motions[i].time) for i in ranking[:2]]
        self.assertEqual(counts, {"/tf": sum(walks), "/robot_markers": sum(walks),
                                  "/exported/walk_1/robot_description": 1, "/exported/walk_2/robot_description": 1,
                                  "/exported/walk_1/joint_states": walks[0],
                                  "/exported/walk_2/joint_states": walks[1]})
        for m in range(len(self.individuals[ranking[1]].body.modules)):
            self.assertIn('<link name="exported/walk_2/module_%d"/>' % m,
                          descriptions["/exported/walk_2/robot_description"])
        # Exporting over an existing file is refused and leaves it alone.
        again = subprocess.run(["rosrun", "lamarck_evolution", "export_replay", self.bag, "--out", out_bag],
                               capture_output=True, text=True, timeout=60)
        self.assertNotEqual(again.returncode, 0)
        self.assertIn("exists already", again.stderr)

        clocks = []
        clock = rospy.Subscriber("/clock", Clock, lambda msg: clocks.append(msg.clock.to_sec()))
        subprocess.run(["rosrun", "lamarck_evolution", "play_replay", "--no-rviz", "--rate", "4", out_bag],
                       check=True, timeout=120)
        clock.unregister()
        self.assertFalse(rospy.has_param("/use_sim_time"), "play_replay left /use_sim_time set")
        for m in range(len(self.individuals[ranking[1]].body.modules)):
            self.assertTrue(self.tf.can_transform("world", "exported/walk_2/module_%d" % m, rospy.Time(0),
                                                  rospy.Duration(2.0)), "no exported frame for module %d" % m)
        self.assertTrue(clocks, "rosbag play --clock published no clock")
        self.assertGreaterEqual(min(clocks), 1.0 - 1e-6)
        self.assertLessEqual(max(clocks), end + 1e-6)

    def test_rviz_with_the_shipped_configuration_shows_the_module_colours(self):
        shot = os.path.join(self.dir, "rviz.png")
        xvfb_log = open(os.path.join(self.dir, "xvfb.log"), "w")
        display, xvfb = start_xvfb(xvfb_log)
        env = dict(os.environ, DISPLAY=display)
        # replay.launch as a user starts it: replay, robot_state_publisher and rviz in one namespace.
        replay = subprocess.Popen(["roslaunch", "lamarck_evolution", "replay.launch", "bag:=" + self.bag,
                                   "ns:=viewed"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            colours = {}
            grab_error = ""
            deadline = time.time() + 90.0
            while time.time() < deadline:
                time.sleep(3.0)
                grab = subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "x11grab", "-video_size",
                                       "1280x800", "-i", display, "-frames:v", "1", shot],
                                      capture_output=True, text=True, timeout=60)
                if grab.returncode != 0:
                    grab_error = grab.stderr
                    continue
                colours = colour_counts(matplotlib.image.imread(shot))
                if all(count > 20 for count in colours.values()):
                    break
        finally:
            replay.send_signal(signal.SIGINT)  # roslaunch stops its nodes on SIGINT
            replay.wait(timeout=60)
            for process in (xvfb,):
                process.terminate()
                process.wait(timeout=30)
        best = self.individuals[fittest(self.individuals, self.generations)[0]]
        xvfb_log.close()
        with open(xvfb_log.name) as log:
            self.assertTrue(colours, "no screenshot of %s: %s (Xvfb: %s)" % (display, grab_error, log.read()[-2000:]))
        self.assertGreater(colours["core"], 20, "no core (yellow) in %s: %s" % (shot, colours))
        self.assertGreater(colours["targets"], 20, "no targets (violet) in %s: %s" % (shot, colours))
        if any(m.type == 2 for m in best.body.modules):
            self.assertGreater(colours["hinge"], 20, "no hinge (green) in %s: %s" % (shot, colours))
        if any(m.type == 1 for m in best.body.modules):
            self.assertGreater(colours["brick"], 20, "no brick (red) in %s: %s" % (shot, colours))


def colour_counts(image):
    """Pixels of each module colour (core yellow, brick red, hinge green: the URDF's materials, drawn by
    rviz's RobotModel display where robot_state_publisher puts the links) and of the targets
    (violet), by the ratios of their channels, which rviz's shading keeps. Only the right part of
    the window counts: the 3D view, not the panel's icons."""
    view = image[:, image.shape[1] // 3:, :]
    r, g, b = (view[:, :, k].astype(numpy.float64) for k in range(3))
    return {
        "core": int(numpy.sum((r > 0.5) & (g > 0.6 * r) & (g < r) & (b < 0.35 * r))),
        "brick": int(numpy.sum((r > 0.4) & (g < 0.4 * r) & (b < 0.4 * r) & (numpy.abs(g - b) < 0.1))),
        "hinge": int(numpy.sum((g > 0.3) & (r > 0.12 * g) & (r < 0.5 * g) & (b < 0.5 * g))),
        "targets": int(numpy.sum((b > 0.4) & (r > 0.45 * b) & (r < 0.85 * b) & (g < 0.85 * r))),
    }


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "replay", ReplayTest)

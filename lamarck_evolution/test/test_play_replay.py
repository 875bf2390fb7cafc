#!/usr/bin/env python3
"""play_replay stopped by SIGTERM (as a supervisor or `kill` stops it) or by Ctrl-C ends every
process it started (a robot_state_publisher per walk, rosbag play) and puts /use_sim_time back.
On a small replay bag written here, with a master of its own on a free port."""
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest
import xmlrpc.client
from pathlib import Path

import rospkg

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def children_of(pid):
    """The pids whose parent is `pid`."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open("/proc/%s/stat" % entry) as stream:
                    fields = stream.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                found.append(int(entry))
    return found


def running(pid):
    try:
        with open("/proc/%d/stat" % pid) as stream:
            return stream.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


class PlayReplaySignalsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.port = free_port()
        cls.env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % cls.port)
        cls.master = subprocess.Popen(["roscore", "-p", str(cls.port)], env=cls.env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL)
        cls.proxy = xmlrpc.client.ServerProxy(cls.env["ROS_MASTER_URI"])
        deadline = time.time() + 60
        while time.time() < deadline:
            try:
                cls.proxy.getSystemState("/test")
                break
            except OSError:
                time.sleep(0.3)
        cls.bag = os.path.join(cls.tmp.name, "replay.bag")
        robot = os.path.join(rospkg.RosPack().get_path("lamarck_core"), "config", "robots", "spider.yaml")
        urdf = subprocess.run(["rosrun", "lamarck_sim", "export_urdf", robot, "--prefix", "w/walk_1/"],
                              capture_output=True, text=True, check=True, timeout=60).stdout
        import rosbag
        from genpy import Time
        from geometry_msgs.msg import TransformStamped
        from std_msgs.msg import String
        from tf2_msgs.msg import TFMessage
        with rosbag.Bag(cls.bag, "w") as bag:
            bag.write("/w/walk_1/robot_description", String(data=urdf), Time(1))
            for k in range(60):  # half a minute of simulated time
                t = TransformStamped()
                t.header.stamp = Time(1 + 0.5 * k)
                t.header.frame_id, t.child_frame_id = "world", "w/walk_1/core"
                t.transform.rotation.w = 1.0
                bag.write("/tf", TFMessage(transforms=[t]), t.header.stamp)

    @classmethod
    def tearDownClass(cls):
        cls.master.terminate()
        cls.master.wait(timeout=60)
        cls.tmp.cleanup()

    def has_param(self, name):
        return self.proxy.hasParam("/test", name)[2]

    def stop_with(self, signum, started_ignoring_sigint=False):
        # As from a terminal (the default SIGINT, which nosetests' workers ignore and hand on), or
        # as a script's background job (SIGINT ignored).
        def start_as_asked():
            signal.signal(signal.SIGINT, signal.SIG_IGN if started_ignoring_sigint else signal.SIG_DFL)
        play = subprocess.Popen([sys.executable, str(SCRIPTS / "play_replay"), "--no-rviz", "--loop", self.bag],
                                env=self.env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                                preexec_fn=start_as_asked)
        # A robot_state_publisher and rosbag play, both up.
        deadline = time.time() + 60
        started = []
        while time.time() < deadline and len(started) < 2:
            started = children_of(play.pid)
            time.sleep(0.2)
        self.assertEqual(len(started), 2, "play_replay did not start its two processes")
        while time.time() < deadline and not self.has_param("/use_sim_time"):
            time.sleep(0.2)
        time.sleep(2.0)
        self.assertTrue(self.has_param("/use_sim_time"))
        play.send_signal(signum)
        _, errors = play.communicate(timeout=60)
        self.assertEqual(play.returncode, 0, errors)
        self.assertNotIn("Traceback", errors)
        deadline = time.time() + 15
        while time.time() < deadline and any(running(pid) for pid in started):
            time.sleep(0.2)
        self.assertEqual([pid for pid in started if running(pid)], [], "processes left running")
        self.assertFalse(self.has_param("/use_sim_time"), "/use_sim_time left set")
        self.assertFalse(self.has_param("/w/walk_1/robot_description"))

    def test_sigterm_stops_everything_it_started(self):
        self.stop_with(signal.SIGTERM)

    def test_ctrl_c_stops_everything_it_started(self):
        self.stop_with(signal.SIGINT)

    def test_started_in_the_background_sigterm_stops_it_without_a_traceback(self):
        # A background job of a script starts with SIGINT ignored, and so would its rosbag play,
        # whose signal handlers then fail with a traceback.
        self.stop_with(signal.SIGTERM, started_ignoring_sigint=True)


if __name__ == "__main__":
    unittest.main()

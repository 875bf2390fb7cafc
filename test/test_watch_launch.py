#!/usr/bin/env python3
"""watch.launch as a user starts it, with paths relative to the caller's directory: it finds the
robot file and the configuration there (not in ~/.ros), sets robot_description, walks the robot,
and when the walk ends (loop:=false) the launch and its sim server and robot_state_publisher
stay up (rviz would stay open). Starts its own master on a free port."""
import os
import signal
import socket
import subprocess
import time
import unittest
import xmlrpc.client

import rospkg


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


class WatchLaunchTest(unittest.TestCase):
    def test_watch_stays_after_the_walk_and_takes_relative_paths(self):
        port = free_port()
        robots = os.path.join(rospkg.RosPack().get_path("lamarck_core"), "config", "robots")
        # PWD as a shell sets it for the commands it starts in that directory.
        env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port, PWD=robots)
        launch = subprocess.Popen(["roslaunch", "-p", str(port), "lamarck_evolution", "watch.launch",
                                   "robot:=spider.yaml", "config:=../test.yaml", "rviz:=false", "loop:=false",
                                   "speed:=0"], cwd=robots, env=env, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True)
        output = []
        try:
            deadline = time.time() + 120
            while time.time() < deadline and not any("fitness " in line for line in output):
                if launch.poll() is not None:
                    break
                line = launch.stdout.readline()
                if not line:
                    break
                output.append(line)
                if "has died" in line:
                    break
            self.assertTrue(any("fitness " in line for line in output), "".join(output))
            # The line names the robot and the walk.
            self.assertTrue(any("watch: spider, walk 1: fitness " in line for line in output), "".join(output))
            time.sleep(3.0)
            self.assertIsNone(launch.poll(), "the launch ended with the walk:\n" + "".join(output))
            nodes = subprocess.run(["rosnode", "list"], env=env, capture_output=True, text=True, timeout=30).stdout
            self.assertIn("/sim_server", nodes)
            self.assertIn("/robot_state_publisher", nodes)
            code, message, description = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"]).getParam(
                "/test_watch_launch", "/robot_description")
            self.assertEqual(code, 1, message)
            for m in range(9):  # the spider's modules
                self.assertIn('<link name="module_%d"/>' % m, description)
        finally:
            launch.send_signal(signal.SIGINT)
            launch.communicate(timeout=60)


if __name__ == "__main__":
    unittest.main()

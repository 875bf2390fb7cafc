#!/usr/bin/env python3
"""An ordinary shutdown (Ctrl-C) of a node is clean: exit code 0, no failed assertion. At its
start roscpp withdraws the node's registrations, so the master stops knowing the node while
ros::ok() is still true; the node's master probe must not take that for a lost master and
register again (it asked roscpp for its TCP port, which shutdown had reset: `px != 0`). A probe
period of 2 ms puts a probe inside that window every time. Starts its own master on a free port."""
import os
import signal
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from own_master import start_master  # noqa: E402


class ShutdownTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.port, cls.env, cls.master = start_master()

    @classmethod
    def tearDownClass(cls):
        cls.master.terminate()
        cls.master.wait(timeout=60)

    def stop_cleanly(self, package, node, *params):
        for attempt in range(3):
            run = subprocess.Popen(["rosrun", package, node, "__name:=%s_%d" % (node, attempt),
                                    "_master_probe_period:=0.002", *params], env=self.env,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            time.sleep(2.0)
            run.send_signal(signal.SIGINT)
            output, _ = run.communicate(timeout=60)
            self.assertNotIn("Assertion", output)
            self.assertNotIn("registered", output, "registered again while shutting down")
            self.assertEqual(run.returncode, 0, output)

    def test_sim_server(self):
        self.stop_cleanly("lamarck_sim", "sim_server", "_threads:=1")

    def test_learner(self):
        self.stop_cleanly("lamarck_learning", "learner")


if __name__ == "__main__":
    unittest.main()

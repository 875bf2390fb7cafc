#!/usr/bin/env python3
"""export_robot, export_urdf and report.py fail in one line, never with a traceback: an output
that cannot be written, a garbage or an unindexed bag. export_robot writes nothing when one of
its files cannot be written, and neither it nor export_urdf replaces a file without --force;
export_robot --rank K takes the K-th fittest of the last generation. On synthetic bags
(make_test_bags.py): no ROS master, no simulation."""
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import rospkg
import yaml

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"


def run(args):
    return subprocess.run(args, capture_output=True, text=True, timeout=300)


def export_robot(*args):
    return run([sys.executable, str(SCRIPTS / "export_robot"), *map(str, args)])


class ExportCommandsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = Path(cls.tmp.name)
        made = run([sys.executable, str(SCRIPTS / "make_test_bags.py"), "--out", str(cls.dir), "--runs", "1",
                    "--systems", "lamarckian", "--generations", "3"])
        assert made.returncode == 0, made.stderr
        cls.bag = cls.dir / "lamarckian_0.bag"

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_one_line_error(self, result, *words):
        self.assertNotEqual(result.returncode, 0, result.stdout)
        self.assertNotIn("Traceback", result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        for word in words:
            self.assertIn(word, lines[0])

    def ranked_ids(self):
        import rosbag
        individuals, generations = {}, {}
        with rosbag.Bag(str(self.bag)) as bag:
            for topic, msg, _ in bag.read_messages(topics=["/lamarck/individuals", "/lamarck/generations"]):
                (individuals if topic == "/lamarck/individuals" else generations)[
                    msg.id if topic == "/lamarck/individuals" else msg.index] = msg
        last = generations[max(generations)].population
        return sorted(last, key=lambda i: (-individuals[i].fitness_after, i))

    def test_an_output_that_cannot_be_written_is_one_line_and_nothing_is_written(self):
        self.assert_one_line_error(export_robot(self.bag, "--best", "--out", "/nonexistent/x.yaml"),
                                   "export_robot: cannot write /nonexistent/x.yaml")
        robot = self.dir / "written_alone.yaml"
        result = export_robot(self.bag, "--best", "--out", robot, "--config-out", "/nonexistent/c.yaml")
        self.assert_one_line_error(result, "cannot write /nonexistent/c.yaml")
        self.assertFalse(robot.exists(), "the robot file was written although its configuration could not be")
        self.assertEqual([p.name for p in self.dir.iterdir() if p.name.startswith(".")], [])

    def test_an_existing_file_is_replaced_only_with_force(self):
        robot = self.dir / "existing.yaml"
        robot.write_text("mine\n")
        self.assert_one_line_error(export_robot(self.bag, "--best", "--out", robot),
                                   f"{robot} exists (--force replaces it)")
        self.assertEqual(robot.read_text(), "mine\n")
        config = self.dir / "existing_config.yaml"
        config.write_text("mine too\n")
        self.assert_one_line_error(export_robot(self.bag, "--best", "--out", self.dir / "new.yaml",
                                                "--config-out", config), f"{config} exists")
        self.assertFalse((self.dir / "new.yaml").exists())
        replaced = export_robot(self.bag, "--best", "--out", robot, "--force")
        self.assertEqual(replaced.returncode, 0, replaced.stderr)
        self.assertIn("brain", yaml.safe_load(robot.read_text()))

    def test_rank_takes_the_kth_fittest_of_the_last_generation(self):
        ranked = self.ranked_ids()
        for rank in (1, 2, len(ranked)):
            out = self.dir / f"rank_{rank}.yaml"
            result = export_robot(self.bag, "--rank", rank, "--out", out)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertTrue(result.stdout.startswith(f"individual {ranked[rank - 1]},"), result.stdout)
        best = export_robot(self.bag, "--best", "--out", self.dir / "best.yaml")
        self.assertTrue(best.stdout.startswith(f"individual {ranked[0]},"), best.stdout)
        self.assert_one_line_error(export_robot(self.bag, "--rank", len(ranked) + 1, "--out", self.dir / "no.yaml"),
                                   f"rank {len(ranked) + 1} asked for", f"ranks {len(ranked)} individuals")
        by_id = export_robot(self.bag, "--id", ranked[1], "--out", self.dir / "by_id.yaml")
        self.assertTrue(by_id.stdout.startswith(f"individual {ranked[1]},"), by_id.stdout)

    def test_a_garbage_bag_is_named(self):
        garbage = self.dir / "garbage.bag"
        garbage.write_bytes(os.urandom(4096))
        self.assert_one_line_error(export_robot(garbage, "--best", "--out", self.dir / "g.yaml"),
                                   f"cannot read bag {garbage}: not a rosbag, or damaged")
        self.assert_one_line_error(export_robot(self.dir / "absent.bag", "--best", "--out", self.dir / "g.yaml"),
                                   "cannot read bag", "No such file")

    def test_an_unindexed_bag_says_what_recovers_it(self):
        unindexed = self.dir / "unindexed.bag"
        # A writer that ends without closing its bag leaves it without an index, as a killed run does.
        code = ("import os, rosbag; from lamarck_msgs.msg import Generation; from genpy import Time;"
                f"b = rosbag.Bag({str(unindexed)!r}, 'w'); b.write('/lamarck/generations', Generation(index=0), "
                "Time(1)); b.flush(); os._exit(0)")
        self.assertEqual(run([sys.executable, "-c", code]).returncode, 0)
        self.assert_one_line_error(export_robot(unindexed, "--best", "--out", self.dir / "u.yaml"),
                                   "unindexed", "rosbag reindex", "resuming the run")

    def test_report_names_an_output_directory_it_cannot_write(self):
        result = run([sys.executable, str(SCRIPTS / "report.py"), str(self.bag), "--out", "/proc/nope",
                      "--no-pictures"])
        self.assert_one_line_error(result, "report.py: error: cannot write /proc/nope")
        self.assertEqual(result.returncode, 2)

    def test_export_urdf_replaces_a_file_only_with_force(self):
        robot = os.path.join(rospkg.RosPack().get_path("lamarck_core"), "config", "robots", "spider.yaml")
        urdf = self.dir / "spider.urdf"
        urdf.write_text("mine\n")
        command = ["rosrun", "lamarck_sim", "export_urdf", robot, "--out", str(urdf)]
        self.assert_one_line_error(run(command), f"export_urdf: {urdf} exists (--force replaces it)")
        self.assertEqual(urdf.read_text(), "mine\n")
        replaced = run(command + ["--force"])
        self.assertEqual(replaced.returncode, 0, replaced.stderr)
        self.assertIn("<robot", urdf.read_text())
        # The bag's export_urdf refuses before it reads the bag.
        self.assert_one_line_error(run(["rosrun", "lamarck_evolution", "export_urdf", str(self.bag), "--out",
                                        str(urdf)]), f"{urdf} exists (--force replaces it)")


if __name__ == "__main__":
    unittest.main()

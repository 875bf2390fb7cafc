#!/usr/bin/env python3
"""The install space on its own: a clean clone of the repository (so only what is committed)
is built with `catkin_make install`, then everything but install/ is deleted, and from a
directory outside it, in an environment that only sources install/setup.bash:
  - the packages, launch files, configurations, rviz file, headers and scripts are found;
  - every launch file resolves ($(find ...), includes) to files of the install space;
  - a command's default configuration is the installed one, and without the package it says so;
  - `roslaunch lamarck_evolution lamarckian.launch` runs a tiny evolution to its end, recorded
    to a bag with every generation.
No file of the install space may name the source or build tree."""
import json
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import unittest
from pathlib import Path

import rosbag
import yaml

ROOT = Path(__file__).resolve().parent.parent
BUILD_TIMEOUT = 3600  # seconds: the whole suite, built on two cores
RUN_TIMEOUT = 900  # seconds: the tiny evolution of config/test_evolution.yaml
LAUNCH_FILES = sorted(p.name for p in (ROOT / "launch").glob("*.launch"))
# Launch arguments without a default.
# (replay.launch's bag: written by the test, as the launch file reads the body's URDF from it.)
REQUIRED_ARGS = {"experiment.launch": ["mode:=lamarckian"], "replay.launch": ["bag:=REPLAYABLE_BAG"]}
# Launch files whose nodes read no experiment file: replay takes the run's settings from its bag,
# and watch's command sends its --config's settings with its request.
WITHOUT_CONFIG = {"replay.launch", "watch.launch"}


def write_replayable_bag(path):
    """The least a run's bag needs for a replay: the run's configuration and one individual."""
    from lamarck_msgs.msg import Individual, Module, RobotBody, RunInfo
    with rosbag.Bag(str(path), "w") as bag:
        bag.write("/lamarck/run_info", RunInfo(config_yaml=(ROOT / "config" / "paper.yaml").read_text()))
        core = Module(type=Module.CORE, parent=-1)
        bag.write("/lamarck/individuals", Individual(id=0, body=RobotBody(modules=[core])))


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


class InstallSpaceTest(unittest.TestCase):
    maxDiff = None  # a failure lists every offending file

    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="lamarck_install_"))
        cls.ws = cls.tmp / "ws"
        cls.install = cls.ws / "install"
        cls.outside = cls.tmp / "elsewhere"
        cls.outside.mkdir()
        (cls.tmp / "ros_home").mkdir()
        # Nothing of the calling environment (a sourced devel space, make's job server) may
        # reach the build or the nodes.
        cls.base_env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", str(cls.tmp)), "LANG": "C.UTF-8"}
        subprocess.run(["git", "clone", "-q", "--no-hardlinks", str(ROOT), str(cls.ws)], check=True,
                       env=cls.base_env, timeout=300)
        # Built as the Makefile builds: through ccache with paths relative to the workspace, so
        # that objects the workspace's own build compiled are taken from the cache.
        build_env = dict(cls.base_env, CCACHE_BASEDIR=str(cls.ws), CCACHE_NOHASHDIR="true")
        build = subprocess.run(
            ["catkin_make", "--source", ".", "-DPYTHON_EXECUTABLE=/usr/bin/python3", "-DCMAKE_BUILD_TYPE=Release",
             "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache", "-DCMAKE_C_COMPILER_LAUNCHER=ccache", "install", "-j2"],
            cwd=cls.ws, env=build_env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
            timeout=BUILD_TIMEOUT)
        if build.returncode != 0:
            shutil.rmtree(cls.tmp, ignore_errors=True)
            raise AssertionError("catkin_make install failed:\n" + build.stdout[-4000:])
        # The source and build trees go away: whatever still works uses the install space only.
        cls.removed = sorted(p.name for p in cls.ws.iterdir() if p.name != "install")
        for name in cls.removed:
            path = cls.ws / name
            if path.is_dir() and not path.is_symlink():
                shutil.rmtree(path)
            else:
                path.unlink()
        cls.master_port = free_port()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def run_installed(self, command, timeout=120):
        """A shell command in the install space's environment, from a directory outside it."""
        full_env = dict(self.base_env, ROS_HOME=str(self.tmp / "ros_home"),
                        ROS_MASTER_URI=f"http://localhost:{self.master_port}")
        script = f'source "{self.install}/setup.bash" && {command}'
        # A session of its own, so that a timeout also ends roslaunch's master and nodes.
        with subprocess.Popen(["bash", "-c", script], cwd=self.outside, env=full_env, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True, start_new_session=True) as process:
            try:
                stdout, stderr = process.communicate(timeout=timeout)
            except subprocess.TimeoutExpired:
                os.killpg(process.pid, signal.SIGKILL)
                process.communicate()
                raise
        return subprocess.CompletedProcess(process.args, process.returncode, stdout, stderr)

    def test_packages_resolve_to_the_install_space(self):
        for package in ("lamarck_core", "lamarck_msgs", "lamarck_conversions", "lamarck_sim", "lamarck_learning",
                        "lamarck_evolution"):
            found = self.run_installed(f"rospack find {package}")
            self.assertEqual(found.returncode, 0, found.stdout + found.stderr)
            self.assertEqual(found.stdout.strip(), str(self.install / "share" / package))

    def test_installed_files(self):
        share = self.install / "share"
        for name in LAUNCH_FILES:
            self.assertTrue((share / "lamarck_evolution" / "launch" / name).is_file(), name)
        for name in ("paper.yaml", "quick.yaml", "test.yaml", "test_evolution.yaml", "robots/plus.yaml"):
            self.assertTrue((share / "lamarck_core" / "config" / name).is_file(), name)
        self.assertTrue((share / "lamarck_sim" / "rviz" / "watch.rviz").is_file())
        include = self.install / "include"
        for header in ("lamarck_core/config.hpp", "lamarck_conversions/default_config.hpp",
                       "lamarck_conversions/conversions.hpp", "lamarck_sim/sim_server.hpp",
                       "lamarck_learning/learner.hpp", "lamarck_evolution/evolver.hpp"):
            self.assertTrue((include / header).is_file(), header)
        lib = self.install / "lib"
        for program in ("lamarck_sim/sim_server", "lamarck_sim/evaluate", "lamarck_sim/render", "lamarck_sim/watch",
                        "lamarck_sim/timestep_study", "lamarck_learning/learner", "lamarck_learning/learn",
                        "lamarck_evolution/evolver", "lamarck_evolution/ted", "lamarck_evolution/body_measures",
                        "lamarck_evolution/replay", "lamarck_evolution/export_replay", "lamarck_evolution/report.py",
                        "lamarck_evolution/export_robot", "lamarck_evolution/progress_display.py",
                        "lamarck_evolution/make_test_bags.py"):
            self.assertTrue(os.access(lib / program, os.X_OK), program)
        # The report's package, in the Python path that install/setup.bash sets.
        self.assertTrue((lib / "python3" / "dist-packages" / "lamarck_report" / "command.py").is_file())
        loader = self.install / "share" / "lamarck_evolution" / "scripts" / "env_loader.sh"
        self.assertTrue(os.access(loader, os.X_OK), loader)

    def test_no_file_names_the_source_or_build_tree(self):
        trees = [str(self.ws / name).encode() for name in self.removed] + [str(ROOT).encode()]
        offenders = []
        for path in self.install.rglob("*"):
            # Bytecode records the file it was compiled from, for tracebacks only: genmsg compiles
            # the messages' Python modules in the devel space before installing them.
            if path.is_file() and not path.is_symlink() and path.suffix != ".pyc":
                data = path.read_bytes()
                offenders += [f"{path}: {tree.decode()}" for tree in trees if tree in data]
        self.assertEqual(offenders, [])

    def test_launch_files_resolve_in_the_install_space(self):
        bag = self.tmp / "replayable.bag"
        write_replayable_bag(bag)
        for name in LAUNCH_FILES:
            args = " ".join(REQUIRED_ARGS.get(name, [])).replace("REPLAYABLE_BAG", str(bag))
            files = self.run_installed(f"roslaunch --files lamarck_evolution {name} {args}")
            self.assertEqual(files.returncode, 0, files.stdout + files.stderr)
            paths = files.stdout.split()
            self.assertIn(str(self.install / "share" / "lamarck_evolution" / "launch" / name), paths)
            for path in paths:
                self.assertTrue(path.startswith(str(self.install)), f"{name}: {path}")
            params = self.run_installed(f"roslaunch --dump-params lamarck_evolution {name} {args}")
            self.assertEqual(params.returncode, 0, params.stdout + params.stderr)
            dumped = yaml.safe_load(params.stdout)
            configs = [value for key, value in dumped.items() if key.endswith("/config")]
            if name in WITHOUT_CONFIG:
                self.assertEqual(configs, [], name)
                continue
            self.assertTrue(configs, f"{name} sets no node's config")
            for value in configs:
                self.assertEqual(value, str(self.install / "share" / "lamarck_core" / "config" / "paper.yaml"), name)

    def test_default_configuration_is_the_installed_one(self):
        robot = self.install / "share" / "lamarck_core" / "config" / "robots" / "plus.yaml"
        default = self.run_installed(f'rosrun lamarck_sim evaluate "{robot}" --threads 1')
        self.assertEqual(default.returncode, 0, default.stdout + default.stderr)
        paper = self.install / "share" / "lamarck_core" / "config" / "paper.yaml"
        given = self.run_installed(f'rosrun lamarck_sim evaluate "{robot}" --threads 1 --config "{paper}"')
        self.assertEqual(given.returncode, 0, given.stdout + given.stderr)
        fitness = [json.loads(out.stdout.strip().splitlines()[-1])["fitness"] for out in (default, given)]
        self.assertEqual(fitness[0], fitness[1])
        # Without the package on ROS_PACKAGE_PATH, the command says what is missing.
        lost = self.run_installed(f'ROS_PACKAGE_PATH=/nonexistent "{self.install}/lib/lamarck_sim/evaluate" "{robot}"')
        self.assertNotEqual(lost.returncode, 0)
        self.assertIn("lamarck_core", json.loads(lost.stdout.strip().splitlines()[-1])["error"])

    def test_tiny_evolution_through_roslaunch(self):
        config = self.install / "share" / "lamarck_core" / "config" / "test_evolution.yaml"
        bag_path = self.tmp / "results" / "lamarckian_1.bag"
        run = self.run_installed(
            f'roslaunch --skip-log-check -p {self.master_port} lamarck_evolution lamarckian.launch '
            f'config:="{config}" seed:=1 threads:=1 bag:="{bag_path}"', timeout=RUN_TIMEOUT)
        self.assertTrue(bag_path.is_file(), (run.stdout + run.stderr)[-4000:])
        with rosbag.Bag(str(bag_path)) as bag:
            infos = [msg for _, msg, _ in bag.read_messages(topics=["/lamarck/run_info"])]
            generations = [msg.index for _, msg, _ in bag.read_messages(topics=["/lamarck/generations"])]
        self.assertEqual(len(infos), 1)
        self.assertEqual((infos[0].mode, infos[0].seed), ("lamarckian", 1))
        wanted = yaml.safe_load(infos[0].config_yaml)["evolution"]["generations"]
        self.assertEqual(wanted, 2)
        self.assertEqual(generations, list(range(wanted)))


if __name__ == "__main__":
    unittest.main()

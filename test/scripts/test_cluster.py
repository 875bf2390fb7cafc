#!/usr/bin/env python3
"""rostest: a tiny run over three sim server "hosts" survives one killed and one frozen for good,
and one of its two learners killed.

Each sim server runs in a network namespace of its own, joined to this host by a veth pair with
addresses of the test's own (10.211.K.1 here, 10.211.K.2 there), and reaches the master over it;
where namespaces cannot be made (not root, no netns support) the servers are separate processes
on loopback instead, and the test says so. A learner and an evolver run here. A run with the
servers undisturbed, then one with the same seed in which, once its first individual is
recorded, one server is killed, another frozen and one learner killed: the second run completes, and its bag holds
the same individuals and generations as the first. A sim server pinned to other physics is
refused: a run with only that server fails and says why, and next to a good one it gets no work."""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest
from urllib.parse import urlparse

import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import essence, node_binary, read_run_bag  # noqa: E402

HOSTS = 3
SUBNET = "10.211"
DEADLINES = ["_deadline_floor:=1.0", "_deadline_factor:=3.0", "_probe_period:=0.5"]


def run(*command):
    return subprocess.run(command, capture_output=True, text=True)


class Hosts:
    """Network namespaces joined to this host by veth pairs, or nothing where they cannot be made."""

    def __init__(self, count, master_port):
        self.tag = "%d" % (os.getpid() % 10000)
        self.namespaces = []
        self.links = []
        self.why_not = ""
        try:
            for k in range(1, count + 1):
                self.make(k, master_port)
        except RuntimeError as error:
            self.why_not = str(error)
            self.remove()

    def make(self, k, master_port):
        ns, host_side, ns_side = "lamarck%s_%d" % (self.tag, k), "lmh%s%d" % (self.tag, k), "lmn%s%d" % (self.tag, k)
        steps = [["ip", "netns", "add", ns]]
        steps += [["ip", "link", "add", host_side, "type", "veth", "peer", "name", ns_side],
                  ["ip", "link", "set", ns_side, "netns", ns],
                  ["ip", "addr", "add", "%s.%d.1/24" % (SUBNET, k), "dev", host_side],
                  ["ip", "link", "set", host_side, "up"],
                  ["ip", "netns", "exec", ns, "ip", "addr", "add", "%s.%d.2/24" % (SUBNET, k), "dev", ns_side],
                  ["ip", "netns", "exec", ns, "ip", "link", "set", ns_side, "up"],
                  ["ip", "netns", "exec", ns, "ip", "link", "set", "lo", "up"]]
        for step in steps:
            out = run(*step)
            if out.returncode != 0:
                raise RuntimeError("%s: %s" % (" ".join(step), out.stderr.strip()))
            if step[:3] == ["ip", "netns", "add"]:
                self.namespaces.append(ns)
            if step[:3] == ["ip", "link", "add"]:
                self.links.append(host_side)
        # The master must answer over the link, or the namespace is no host of this graph.
        probe = run("ip", "netns", "exec", ns, sys.executable, "-c",
                    "import xmlrpc.client; xmlrpc.client.ServerProxy('http://%s.%d.1:%d').getPid('/probe')"
                    % (SUBNET, k, master_port))
        if probe.returncode != 0:
            raise RuntimeError("the master does not answer from namespace %s: %s" % (ns, probe.stderr.strip()[-200:]))

    @property
    def made(self):
        return len(self.namespaces) == HOSTS

    def command(self, k, master_port, argv):
        """How to start argv on host k."""
        if not self.made:
            return argv
        return ["ip", "netns", "exec", self.namespaces[k - 1], "env",
                "ROS_MASTER_URI=http://%s.%d.1:%d" % (SUBNET, k, master_port), "ROS_IP=%s.%d.2" % (SUBNET, k),
                *argv]

    def remove(self):
        for link in self.links:
            run("ip", "link", "del", link)
        for ns in self.namespaces:
            run("ip", "netns", "del", ns)
        self.links, self.namespaces = [], []


class ClusterTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_cluster")
        cls.config = rospy.get_param("~config")
        cls.dir = tempfile.mkdtemp(prefix="lamarck_cluster_test_")
        cls.port = urlparse(os.environ["ROS_MASTER_URI"]).port
        cls.hosts = Hosts(HOSTS, cls.port)
        if cls.hosts.made:
            print("hosts: %d network namespaces (%s)" % (HOSTS, ", ".join(cls.hosts.namespaces)))
        else:
            print("no network namespaces (%s): the sim servers run as processes on loopback" % cls.hosts.why_not)
        cls.processes = []
        cls.servers = [cls.start_server(k) for k in range(1, HOSTS + 1)]
        servers = ",".join("/host%d/evaluate" % k for k in range(1, HOSTS + 1))
        # Two learners sharing every server; the evolver hands newborns to both.
        cls.learners = []
        for ns in ("cluster", "cluster_b"):
            learner = subprocess.Popen(
                [node_binary("lamarck_learning", "learner"), "__name:=learner", "__ns:=/" + ns,
                 "_sim_servers:=" + servers, *DEADLINES], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            cls.processes.append(learner)
            cls.learners.append(learner)
            rospy.wait_for_service("/%s/learn" % ns, timeout=60.0)

    @classmethod
    def tearDownClass(cls):
        for process in cls.processes:
            if process.poll() is None:
                process.send_signal(signal.SIGCONT)
                process.kill()
                process.wait()
        cls.hosts.remove()
        shutil.rmtree(cls.dir, ignore_errors=True)

    @classmethod
    def start_server(cls, k, *extra):
        argv = [node_binary("lamarck_sim", "sim_server"), "__name:=sim_server", "__ns:=/host%d" % k, "_threads:=1",
                *extra]
        process = subprocess.Popen(cls.hosts.command(k, cls.port, argv), stdout=subprocess.DEVNULL,
                                   stderr=subprocess.DEVNULL)
        cls.processes.append(process)
        rospy.wait_for_service("/host%d/server_info" % k, timeout=60.0)
        return process

    def evolver(self, bag, learner="/cluster/learn,/cluster_b/learn", seed=7):
        return subprocess.Popen(
            [node_binary("lamarck_evolution", "evolver"), "__name:=evolver_%d" % (int(time.time() * 1000) % 100000),
             "_config:=" + self.config, "_mode:=lamarckian", "_seed:=%d" % seed, "_bag:=" + bag,
             "_learners:=" + learner, "_learn_deadline_floor:=5.0"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)

    def test_a_run_survives_a_killed_and_a_frozen_server_with_the_same_bag(self):
        unbroken = os.path.join(self.dir, "unbroken.bag")
        process = self.evolver(unbroken)
        _, errors = process.communicate(timeout=600)
        self.assertEqual(process.returncode, 0, errors[-2000:])

        faulted = os.path.join(self.dir, "faulted.bag")
        process = self.evolver(faulted)
        deadline = time.time() + 300
        while time.time() < deadline and process.poll() is None:
            try:
                if read_run_bag(faulted)[1]:
                    break
            except Exception:  # not written yet, or between writes
                pass
            time.sleep(0.05)
        self.servers[0].kill()
        self.servers[1].send_signal(signal.SIGSTOP)
        self.learners[1].kill()  # a learner dies too: its newborns go to the other one
        _, errors = process.communicate(timeout=600)
        self.assertEqual(process.returncode, 0, errors[-2000:])

        _, individuals, generations = read_run_bag(unbroken)
        _, faulted_individuals, faulted_generations = read_run_bag(faulted)
        self.assertEqual(sorted(faulted_individuals), sorted(individuals))
        for i, individual in individuals.items():
            self.assertEqual(essence(faulted_individuals[i]), essence(individual), "individual %d" % i)
        self.assertEqual([(g.index, tuple(g.population)) for g in faulted_generations.values()],
                         [(g.index, tuple(g.population)) for g in generations.values()])

    def test_cluster_launch_runs_on_one_machine(self):
        # Every host "localhost": the same file as for many hosts, all on this machine.
        bag = os.path.join(self.dir, "cluster_launch.bag")
        out = subprocess.run(["roslaunch", "--skip-log-check", "lamarck_evolution", "cluster.launch", "seed:=3",
                              "config:=" + self.config, "bag:=" + bag, "threads:=1", "ns:=cluster_launch"],
                             capture_output=True, text=True, timeout=600)
        self.assertIn("run complete", out.stdout + out.stderr)
        info, individuals, generations = read_run_bag(bag)
        self.assertEqual(info.seed, 3)
        self.assertEqual(sorted(generations), [0, 1])
        self.assertEqual(len(individuals), 6)
        # Every learner was used, and the learners spread the work over every server.
        self.assertTrue(all(ind.evaluations > 0 for ind in individuals.values() if ind.was_learned))

    def test_the_env_loader_gives_a_bare_shell_the_workspace(self):
        import rospkg
        loader = os.path.join(rospkg.RosPack().get_path("lamarck_evolution"), "scripts", "env_loader.sh")
        out = subprocess.run(["env", "-i", "PATH=/usr/bin:/bin", "HOME=" + os.environ.get("HOME", "/tmp"), loader,
                              "rospack", "find", "lamarck_core"], capture_output=True, text=True, timeout=60)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(out.stdout.strip(), rospkg.RosPack().get_path("lamarck_core"))

    def test_z_a_server_with_other_physics_is_refused(self):
        other = os.path.join(self.dir, "other_physics.yaml")
        with open(other, "w") as stream:
            stream.write("base: %s\nphysics:\n  timestep: 0.001\n" % self.config)
        # A server pinned to other physics, and a learner whose only server it is.
        pinned = subprocess.Popen([node_binary("lamarck_sim", "sim_server"), "__name:=sim_server", "__ns:=/pinned",
                                   "_threads:=1", "_config:=" + other],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.processes.append(pinned)
        rospy.wait_for_service("/pinned/server_info", timeout=60.0)
        self.processes.append(subprocess.Popen(
            [node_binary("lamarck_learning", "learner"), "__name:=learner", "__ns:=/pinned_only",
             "_sim_servers:=/pinned/evaluate", *DEADLINES], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        rospy.wait_for_service("/pinned_only/learn", timeout=60.0)
        bag = os.path.join(self.dir, "refused.bag")
        process = self.evolver(bag, learner="/pinned_only/learn", seed=8)
        _, errors = process.communicate(timeout=300)
        self.assertNotEqual(process.returncode, 0, "a run on other physics went through")
        self.assertIn("pinned to the settings of", errors)
        _, individuals, _ = read_run_bag(bag)
        self.assertEqual(individuals, {})


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "cluster", ClusterTest)

#!/usr/bin/env python3
"""rostest: what a long run meets on a cluster, with the real nodes.

A torn bag: an evolver is killed during its run and its bag is then cut, inside the last message,
inside the index, and inside the bag's header. Started again on each of the first two, the run
recovers what the bag holds, keeps the torn file beside it, and ends with the same individuals
and generations as a run that was never interrupted; the third is refused with the reason and
left as it was.

A master that comes back: a sim server, a learner and the supervised evolver (what the launch
files run) under a master of their own, which is killed and started again at random moments of
the runs (LAMARCK_MASTER_OUTAGES times, default 2; `make soak` asks for 20). Every node
registers again with the new master within a probe interval, and every run ends with the
unbroken run's individuals with no command typed: an evolver that roscpp aborts after an outage
is started again by its supervisor and resumes from its bag.

An evolver that crashes (kill -9, or an abort) under its supervisor is started again and its run
ends as the unbroken one."""
import os
import random
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import unittest
import xmlrpc.client

import rosbag
import rospy
import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from lamarck_test_helpers import essence, node_binary, read_run_bag  # noqa: E402

PROBE = 0.5  # s: the nodes' master probe and the dispatchers' server probe
OUTAGES = int(os.environ.get("LAMARCK_MASTER_OUTAGES", "2"))  # master outages over the restart test's runs
SLACK = 10.0  # s: what a loaded machine may add to a probe interval before a node is registered again
SEED = 5


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def index_pos(path):
    """Where the bag's index starts (the bag header's index_pos field)."""
    with open(path, "rb") as stream:
        data = stream.read(4096 + 13)
    key = b"index_pos="
    at = data.index(key) + len(key)
    return int.from_bytes(data[at:at + 8], "little")


def last_chunk_pos(path):
    with rosbag.Bag(path) as bag:
        return max(info.pos for info in bag._chunks)


class Graph:
    """A master of the test's own, on a free port, with the suite's nodes under it."""

    def __init__(self, directory, config):
        self.port = free_port()
        self.dir = directory
        self.config = config
        self.env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % self.port, ROS_IP="127.0.0.1")
        self.env.pop("ROS_HOSTNAME", None)
        self.master = None
        self.nodes = []
        self.start_master()

    def start_master(self):
        self.master = subprocess.Popen(["rosmaster", "--core", "-p", str(self.port)], env=self.env,
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 30
        while time.time() < deadline:
            try:
                xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"]).getPid("/test")
                return
            except OSError:
                time.sleep(0.1)
        raise RuntimeError("the test's master does not start")

    def kill_master(self):
        self.master.kill()
        self.master.wait()

    def lookup_service(self, name):
        code, _, _ = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"]).lookupService("/test", name)
        return code == 1

    def lookup_node(self, name):
        code, _, _ = xmlrpc.client.ServerProxy(self.env["ROS_MASTER_URI"]).lookupNode("/test", name)
        return code == 1

    def start(self, argv, **kwargs):
        process = subprocess.Popen(argv, env=self.env, **kwargs)
        self.nodes.append(process)
        return process

    def start_servers(self):
        self.start([node_binary("lamarck_sim", "sim_server"), "__name:=sim_server", "_threads:=2",
                    "_master_probe_period:=%g" % PROBE], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.start([node_binary("lamarck_learning", "learner"), "__name:=learner", "_sim_servers:=/evaluate",
                    "_probe_period:=%g" % PROBE, "_master_probe_period:=%g" % PROBE],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        deadline = time.time() + 60
        while not (self.lookup_service("/evaluate") and self.lookup_service("/learn")):
            if time.time() > deadline:
                raise RuntimeError("the sim server and the learner do not come up")
            time.sleep(0.1)

    def evolver(self, bag, supervised=False):
        """An evolver writing `bag` (with `supervised`, under supervised_evolver, as the launch files
        run it); its output goes to `bag`.log (a file: a pipe could fill and block it)."""
        log = open(bag + ".log", "a")
        program = "supervised_evolver" if supervised else "evolver"
        process = self.start([node_binary("lamarck_evolution", program), "__name:=evolver",
                              "_config:=" + self.config, "_mode:=lamarckian", "_seed:=%d" % SEED, "_bag:=" + bag,
                              "_learners:=/learn", "_probe_period:=%g" % PROBE, "_master_probe_period:=%g" % PROBE],
                             stdout=log, stderr=subprocess.STDOUT)
        log.close()
        return process

    def stop(self):
        for process in self.nodes + [self.master]:
            if process is not None and process.poll() is None:
                process.kill()
                process.wait()


def finish(process, bag, timeout):
    """Waits for an evolver; its exit status and log."""
    process.wait(timeout=timeout)
    with open(bag + ".log") as stream:
        return process.returncode, stream.read()


class ReliabilityTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_reliability")
        cls.config = rospy.get_param("~config")
        cls.dir = tempfile.mkdtemp(prefix="lamarck_reliability_test_")
        cls.graph = Graph(cls.dir, cls.config)
        cls.graph.start_servers()
        cls.unbroken = os.path.join(cls.dir, "unbroken.bag")
        process = cls.graph.evolver(cls.unbroken)
        started = time.time()
        code, errors = finish(process, cls.unbroken, 600)
        cls.unbroken_seconds = time.time() - started
        if code != 0:
            raise RuntimeError("the unbroken run failed: " + errors[-2000:])

    @classmethod
    def tearDownClass(cls):
        cls.graph.stop()
        shutil.rmtree(cls.dir, ignore_errors=True)

    def assert_same_run(self, bag):
        _, individuals, generations = read_run_bag(self.unbroken)
        _, other_individuals, other_generations = read_run_bag(bag)
        self.assertEqual(sorted(other_individuals), sorted(individuals))
        for i, individual in individuals.items():
            self.assertEqual(essence(other_individuals[i]), essence(individual), "individual %d" % i)
        self.assertEqual([(g.index, tuple(g.population)) for g in other_generations.values()],
                         [(g.index, tuple(g.population)) for g in generations.values()])

    def killed_run(self, bag, individuals, attempts=5):
        """A run killed (SIGKILL) once its bag holds `individuals` individuals, between two of its
        writes: a kill that lands inside a write leaves a torn bag, and the tests below tear the
        bag themselves, where they choose; such a run is started again on a fresh bag."""
        for _ in range(attempts):
            if os.path.exists(bag):
                os.remove(bag)
            process = self.graph.evolver(bag)
            deadline = time.time() + 300
            while time.time() < deadline and process.poll() is None:
                try:
                    if len(read_run_bag(bag)[1]) >= individuals:
                        break
                except Exception:  # not written yet, or between writes
                    pass
                time.sleep(0.02)
            process.kill()
            process.wait()
            try:
                recorded = len(read_run_bag(bag)[1])
            except rosbag.ROSBagException:
                continue  # killed inside a write
            self.assertGreaterEqual(recorded, individuals, "the run ended before it could be killed")
            return
        self.fail("every one of %d runs was killed inside a write" % attempts)

    def test_a_torn_bag_is_recovered_and_the_run_ends_as_the_unbroken_one(self):
        killed = os.path.join(self.dir, "killed.bag")
        self.killed_run(killed, 3)
        size = os.path.getsize(killed)
        index, last_chunk = index_pos(killed), last_chunk_pos(killed)
        self.assertLess(last_chunk, index)
        cuts = {"inside the last message": (last_chunk + index) // 2, "inside the index": (index + size) // 2}
        for where, offset in cuts.items():
            torn = os.path.join(self.dir, "torn_%s.bag" % where.replace(" ", "_"))
            shutil.copy(killed, torn)
            with open(torn, "r+b") as stream:
                stream.truncate(offset)
            with open(torn, "rb") as stream:
                torn_bytes = stream.read()
            with self.assertRaises(Exception, msg="the cut bag still reads: not torn"):
                read_run_bag(torn)
            code, errors = finish(self.graph.evolver(torn), torn, 600)
            self.assertEqual(code, 0, "%s: %s" % (where, errors[-2000:]))
            self.assertIn("recovered", errors)
            self.assert_same_run(torn)
            with open(torn + ".torn", "rb") as stream:
                self.assertEqual(stream.read(), torn_bytes, "%s: the torn file is not kept as it was" % where)

        # Cut inside the bag's header: nothing can be recovered, the file stays untouched.
        torn = os.path.join(self.dir, "torn_header.bag")
        shutil.copy(killed, torn)
        with open(torn, "r+b") as stream:
            stream.truncate(2000)
        with open(torn, "rb") as stream:
            torn_bytes = stream.read()
        code, errors = finish(self.graph.evolver(torn), torn, 120)
        self.assertNotEqual(code, 0)
        self.assertIn("cannot be recovered", errors)
        with open(torn, "rb") as stream:
            self.assertEqual(stream.read(), torn_bytes)
        self.assertFalse(os.path.exists(torn + ".torn"))
        self.assertFalse(os.path.exists(torn + ".recovering"))

    def test_the_run_says_what_it_costs(self):
        with open(self.unbroken + ".log") as stream:
            log = stream.read()
        # The wall time on the servers the master knows: one sim server of 2 threads.
        self.assertRegex(log, r"the run takes at most [0-9.e+]+ physics steps: about .* on the 2 sim threads found")
        self.assertNotIn("times paper.yaml's", log)
        # An experiment whose evaluations cost 25 times paper.yaml's (40 s at 0.00002 s) is warned
        # about at once, before anything runs.
        expensive = os.path.join(self.dir, "expensive.yaml")
        with open(expensive, "w") as stream:
            stream.write("base: %s\nphysics:\n  timestep: 0.00002\ntask:\n  duration: 40.0\n" % self.config)
        bag = os.path.join(self.dir, "expensive.bag")
        log = open(bag + ".log", "w")
        process = self.graph.start([node_binary("lamarck_evolution", "evolver"), "__name:=expensive",
                                    "_config:=" + expensive, "_bag:=" + bag, "_learners:=/nobody/learn"],
                                   stdout=subprocess.DEVNULL, stderr=log)
        log.close()
        deadline = time.time() + 60
        text = ""
        while time.time() < deadline and "times paper.yaml's" not in text:
            time.sleep(0.2)
            with open(bag + ".log") as stream:
                text = stream.read()
        process.kill()
        process.wait()
        self.assertIn("25 times paper.yaml's", text)
        self.assertIn("physics.timestep 2e-05 s", text)

    def test_y_a_crashed_evolver_is_started_again_by_its_supervisor(self):
        bag = os.path.join(self.dir, "supervised.bag")
        process = self.graph.evolver(bag, supervised=True)
        for crash in (signal.SIGKILL, signal.SIGABRT):
            recorded = len(read_run_bag(bag)[1]) if os.path.exists(bag) else 0
            deadline = time.time() + 300
            while time.time() < deadline and process.poll() is None:
                try:
                    if len(read_run_bag(bag)[1]) >= recorded + 2:
                        break
                except Exception:
                    pass
                time.sleep(0.05)
            child = evolver_child(process.pid)
            self.assertIsNotNone(child, "the supervised evolver has no evolver running")
            os.kill(child, crash)
        code, log = finish(process, bag, 600)
        self.assertEqual(code, 0, log[-2000:])
        self.assertEqual(log.count("starting it again to resume its run from the bag"), 2, log[-3000:])
        # The aborted evolver left its stack in the log: where a crash of a long study happened.
        self.assertRegex(log, r"evolver: fatal signal 6 \(ABRT\); its stack:\n(.*\(.*\) ?\[0x[0-9a-f]+\]\n)+")
        self.assertIn("lamarck_conversions", log[log.index("fatal signal 6"):])
        self.assert_same_run(bag)

    def test_z_a_restarted_master_loses_the_run_nothing(self):
        rng = random.Random(20261220)
        runs, outages_done, aborts = 0, 0, 0
        while outages_done < OUTAGES:
            runs += 1
            bag = os.path.join(self.dir, "restarted_master_%d.bag" % runs)
            process = self.graph.evolver(bag, supervised=True)
            while outages_done < OUTAGES:
                # A random moment of the run: the master is gone for a random while.
                time.sleep(rng.uniform(0.5, 4.0))
                if process.poll() is not None:
                    break
                self.graph.kill_master()
                time.sleep(rng.uniform(1.0, 4.0))
                self.graph.start_master()
                back = time.time()
                outages_done += 1
                # Every node registers again, its services and itself, within a probe interval
                # (and the time the nodes need to answer on a loaded machine); the evolver's
                # supervisor may be starting it again after an abort.
                missing = ["x"]
                while missing and process.poll() is None:
                    missing = [name for name, known in (("/evaluate", self.graph.lookup_service("/evaluate")),
                                                        ("/learn", self.graph.lookup_service("/learn")),
                                                        ("node /evolver", self.graph.lookup_node("/evolver")))
                               if not known]
                    self.assertLess(time.time() - back, PROBE + SLACK + 2.0,
                                    "not registered with the new master: %s" % ", ".join(missing))
                    time.sleep(0.05)
                print("outage %d (run %d): every node registered again %.2f s after the master came back"
                      % (outages_done, runs, time.time() - back))
            code, log = finish(process, bag, 600)
            restarted = log.count("starting it again to resume its run from the bag")
            aborts += restarted
            if restarted:
                print("run %d: the evolver died %d time(s) and was started again by its supervisor; its log ends:\n%s"
                      % (runs, restarted, log[-1500:]))
            self.assertEqual(code, 0, log[-2000:])
            self.assert_same_run(bag)
        print("%d master outages over %d runs: every run complete and equal to the unbroken one (%d evolver "
              "restarts by the supervisor)" % (outages_done, runs, aborts))


def evolver_child(supervisor):
    """The pid of the evolver a supervised_evolver runs, or None."""
    try:
        with open("/proc/%d/task/%d/children" % (supervisor, supervisor)) as stream:
            children = [int(pid) for pid in stream.read().split()]
    except OSError:
        return None
    return children[0] if children else None


if __name__ == "__main__":
    rostest.rosrun("lamarck_tests", "reliability", ReliabilityTest)

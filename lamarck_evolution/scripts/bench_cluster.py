#!/usr/bin/env python3
"""Benchmark: evaluations per second of a whole tiny run through the real nodes, with 1 and 2
sim server processes of 1 and 2 threads each, against the ideal.

    bench_cluster.py [--config CONFIG] [--seed S]

Each case runs its own master, sim servers, one learner and the evolver on this machine. The
ideal is the cores the case can use (servers x threads, at most the machine's cores) divided by
the cost of one evaluation, measured in the same run: the sim servers' CPU seconds over the
evaluations they made (so the ratio is how busy the run kept the cores it was given; what
learning, messages and the evolver cost outside the sim servers shows as the missing part).
Prints one table; the goal is a ratio of at least 0.9.
"""
import argparse
import os
import socket
import subprocess
import sys
import tempfile
import time

import rosbag

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASES = [(1, 1), (1, 2), (2, 1), (2, 2)]
TICKS = os.sysconf("SC_CLK_TCK")


def binary(package, name):
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(prefix, "lib", package, name)
        if os.access(path, os.X_OK):
            return path
    sys.exit("bench_cluster.py: no %s/%s: build and source the workspace first" % (package, name))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cpu_seconds(pid):
    """User and system CPU seconds of a live process."""
    with open("/proc/%d/stat" % pid) as stream:
        fields = stream.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICKS


def evaluations(bag_path):
    total = 0
    with rosbag.Bag(bag_path) as bag:
        for _, msg, _ in bag.read_messages(topics=["/lamarck/individuals"]):
            # RevDE's evaluations, and the one that records a learned brain's motion.
            total += msg.evaluations + (1 if msg.was_learned else 0)
    return total


def run_case(servers, threads, config, seed, workdir):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
    log = open(os.path.join(workdir, "case_%d_%d.log" % (servers, threads)), "w")
    master = subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=log, stderr=log)
    nodes = []
    try:
        time.sleep(3.0)
        for k in range(servers):
            nodes.append(subprocess.Popen([binary("lamarck_sim", "sim_server"), "__name:=sim_server",
                                           "__ns:=/s%d" % k, "_threads:=%d" % threads], env=env, stdout=log,
                                          stderr=log))
        names = ",".join("/s%d/evaluate" % k for k in range(servers))
        nodes.append(subprocess.Popen([binary("lamarck_learning", "learner"), "_sim_servers:=" + names],
                                      env=env, stdout=log, stderr=log))
        time.sleep(2.0)
        bag = os.path.join(workdir, "case_%d_%d.bag" % (servers, threads))
        began = time.monotonic()
        evolver = subprocess.run([binary("lamarck_evolution", "evolver"), "_config:=" + config, "_seed:=%d" % seed,
                                  "_mode:=lamarckian", "_bag:=" + bag, "_learners:=learn"], env=env, stdout=log,
                                 stderr=log)
        wall = time.monotonic() - began
        if evolver.returncode != 0:
            sys.exit("bench_cluster.py: the run of case %d x %d failed; see %s" % (servers, threads, log.name))
        cpu = sum(cpu_seconds(node.pid) for node in nodes[:servers])
        return evaluations(bag), wall, cpu
    finally:
        for process in nodes + [master]:
            process.terminate()
        for process in nodes + [master]:
            process.wait()
        log.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", default=os.path.join(ROOT, "config", "bench_cluster.yaml"))
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    cores = os.cpu_count() or 1
    print("tiny run of %s, seed %d, on %d cores" % (os.path.relpath(args.config), args.seed, cores))
    print()
    print("| sim servers | threads each | evaluations | wall s | evaluations/s | cost of one evaluation (s) "
          "| ideal evaluations/s | ratio |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory(prefix="bench_cluster_") as workdir:
        for servers, threads in CASES:
            count, wall, cpu = run_case(servers, threads, args.config, args.seed, workdir)
            rate = count / wall
            cost = cpu / count
            used = min(cores, servers * threads)
            ideal = used / cost
            print("| %d | %d | %d | %.1f | %.2f | %.4f | %.2f | %.2f |"
                  % (servers, threads, count, wall, rate, cost, ideal, rate / ideal))
            sys.stdout.flush()


if __name__ == "__main__":
    main()

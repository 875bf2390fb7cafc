#!/usr/bin/env python3
"""A study under injected faults: `make fault-study` (not part of `make test`: several minutes).

Runs a tiny study (config/test_evolution.yaml, both systems, seeds 1-3) once undisturbed and
once while a bounded loop injects a fault at random moments, about every FAULT_PERIOD seconds:
a sim server, a learner or the evolver killed with SIGKILL (the evolver also while its bag
grows, so inside a write at times), or the master frozen for a few seconds. Nodes come back by
themselves (the launch files respawn the sim server and the learner, supervised_evolver starts
the evolver again, and a frozen master answers again). The faulted study must finish with no
command typed and its run summaries must equal the undisturbed study's, value for value, timings
aside (summaries.comparable). Prints the faults injected and what came of them; exits 1 when a
summary differs or the faulted study fails.

    source devel/setup.bash && /usr/bin/python3 test/scripts/fault_study.py [--seeds 1-3] [--seed 7]
"""
import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from lamarck_report import summaries

REPO = Path(__file__).resolve().parents[2]
STUDY = REPO / "scripts" / "run_study.sh"
CONFIG = REPO / "config" / "test_evolution.yaml"
SYSTEMS = "lamarckian,darwinian"
FAULT_PERIOD = (4.0, 12.0)   # s between two faults, drawn uniformly
MASTER_FREEZE = (1.0, 4.0)   # s a frozen master stays frozen
MAX_FAULTS = 40              # the loop's bound


def study(out, seeds):
    environment = dict(os.environ, LAMARCK_PROGRESS_DISPLAY="0", LAMARCK_STUDY_PROGRESS_INTERVAL="30")
    return subprocess.Popen(["bash", str(STUDY), str(CONFIG), str(out), "--seeds", seeds, "--systems", SYSTEMS,
                             "--no-pictures"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env=environment)


def descendants(root):
    """(pid, command line) of every process below `root`: only the faulted study's own."""
    table = subprocess.run(["ps", "-e", "-o", "pid=,ppid=,args="], capture_output=True, text=True).stdout
    children, commands = {}, {}
    for line in table.splitlines():
        parts = line.split(None, 2)
        if len(parts) < 3:
            continue
        pid, ppid = int(parts[0]), int(parts[1])
        children.setdefault(ppid, []).append(pid)
        commands[pid] = parts[2]
    found, todo = [], [root]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append((child, commands[child]))
            todo.append(child)
    return found


TARGETS = {
    # what it is: (the pattern of its command line, the signal)
    "sim server killed": ("lamarck_sim/sim_server", signal.SIGKILL),
    "learner killed": ("lamarck_learning/learner", signal.SIGKILL),
    "evolver killed": ("lamarck_evolution/evolver ", signal.SIGKILL),
    "master frozen": ("rosmaster --core", signal.SIGSTOP),
}


def inject(rng, study_pid, log):
    """One fault at a random target of the study's running run; its name, or None when nothing
    runs."""
    name = rng.choice(sorted(TARGETS))
    pattern, sig = TARGETS[name]
    running = [pid for pid, command in descendants(study_pid) if pattern in command]
    if not running:
        return None
    pid = rng.choice(running)
    try:
        os.kill(pid, sig)
        if sig == signal.SIGSTOP:
            time.sleep(rng.uniform(*MASTER_FREEZE))
            os.kill(pid, signal.SIGCONT)
    except ProcessLookupError:
        return None
    log.append((time.strftime("%H:%M:%S"), name, pid))
    return name


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seeds", default="1-3")
    parser.add_argument("--seed", type=int, default=7, help="of the fault loop's random draws")
    parser.add_argument("--keep", action="store_true", help="keep the studies' directories")
    args = parser.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="lamarck_fault_study_"))
    try:
        unbroken = study(tmp / "unbroken", args.seeds)
        out, _ = unbroken.communicate(timeout=3600)
        if unbroken.returncode != 0:
            print(out[-3000:])
            print("fault_study: the undisturbed study failed", file=sys.stderr)
            return 1
        rng = random.Random(args.seed)
        faulted = study(tmp / "faulted", args.seeds)
        log = []
        while faulted.poll() is None and len(log) < MAX_FAULTS:
            time.sleep(rng.uniform(*FAULT_PERIOD))
            if faulted.poll() is None:
                inject(rng, faulted.pid, log)
        out, _ = faulted.communicate(timeout=3600)
        for when, name, pid in log:
            print(f"{when} {name} (pid {pid})")
        counts = {}
        for _, name, _ in log:
            counts[name] = counts.get(name, 0) + 1
        print("faults injected: " + (", ".join(f"{n} {k}" for k, n in sorted(counts.items())) or "none"))
        if faulted.returncode != 0:
            print(out[-3000:])
            print(f"fault_study: the faulted study failed (exit {faulted.returncode})", file=sys.stderr)
            return 1
        differ = []
        for path in sorted((tmp / "unbroken").glob("*.json")):
            other = tmp / "faulted" / path.name
            if not other.exists() or (summaries.comparable(summaries.read_summary(other))
                                      != summaries.comparable(summaries.read_summary(path))):
                differ.append(path.name)
        restarts = sum(log_file.read_text(errors="replace").count("starting it again to resume")
                       for log_file in (tmp / "faulted" / "logs").glob("*.log"))
        total = len(list((tmp / "unbroken").glob("*.json")))
        if differ:
            print("fault_study: summaries that differ from the undisturbed study's: " + ", ".join(differ),
                  file=sys.stderr)
            return 1
        print(f"{len(log)} faults survived: the faulted study's {total} run summaries equal the undisturbed "
              f"study's, value for value, timings aside ({restarts} evolver restarts by supervised_evolver in "
              "the runs' logs)")
        return 0
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

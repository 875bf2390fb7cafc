#!/usr/bin/env python3
"""The commands README.md and docs/*.md tell a user to type run as written (test/doc_commands.py
finds them and says what is done with each kind):
- every `rosrun PACKAGE EXECUTABLE` names an executable installed here, without rosrun's "package
  not found" (`rosrun tf tf_echo` on Debian, whose tf package is not a ROS package it finds);
- in a directory of the repository's files with the bags `make run` writes (results/quick/, made
  here by the experiment launch files from config/test_doc_commands.yaml), every quick command and
  Python example ends with exit 0, and every run, viewer and study starts and works until stopped;
- every option of a usage line is one its command knows.
"""
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_commands  # noqa: E402
from own_master import start_master  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "scripts"))
from lamarck_test_helpers import start_xvfb  # noqa: E402

ROOT = doc_commands.ROOT
FIXTURE_CONFIG = "config/test_doc_commands.yaml"
QUICK_TIMEOUT = 600  # seconds: report.py --video of the fixture's bags is the longest
# A run, viewer or study: working after this long without an error, or its marker printed first.
LONG_WAIT = 15.0
STUDY_WAIT = 180.0
MARKERS = (
    (re.compile(r"^roslaunch .*(lamarckian|darwinian)\.launch"), re.compile(r"evolver: \w+ run, seed \d+")),
    (re.compile(r"^scripts/run_study\.sh"), re.compile(r"started \w+ seed \d+")),
    (re.compile(r"replay\.launch"), re.compile(r"replay: ")),
    (re.compile(r"^rostopic echo .*progress"), re.compile(r"generation: ")),
    (re.compile(r"progress_display"), re.compile(r"generation \d+ of \d+")),
    (re.compile(r"^roscore"), re.compile(r"started core service")),
)
FAILURE = re.compile(r"\[ERROR\]|\[FATAL\]|Traceback|REQUIRED process|has died|Invalid <arg>|unused args|"
                     r"cannot|not found|No such file")
TOPIC_READERS = re.compile(r"^rostopic echo|progress_display")


def tail(text, n=2500):
    return text if len(text) <= n else "..." + text[-n:]


class Session:
    """A command started in the work directory, its output gathered as it comes."""

    def __init__(self, command, cwd, env):
        self.output = ""
        self.process = subprocess.Popen(["bash", "-c", command], cwd=cwd, env=env, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, text=True,
                                        errors="replace", start_new_session=True, preexec_fn=interruptible)
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.process.stdout:
            self.output += line

    def wait_for(self, marker, seconds):
        """True when `marker` was printed, when the command ended by itself with exit 0 (a study whose
        runs are all done, a run whose bag is complete), or when it still works after `seconds`
        and has no marker to print."""
        deadline = time.time() + seconds
        while time.time() < deadline:
            if marker is not None and marker.search(self.output):
                return True
            if self.process.poll() is not None:
                self.reader.join(5)
                return self.process.returncode == 0
            time.sleep(0.2)
        return marker is None or bool(marker.search(self.output))

    def stop(self):
        """Ctrl-C to the command's processes (also those it left in the background, as `roscore &`),
        as a user stops them; what is left after 60 s is killed."""
        for sig, grace in ((signal.SIGINT, 60), (signal.SIGKILL, 10)):
            try:
                os.killpg(self.process.pid, sig)
            except ProcessLookupError:
                break
            deadline = time.time() + grace
            while time.time() < deadline:
                self.process.poll()
                try:
                    os.killpg(self.process.pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.1)
        self.process.wait(10)
        self.reader.join(5)


def interruptible():
    """Ctrl-C reaches the command as in a user's terminal, also where the test runner ignores
    SIGINT (nosetests' worker processes do, and their children inherit it)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def marker_of(text):
    return next((marker for pattern, marker in MARKERS if pattern.search(text)), None)


def settings(commands, name):
    """The `source devel/setup.bash` and `bag=` lines a page's commands run after (the README's
    bag= stands for the pages that use $bag without saying it again)."""
    lines = ["set -e", "source devel/setup.bash"]
    bags = [c["text"] for c in commands if c["kind"] == "setting" and c["text"].startswith("bag=")]
    own = [c["text"] for c in commands if c["kind"] == "setting" and c["file"] == name and c["text"].startswith("bag=")]
    lines += own or bags[:1]
    return "\n".join(lines) + "\n"


class DocCommandsTest(unittest.TestCase):
    def test_every_rosrun_of_the_docs_finds_its_executable(self):
        commands = set()
        for path in [os.path.join(ROOT, "README.md")] + glob.glob(os.path.join(ROOT, "docs", "*.md")):
            with open(path) as stream:
                commands.update(re.findall(r"rosrun ([a-z0-9_]+) ([A-Za-z0-9_.]+)", stream.read()))
        self.assertIn(("lamarck_evolution", "export_robot"), commands)
        missing = []
        for package, executable in sorted(commands):
            # --prefix true: rosrun finds the executable and runs `true` instead of it.
            found = subprocess.run(["rosrun", "--prefix", "true", package, executable], capture_output=True,
                                   text=True, timeout=60)
            # Debian's rosrun may still run an executable of that name on PATH after "package ...
            # not found": that error is what the user sees, so it counts as missing too.
            if found.returncode != 0 or "not found" in found.stderr or "Couldn't find" in found.stderr:
                missing.append("rosrun %s %s: %s" % (package, executable, found.stderr.strip()))
        self.assertEqual(missing, [])


class DocCommandsRunTest(unittest.TestCase):
    maxDiff = None  # a failure lists every command that failed

    @classmethod
    def setUpClass(cls):
        cls.commands = doc_commands.commands()
        cls.work = tempfile.mkdtemp(prefix="lamarck_doc_commands_")
        # The repository as a user's checkout: its files (docs/ copied, as commands write into it),
        # and results/ of its own.
        for name in os.listdir(ROOT):
            if name in ("results", ".git", "docs"):
                continue
            os.symlink(os.path.join(ROOT, name), os.path.join(cls.work, name))
        shutil.copytree(os.path.join(ROOT, "docs"), os.path.join(cls.work, "docs"))
        os.makedirs(os.path.join(cls.work, "results", "quick"))
        cls.port, cls.env, cls.master = start_master()
        cls.display, cls.xvfb = start_xvfb()
        cls.env["DISPLAY"] = cls.display
        cls.env["PYTHONUNBUFFERED"] = "1"
        cls.env["ROSCONSOLE_STDOUT_LINE_BUFFERED"] = "1"
        cls.env["PATH"] = "/usr/bin:/bin:" + cls.env.get("PATH", "")
        # The bags `make run` writes, by the experiment launch files; the progress readers of the
        # docs read the first run's topics while it runs.
        cls.topic_readers = {}
        for mode in ("lamarckian", "darwinian"):
            run = Session("source devel/setup.bash; roslaunch lamarck_evolution %s.launch config:=%s seed:=1 "
                          "bag:=$PWD/results/quick/%s_1.bag" % (mode, FIXTURE_CONFIG, mode), cls.work, cls.env)
            if mode == "lamarckian":
                readers = {}
                for c in cls.commands:
                    if c["kind"] == "long" and TOPIC_READERS.search(c["text"]):
                        script = settings(cls.commands, c["file"]) + c["text"]
                        readers[(c["file"], c["line"])] = (c, Session(script, cls.work, cls.env))
                for key, (command, reader) in readers.items():
                    works = reader.wait_for(marker_of(command["text"]), 120)
                    reader.stop()
                    cls.topic_readers[key] = (works, reader.output)
            run.process.wait(900)
            run.reader.join(5)
            if run.process.returncode != 0:
                raise AssertionError("the %s run behind the docs' commands failed:\n%s" % (mode, tail(run.output)))

    @classmethod
    def tearDownClass(cls):
        for process in (cls.master, cls.xvfb):
            process.terminate()
            process.wait(30)
        shutil.rmtree(cls.work, ignore_errors=True)

    def test_every_command_is_sorted(self):
        kinds = {c["kind"] for c in self.commands}
        self.assertLessEqual(kinds, {"quick", "long", "python", "synopsis", "machine", "setting"})
        self.assertGreater(sum(c["kind"] in ("quick", "long", "python") for c in self.commands), 25)
        # No exception stands for a command the docs no longer have.
        for pattern, why in doc_commands.MACHINE + doc_commands.NEEDS_MORE:
            self.assertTrue(any(pattern.search(c["text"]) for c in self.commands), "no command for: " + why)

    def test_the_commands_run_as_written(self):
        failed = []
        for command in self.commands:
            where = "%s:%d: %s" % (command["file"], command["line"], command["text"].splitlines()[0])
            script = settings(self.commands, command["file"])
            started = time.time()
            output = None
            if command["kind"] in ("quick", "python"):
                python = command["kind"] == "python"
                argv = [sys.executable, "-c", command["text"]] if python else ["bash", "-c", script + command["text"]]
                done = subprocess.run(argv, cwd=self.work, env=self.env, capture_output=True, text=True,
                                      timeout=QUICK_TIMEOUT)
                output = done.stdout + done.stderr
                # A Python example prints what it read: silence means it read nothing.
                if done.returncode != 0 or (python and not done.stdout.strip()):
                    failed.append("%s\n  exit %d: %s" % (where, done.returncode, tail(output)))
            elif command["kind"] == "long":
                key = (command["file"], command["line"])
                if key in self.topic_readers:
                    works, output = self.topic_readers[key]
                else:
                    env = self.env
                    if command["text"].startswith("roscore"):
                        env = dict(self.env, ROS_MASTER_URI="http://localhost:11311")
                    results = os.path.join(self.work, "results")
                    before = set(os.listdir(results))
                    session = Session(script + command["text"], self.work, env)
                    marker = marker_of(command["text"])
                    # A study first reads the state of each of its runs (a second or so each).
                    wait = STUDY_WAIT if command["text"].startswith("scripts/run_study.sh") else LONG_WAIT
                    works = session.wait_for(marker, wait)
                    session.stop()
                    output = session.output
                    # Each command as on a fresh checkout: a study stopped here is not resumed by the next.
                    for name in set(os.listdir(results)) - before:
                        shutil.rmtree(os.path.join(results, name), ignore_errors=True)
                if not works or FAILURE.search(output):
                    failed.append("%s\n  %s" % (where, tail(output)))
            # What a newcomer typing the docs' commands saw: the command, its kind, its last line.
            last = [line for line in (output or command["why"]).splitlines() if line.strip()][-1:] or [""]
            print("%-8s %5.1f s  %s\n         -> %s" % (command["kind"], time.time() - started, where, last[0][:160]))
        self.assertEqual(failed, [], "\n\n".join(failed))

    def test_every_option_of_a_usage_line_is_known(self):
        unknown = []
        for command in self.commands:
            if command["kind"] != "synopsis":
                continue
            text = command["text"]
            words = text.split()
            if words[0] == "roslaunch":
                known = subprocess.run(["roslaunch", "--ros-args", words[1], words[2]], env=self.env,
                                       capture_output=True, text=True, timeout=60).stdout
                names = [w.split(":=")[0] for w in words[3:] if ":=" in w]
                unknown += ["%s: %s" % (text, n) for n in names
                            if not re.search(r"^\s*%s \(" % re.escape(n), known, re.M)]
                continue
            program = words[:3] if words[0] == "rosrun" else words[:1]
            if not os.access(os.path.join(self.work, program[-1]), os.X_OK) and words[0] != "rosrun":
                unknown.append("%s: %s is not an executable of the repository" % (text, program[-1]))
                continue
            helped = subprocess.run(["bash", "-c", "source devel/setup.bash; " + " ".join(program) + " --help"],
                                    cwd=self.work, env=self.env, capture_output=True, text=True, timeout=120)
            options = set(re.findall(r"(?<![\w-])--[a-z][a-z-]*", text))
            unknown += ["%s: %s" % (text, o) for o in sorted(options)
                        if not re.search(r"(?<![\w-])%s(?![\w-])" % re.escape(o), helped.stdout + helped.stderr)]
        self.assertEqual(unknown, [])


if __name__ == "__main__":
    unittest.main()

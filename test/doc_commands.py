"""The commands README.md and docs/*.md tell a user to type, read from their indented code blocks
and sorted by what can be done with each (test/test_doc_commands.py runs them):

- quick: runs to its end, exit 0;
- long: a run, a viewer or a study: started as written, it must still be working, without an error,
  after a while (or print its marker), and is then stopped with Ctrl-C;
- python: a Python example, run as a script;
- synopsis: a usage line with placeholders (BAG, [--force], ...): every option it names must be one
  the command's --help (a launch file's --ros-args) knows;
- machine: installs or builds on the machine, changes its firewall or needs other machines: not run
  here, each block with the reason (and the test that covers it, where one does);
- setting: `source devel/setup.bash` and `bag=...`, the lines the other commands of a page run after.
"""
import glob
import os
import re

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

COMMAND_WORDS = ("rosrun", "roslaunch", "rostopic", "roscore", "scripts/", "test/fuzz/", "make", "catkin_make",
                 "source", "sudo", "rosdep", "git", "cmake", "mkdir", "cd", "nft", "bag=", "import rosbag")

# Blocks not run here: a line of the block -> why.
MACHINE = (
    (re.compile(r"^make (run|test)\b"),
     "the README's commands: `make test` is the run this test is part of; `make run` builds in this workspace"),
    (re.compile(r"^make deps\b"), "installs Debian packages, then builds this workspace: the start of `make test`"),
    (re.compile(r"^catkin_make .*install$"),
     "an install space: test/test_install_space.py builds one and runs from it"),
    (re.compile(r"^source /opt/ros/"), "a ROS distribution's workspace on another system (Noetic)"),
    (re.compile(r"^git clone "), "builds a dependency from its sources on another system"),
    (re.compile(r"^nft "), "the firewall of a cluster's machines (root)"),
)

# Lines that can only be checked as synopses although they hold no placeholder: line pattern -> why.
NEEDS_MORE = (
    (re.compile(r"cluster\.launch"), "its nodes run on the cluster's machines node01 to node04, over ssh"),
    (re.compile(r"report\.py results/changing/"), "reads the bags of the studies above it, days of runs"),
    (re.compile(r"evaluate twin\.yaml"), "evaluates what the line above it exports for an individual of the reader's"),
    (re.compile(r"run_summary compare results/again/"), "compares the run the line above it makes, minutes long"),
)

PLACEHOLDER = re.compile(r"\[|\.\.\.|(?<![\w$])[A-Z][A-Z_]*(\.[a-z]+)?(?![\w(])|\b[A-Z]\.yaml\b")
LONG = re.compile(r"^(roslaunch|roscore|rostopic echo|scripts/run_study\.sh|test/fuzz/)|play_replay|progress_display")


def blocks(path):
    """The indented code blocks of a Markdown file: lists of (line number, text) without the indent."""
    found, current = [], []
    previous_blank = True
    with open(path) as stream:
        for number, line in enumerate(stream, start=1):
            if line.startswith("    ") and (current or previous_blank):
                current.append((number, line[4:].rstrip("\n")))
            else:
                if current:
                    found.append(current)
                current = []
            previous_blank = not line.strip()
    if current:
        found.append(current)
    return found


def logical_lines(block):
    """A block's lines with backslash continuations joined and end-of-line comments dropped."""
    lines, pending, start = [], "", None
    for number, text in block:
        if start is None:
            start = number
        if text.rstrip().endswith("\\"):
            pending += text.rstrip()[:-1].strip() + " "
            continue
        lines.append((start, (pending + text.strip()).strip()))
        pending, start = "", None
    return [(n, re.sub(r"\s{2,}#.*$", "", t).strip()) for n, t in lines]


def is_command(text):
    return text.startswith(COMMAND_WORDS)


def classify(text):
    """(kind, why) of one command line outside a machine block."""
    if text.startswith("source devel/setup.bash") or text.startswith("bag="):
        return "setting", ""
    for pattern, why in NEEDS_MORE:
        if pattern.search(text):
            return "synopsis", why
    if PLACEHOLDER.search(text.replace("$USER", "").replace("$PWD", "").replace("$(rospack", "")):
        return "synopsis", "a usage line"
    if LONG.search(text):
        return "long", ""
    return "quick", ""


def commands():
    """Every command of README.md and docs/*.md: dicts of file, line, text, kind, why."""
    found = []
    for path in [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "*.md"))):
        name = os.path.relpath(path, ROOT)
        for block in blocks(path):
            lines = [(n, t) for n, t in logical_lines(block) if t]
            if not lines or not is_command(lines[0][1]):
                continue
            if lines[0][1].startswith("import rosbag"):
                found.append(dict(file=name, line=lines[0][0], text="\n".join(t for _, t in block), kind="python",
                                  why=""))
                continue
            machine = next((why for _, t in lines for pattern, why in MACHINE if pattern.search(t)), None)
            for number, text in lines:
                if machine is not None:
                    found.append(dict(file=name, line=number, text=text, kind="machine", why=machine))
                elif is_command(text):
                    kind, why = classify(text)
                    found.append(dict(file=name, line=number, text=text, kind=kind, why=why))
    return found

"""Helpers shared by the rostest nodes (and test/test_doc_commands.py): robot files and configs
as messages, an X server of a test's own."""
import math
import os
import subprocess
import time

import yaml
from geometry_msgs.msg import Point
from lamarck_msgs.msg import CpgWeights, Module, RobotBody, TaskSettings

TYPES = {"core": 0, "brick": 1, "hinge": 2}
SLOTS = {
    0: {"front": 0, "right": 1, "back": 2, "left": 3},
    1: {"front": 0, "left": 1, "right": 2},
    2: {"attachment": 0},
}


def load_robot(path):
    """Reads a robot file (README, "Robot files") into (name, RobotBody, CpgWeights)."""
    with open(path) as stream:
        data = yaml.safe_load(stream)
    body = RobotBody()
    for entry in data["body"]:
        module = Module()
        module.type = TYPES[entry["type"]]
        module.parent = entry.get("parent", -1)
        module.rotation = entry.get("rotation", 0) // 90
        slot = entry.get("slot", 0)
        if isinstance(slot, str):
            parent_type = body.modules[module.parent].type
            slot = SLOTS[parent_type][slot]
        module.slot = slot
        body.modules.append(module)
    return data.get("name", os.path.basename(path)), body, CpgWeights(weights=data.get("brain", []))


def load_task(config_path):
    """The task section of a config file (following its `base` files) as TaskSettings."""
    merged = merged_config(config_path).get("task", {})
    task = TaskSettings()
    task.duration = merged["duration"]
    task.control_rate = merged["control_rate"]
    task.sample_rate = merged["sample_rate"]
    task.targets = [Point(x=p[0], y=p[1], z=0.0) for p in merged["targets"]]
    task.target_tolerance = merged["target_tolerance"]
    task.path_penalty = merged["path_penalty"]
    task.steering_exponent = merged["steering_exponent"]
    task.steering = merged["steering"]
    task.control_timing = merged["control_timing"]
    task.kind = merged.get("kind", "point_navigation")
    task.heading = merged.get("heading", -math.pi / 2)
    task.lateral_penalty = merged.get("lateral_penalty", 1.0)
    return task


def merged_config(config_path):
    """A config file with its `base` files beneath it, section by section."""
    chain = []
    path = config_path
    while path:
        with open(path) as stream:
            data = yaml.safe_load(stream) or {}
        chain.append(data)
        base = data.get("base")
        path = os.path.join(os.path.dirname(path), base) if base else None
    merged = {}
    for data in reversed(chain):
        for key, value in data.items():
            if isinstance(value, dict):
                merged.setdefault(key, {}).update(value)
            elif key != "base":
                merged[key] = value
    return merged


SIMULATION_SECTIONS = ("robot", "physics", "environment", "cpg", "revde")


def load_settings(config_path, **overrides):
    """The simulation settings a request carries (Evaluate, Learn), as YAML text; overrides
    given as section={key: value} replace keys of a section."""
    merged = merged_config(config_path)
    settings = {section: dict(merged.get(section, {})) for section in SIMULATION_SECTIONS}
    for section, values in overrides.items():
        settings[section].update(values)
    return yaml.safe_dump(settings)


def read_run_bag(path):
    """(run info, individuals by id, generations by index) of a run's bag."""
    import rosbag  # only the tests that read bags need it

    info, individuals, generations = None, {}, {}
    with rosbag.Bag(path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/lamarck/run_info", "/lamarck/individuals",
                                                       "/lamarck/generations"]):
            if topic == "/lamarck/individuals":
                individuals.setdefault(msg.id, msg)
            elif topic == "/lamarck/generations":
                generations.setdefault(msg.index, msg)
            else:
                info = msg
    return info, individuals, dict(sorted(generations.items()))


def essence(individual):
    """What must be equal between two runs of one seed."""
    return (
        individual.generation,
        tuple(individual.parent_ids),
        tuple(individual.body_genome.link_innovations),
        tuple(individual.body_genome.link_weights),
        tuple((m.type, m.rotation, m.parent, m.slot) for m in individual.body.modules),
        tuple(individual.brain_genotype),
        tuple(individual.inherited.weights),
        tuple(individual.learned.weights),
        individual.fitness_before,
        individual.fitness_after,
        individual.evaluations,
    )


def node_binary(package, name):
    """A node's executable in the workspace (devel or install space), not its rosrun wrapper:
    signals sent to the process then reach the node itself."""
    for prefix in os.environ.get("CMAKE_PREFIX_PATH", "").split(":"):
        path = os.path.join(prefix, "lib", package, name)
        if os.access(path, os.X_OK):
            return path
    raise RuntimeError("no %s/%s in the workspace" % (package, name))


def start_xvfb(log=subprocess.DEVNULL):
    """An X server of the test's own (Xvfb on a free display number) for the viewers it opens:
    (display, process), once it listens. A number another test took at the same moment makes
    that Xvfb exit at once, and the next number is tried."""
    for number in range(70, 200):
        socket = "/tmp/.X11-unix/X%d" % number
        if os.path.exists("/tmp/.X%d-lock" % number) or os.path.exists(socket):
            continue
        display = ":%d" % number
        xvfb = subprocess.Popen(["Xvfb", display, "-screen", "0", "1280x800x24"], stdout=log,
                                stderr=subprocess.STDOUT)
        deadline = time.time() + 30
        while time.time() < deadline and xvfb.poll() is None and not os.path.exists(socket):
            time.sleep(0.1)
        if xvfb.poll() is None:
            return display, xvfb
    raise AssertionError("no free X display number for Xvfb")

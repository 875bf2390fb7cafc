#!/usr/bin/env python3
"""Writes the seed corpus of the fuzz targets (docs/fuzzing.md).

The message seeds are the robots of config/robots, serialized as lamarck_msgs/RobotBody and as
Evaluate requests (with each robot's brain and the task of config/paper.yaml), plus a few bodies
that are wrong in one way each. The text seeds are copies of the robot and configuration files.
Needs the catkin workspace's environment (source devel/setup.bash) for lamarck_msgs.
"""
import io
import math
import pathlib
import shutil
import sys

import yaml
from geometry_msgs.msg import Point
from lamarck_msgs.msg import CpgWeights, Module, RobotBody, TaskSettings
from lamarck_msgs.srv import EvaluateRequest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CORPUS = pathlib.Path(__file__).resolve().parent / "corpus"
TYPES = {"core": 0, "brick": 1, "hinge": 2}
SLOTS = {0: ["front", "right", "back", "left"], 1: ["front", "left", "right"], 2: ["attachment"]}


def modules_of(robot):
    """The module tuples (type, rotation, parent, slot) of a robot file's body."""
    body = robot["body"]
    out = []
    for m in body:
        parent = m.get("parent", -1)
        slot = m.get("slot", 0)
        if isinstance(slot, str):
            slot = SLOTS[TYPES[body[parent]["type"]]].index(slot)
        out.append((TYPES[m["type"]], m.get("rotation", 0) // 90, parent, slot))
    return out


def body_msg(modules):
    msg = RobotBody()
    for t, r, p, s in modules:
        msg.modules.append(Module(type=t, rotation=r, parent=p, slot=s, grid=[0, 0, 0]))
    return msg


def serialized(msg):
    buf = io.BytesIO()
    msg.serialize(buf)
    return buf.getvalue()


def write(target, name, data):
    folder = CORPUS / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


def main():
    task_cfg = yaml.safe_load((ROOT / "config" / "paper.yaml").read_text())["task"]
    task = TaskSettings(duration=task_cfg["duration"], control_rate=task_cfg["control_rate"],
                        sample_rate=task_cfg["sample_rate"],
                        targets=[Point(x=x, y=y, z=0.0) for x, y in task_cfg["targets"]],
                        target_tolerance=task_cfg["target_tolerance"], path_penalty=task_cfg["path_penalty"],
                        steering_exponent=task_cfg["steering_exponent"], steering=task_cfg["steering"],
                        control_timing=task_cfg["control_timing"], kind="point_navigation",
                        heading=-math.pi / 2, lateral_penalty=1.0)
    for path in sorted((ROOT / "config" / "robots").glob("*.yaml")):
        robot = yaml.safe_load(path.read_text())
        modules = modules_of(robot)
        write("robot_body_message", path.stem, serialized(body_msg(modules)))
        req = EvaluateRequest(body=body_msg(modules), brains=[CpgWeights(weights=robot["brain"])], task=task,
                              motion_rate=25.0)
        write("evaluate_request", path.stem, serialized(req))
        (CORPUS / "robot_file").mkdir(parents=True, exist_ok=True)
        shutil.copy(path, CORPUS / "robot_file" / path.name)
    # Bodies wrong in one way each: two cores, a cycle, a slot used twice, two modules in one cell.
    wrong = {
        "two_cores": [(0, 0, -1, 0), (0, 0, -1, 0)],
        "cycle": [(0, 0, -1, 0), (1, 0, 2, 0), (1, 0, 1, 0)],
        "slot_twice": [(0, 0, -1, 0), (1, 0, 0, 1), (2, 0, 0, 1)],
        "same_cell": [(0, 0, -1, 0), (1, 0, 0, 0), (1, 0, 1, 1), (1, 0, 2, 1), (1, 0, 3, 1)],
    }
    for name, modules in wrong.items():
        write("robot_body_message", name, serialized(body_msg(modules)))
    (CORPUS / "config").mkdir(parents=True, exist_ok=True)
    for path in sorted((ROOT / "config").glob("*.yaml")):
        shutil.copy(path, CORPUS / "config" / path.name)
    return 0


if __name__ == "__main__":
    sys.exit(main())

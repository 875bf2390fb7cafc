"""Robot files (the YAML that evaluate, learn, watch and render read) from recorded bodies."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import yaml

TYPE_NAMES = {0: "core", 1: "brick", 2: "hinge"}


def robot_document(name: str, body: Sequence[Sequence[int]], brain: Sequence[float]) -> dict:
    """A robot file's content: `body` as (type, rotation, parent, slot) per module, in the
    recorded order (rotation in quarter turns), and `brain` the CPG weights."""
    modules = []
    for kind, rotation, parent, slot in body:
        module = {"type": TYPE_NAMES.get(int(kind), str(kind))}
        if parent >= 0:
            module.update({"parent": int(parent), "slot": int(slot), "rotation": 90 * int(rotation)})
        modules.append(module)
    return {"name": name, "body": modules, "brain": [float(w) for w in brain]}


def write_robot_file(path: str | Path, name: str, body: Sequence[Sequence[int]], brain: Sequence[float]) -> None:
    with open(path, "w") as stream:
        yaml.safe_dump(robot_document(name, body, brain), stream, default_flow_style=None, sort_keys=False)

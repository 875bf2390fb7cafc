"""The recorded motions of chosen individuals (topic /lamarck/motions, RecordedMotion: the whole
state at recording.motion_rate, 25 Hz by default), read from a run's bag.

A bag holds one motion per individual; only those asked for are decoded (a RecordedMotion
begins with its uint32 id, so the others are skipped undecoded)."""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable

import numpy as np

TOPIC_MOTIONS = "/lamarck/motions"


@dataclass
class Motion:
    rate: float          # samples per simulated second
    times: np.ndarray    # (n,) simulated time of each sample (s)
    qpos: np.ndarray     # (n, width): free joint (x, y, z, qw, qx, qy, qz), then hinge angles

    @property
    def seconds(self) -> float:
        return float(self.times[-1] - self.times[0]) if len(self.times) else 0.0


def motion_from_message(msg) -> Motion | None:
    """A Motion message as arrays; None when it holds nothing (recording.motion_rate 0)."""
    width = int(msg.qpos_width)
    values = np.array(msg.qpos, dtype=float)
    times = np.array(msg.time, dtype=float)
    if msg.rate <= 0 or width <= 0 or values.size == 0 or values.size != width * times.size:
        return None
    return Motion(rate=float(msg.rate), times=times, qpos=values.reshape(-1, width))


def read_motions(bag_path: str | Path, ids: Iterable[int]) -> dict[int, Motion]:
    """The recorded motions of `ids` in a bag, by id; ids without one are left out."""
    import rosbag  # imported here so that the package loads without ROS on the path

    wanted = {int(i) for i in ids}
    found: dict[int, Motion] = {}
    if not wanted:
        return found
    with rosbag.Bag(str(bag_path), "r") as bag:
        for _, raw, _ in bag.read_messages(topics=[TOPIC_MOTIONS], raw=True):
            data, message_class = raw[1], raw[4]
            if len(data) < 4:
                continue
            (robot_id,) = struct.unpack_from("<I", data)
            if robot_id not in wanted or robot_id in found:
                continue
            msg = message_class()
            msg.deserialize(data)
            motion = motion_from_message(msg.motion)
            if motion is not None:
                found[robot_id] = motion
    return found

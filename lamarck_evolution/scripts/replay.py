#!/usr/bin/env python3
"""Replays an individual of a run's bag live in rviz: its body and learned brain are sent to a
running sim server's `watch` service, which simulates them again (simulation is deterministic,
so this is the evaluation that was recorded) and publishes tf frames and markers.

    replay.py BAG ID [--speed S] [--inherited] [--service watch]
"""
import argparse
import sys

import rosbag
import rospy
import yaml
from geometry_msgs.msg import Point
from lamarck_msgs.msg import TaskSettings
from lamarck_msgs.srv import Watch, WatchRequest


def task_from_config(config_yaml):
    task = yaml.safe_load(config_yaml)["task"]
    return TaskSettings(
        duration=task["duration"], control_rate=task["control_rate"], sample_rate=task["sample_rate"],
        targets=[Point(x=p[0], y=p[1], z=0.0) for p in task["targets"]],
        target_tolerance=task["target_tolerance"], path_penalty=task["path_penalty"],
        steering_exponent=task["steering_exponent"], steering=task["steering"],
        # Bags recorded before the key existed controlled from t = 0.
        control_timing=task.get("control_timing", "immediate"))


def find(bag_path, wanted):
    info, individual = None, None
    with rosbag.Bag(bag_path) as bag:
        for topic, msg, _ in bag.read_messages(topics=["/lamarck/run_info", "/lamarck/individuals"]):
            if topic == "/lamarck/run_info":
                info = msg
            elif msg.id == wanted and individual is None:
                individual = msg
    return info, individual


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bag")
    parser.add_argument("id", type=int)
    parser.add_argument("--speed", type=float, default=1.0, help="1 = real time, 0 = as fast as possible")
    parser.add_argument("--inherited", action="store_true", help="replay the brain as born, before learning")
    parser.add_argument("--service", default="watch")
    args = parser.parse_args(rospy.myargv()[1:])
    try:
        info, individual = find(args.bag, args.id)
    except (rosbag.ROSBagException, OSError) as error:
        sys.exit("replay: cannot read %s: %s" % (args.bag, error))
    if info is None or individual is None:
        sys.exit("replay: %s holds no run information or no individual %d" % (args.bag, args.id))
    rospy.init_node("replay", anonymous=True)
    rospy.wait_for_service(args.service, timeout=30.0)
    brain = individual.inherited if args.inherited else individual.learned
    response = rospy.ServiceProxy(args.service, Watch)(
        WatchRequest(body=individual.body, brain=brain, task=task_from_config(info.config_yaml), speed=args.speed))
    if not response.success:
        sys.exit("replay: " + response.message)
    recorded = individual.fitness_before if args.inherited else individual.fitness_after
    print("individual %d (generation %d): fitness %.6f (recorded %.6f)" %
          (individual.id, individual.generation, response.fitness, recorded))


if __name__ == "__main__":
    main()

"""rclpy (ROS 2 Jazzy on rmw_fastrtps_cpp) playing the decision node with the rc_msgs types
that ROS 2's own rosidl toolchain generated from msgs/rc_msgs (tests/interop/build_ros_msgs.sh).

Usage: rclpy_peer.py TABLE_JSON REPORT_JSON EPISODES ; ROS_DOMAIN_ID selects the domain.

Answers every decision request on /world/state with the decision table in TABLE_JSON (state
index 2*class+carrying -> [action, iota R, S, W, T]) on /animat/decision, and echoes every
rc_msgs topic of the suite meanwhile (counting what it decoded). Stops after EPISODES
results (120 s at most) and writes REPORT_JSON.
"""

import json
import sys
import time

import rclpy
from rclpy_common import write_report
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rc_msgs.msg import ActivityLandscape, AnimatState, Decision, EpisodeResult, EpisodeSpec, NextCell, ObjectGrid

TOPICS = [
    ("/episode/spec", EpisodeSpec),
    ("/world/objects", ObjectGrid),
    ("/world/move", AnimatState),
    ("/animat/decision", Decision),
    ("/planner/landscape", ActivityLandscape),
    ("/planner/next_cell", NextCell),
]


def main():
    table_path, report_path, episodes = sys.argv[1], sys.argv[2], int(sys.argv[3])
    table = json.load(open(table_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_decision")
    qos = QoSProfile(depth=64, reliability=ReliabilityPolicy.RELIABLE)
    report = {"received": {}, "results": [], "decisions_sent": 0, "landscape_cells": []}
    answered = set()
    decisions = node.create_publisher(Decision, "/animat/decision", qos)

    def count(name):
        report["received"][name] = report["received"].get(name, 0) + 1

    def on_state(s):
        count("/world/state")
        if s.phase == AnimatState.PHASE_MOVE or (s.episode_id, s.seq) in answered:
            return
        answered.add((s.episode_id, s.seq))
        action, r, st, w, t = table[2 * s.underfoot + int(s.carrying)]
        decisions.publish(
            Decision(
                header=s.header,
                episode_id=s.episode_id,
                step=s.step,
                seq=s.seq,
                action=action,
                iota_resource=r,
                iota_stone=st,
                iota_water=w,
                iota_trap=t,
            )
        )
        report["decisions_sent"] += 1

    def on_result(r):
        count("/episode/result")
        report["results"].append(
            {
                "episode_id": r.episode_id,
                "outcome": r.outcome,
                "steps": r.steps,
                "bridges": r.bridges,
                "path": [[x, y] for x, y in zip(r.path_x, r.path_y)],
                "events": [[e.kind, e.step, e.x, e.y] for e in r.events],
            }
        )

    def on_landscape(m):
        count("/planner/landscape")
        report["landscape_cells"].append(m.width * m.height == len(m.activity))

    node.create_subscription(AnimatState, "/world/state", on_state, qos)
    node.create_subscription(EpisodeResult, "/episode/result", on_result, qos)
    for name, ty in TOPICS:
        if name == "/planner/landscape":
            node.create_subscription(ty, name, on_landscape, qos)
        else:
            node.create_subscription(ty, name, lambda m, name=name: count(name), qos)
    deadline = time.monotonic() + 120
    while len(report["results"]) < episodes and time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.05)
    write_report(report_path, report)
    node.destroy_node()
    rclpy.shutdown()
    if len(report["results"]) < episodes:
        sys.exit(f"only {len(report['results'])} of {episodes} results within 120 s")


if __name__ == "__main__":
    main()

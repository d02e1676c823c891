"""rclpy (ROS 2 Jazzy on rmw_fastrtps_cpp) as a robot's TF and nav2's BT navigator: it
publishes map -> odom on /tf_static and odom -> base_link on /tf at 20 Hz (tf2_msgs
built by tests/interop/build_ros_msgs.sh), serves a map, and asks ComputePathToPose for
paths with use_start false, as the navigator does: the path must start where TF puts the
robot. Then it stops the robot's transforms and asks again: the answer must be refused as
stale.

Usage: rclpy_tf_client.py NAMESPACE REQUEST_JSON REPORT_JSON ; ROS_DOMAIN_ID selects the
domain. REQUEST_JSON: {"map": {"width", "height", "resolution", "data"}, "odom": [x, y,
yaw], "robot": [[x, y, yaw], ...] (base_link in odom, one per plan), "goal": [x, y],
"stale_after": seconds}. REPORT_JSON: per plan its error code, message and first pose,
then the same for the plan asked after the transforms stopped. Every wait is bounded.
"""

import json
import sys
import threading
import time

import rclpy
from rclpy.action import ActionClient
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy_common import compute_path, grid, pose, spin_until, transform, write_report
from nav_msgs.msg import OccupancyGrid
from nav2_msgs.action import ComputePathToPose
from tf2_msgs.msg import TFMessage

LIMIT = 30.0


def main():
    ns, request_path, report_path = sys.argv[1], sys.argv[2], sys.argv[3]
    request = json.load(open(request_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_tf_client")
    report = {"errors": [], "plans": []}
    errors = report["errors"]
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    maps = node.create_publisher(OccupancyGrid, f"{ns}/map", latched)
    # tf2_ros's broadcasters' QoS: /tf_static latched, /tf the last 100.
    static = node.create_publisher(TFMessage, "/tf_static", QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    moving = node.create_publisher(TFMessage, "/tf", QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE))
    maps.publish(grid(request["map"]))
    static.publish(TFMessage(transforms=[transform(node, "map", "odom", *request["odom"])]))
    robot = {"at": request["robot"][0], "on": True}

    # The robot's transform at 20 Hz from a thread of its own, as a localiser's.
    def broadcast():
        while rclpy.ok() and robot["on"]:
            moving.publish(TFMessage(transforms=[transform(node, "odom", "base_link", *robot["at"])]))
            time.sleep(0.05)

    thread = threading.Thread(target=broadcast, daemon=True)
    thread.start()
    if not spin_until(node, lambda: all(p.get_subscription_count() > 0 for p in (maps, static, moving)), LIMIT):
        errors.append("the planner never subscribed to map, /tf_static and /tf")
    for p in (maps, static):
        if not p.wait_for_all_acked(Duration(seconds=LIMIT)):
            errors.append(f"{p.topic_name} was not acknowledged within {LIMIT} s")
    action = ActionClient(node, ComputePathToPose, f"{ns}/compute_path_to_pose")
    if not action.wait_for_server(timeout_sec=LIMIT):
        errors.append("no ComputePathToPose server")

    def plan():
        goal = ComputePathToPose.Goal()
        goal.goal = pose(request["goal"])
        goal.use_start = False
        status, r = compute_path(node, action, goal, LIMIT)
        if r is None:
            errors.append(f"a ComputePathToPose goal: {status}")
            return None
        first = [r.path.poses[0].pose.position.x, r.path.poses[0].pose.position.y] if r.path.poses else None
        return {"error_code": r.error_code, "error_msg": r.error_msg, "first": first, "poses": len(r.path.poses)}

    for at in request["robot"]:
        robot["at"] = at
        # Two broadcasts of the new place before asking.
        spin_until(node, lambda: False, 0.15)
        report["plans"].append(plan())
    robot["on"] = False
    thread.join()
    spin_until(node, lambda: False, request["stale_after"])
    report["stale"] = plan()
    write_report(report_path, report)
    rclpy.shutdown()


if __name__ == "__main__":
    main()

"""rclpy (ROS 2 Jazzy on rmw_fastrtps_cpp) as nav2's BT navigator beyond one goal: it
serves a map and a static map -> odom transform, asks ComputePathThroughPoses (nav2_msgs
built by tests/interop/build_ros_msgs.sh) for a route through waypoints, twice, and
ComputePathToPose for a goal given in odom; then serves a large map, sends a goal, and
cancels it while the planner settles, timing the cancel's answer.

Usage: rclpy_nav2_waypoints.py NAMESPACE REQUEST_JSON REPORT_JSON ; ROS_DOMAIN_ID selects
the domain. REQUEST_JSON: {"map": {...}, "start": [x, y], "waypoints": [[x, y], ...],
"odom": [x, y, yaw], "odom_goal": [x, y], "large": {...}, "large_start": [x, y],
"large_goal": [x, y], "settling_wait": seconds}. REPORT_JSON: each route's code, message
and poses; the odom goal's; and the cancel's answer, its latency and the goal's end
status. Every wait is bounded.
"""

import json
import sys
import time

import rclpy
from action_msgs.msg import GoalStatus
from action_msgs.srv import CancelGoal
from rclpy.action import ActionClient
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy_common import compute_path, grid, pose, spin_until, transform, write_report
from nav_msgs.msg import OccupancyGrid
from nav2_msgs.action import ComputePathThroughPoses, ComputePathToPose
from tf2_msgs.msg import TFMessage

LIMIT = 60.0


def poses(path):
    return [[p.pose.position.x, p.pose.position.y] for p in path.poses]


def main():
    ns, request_path, report_path = sys.argv[1], sys.argv[2], sys.argv[3]
    request = json.load(open(request_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_nav2_waypoints")
    report = {"errors": [], "routes": []}
    errors = report["errors"]
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    maps = node.create_publisher(OccupancyGrid, f"{ns}/map", latched)
    static = node.create_publisher(TFMessage, "/tf_static", latched)
    route = ActionClient(node, ComputePathThroughPoses, f"{ns}/compute_path_through_poses")
    single = ActionClient(node, ComputePathToPose, f"{ns}/compute_path_to_pose")
    for a, name in ((route, "compute_path_through_poses"), (single, "compute_path_to_pose")):
        if not a.wait_for_server(timeout_sec=LIMIT):
            errors.append(f"no {name} server")
    if not spin_until(node, lambda: maps.get_subscription_count() > 0 and static.get_subscription_count() > 0, LIMIT):
        errors.append("the planner never subscribed to map and /tf_static")
    static.publish(TFMessage(transforms=[transform(node, "map", "odom", *request["odom"])]))
    maps.publish(grid(request["map"]))
    for p in (maps, static):
        if not p.wait_for_all_acked(Duration(seconds=LIMIT)):
            errors.append(f"{p.topic_name} was not acknowledged within {LIMIT} s")
    spin_until(node, lambda: False, 1.0)

    for _ in range(2):
        goal = ComputePathThroughPoses.Goal()
        goal.start, goal.use_start = pose(request["start"]), True
        goal.goals = [pose(w) for w in request["waypoints"]]
        status, r = compute_path(node, route, goal, LIMIT)
        if r is None:
            errors.append(f"a ComputePathThroughPoses goal: {status}")
        else:
            report["routes"].append({"error_code": r.error_code, "error_msg": r.error_msg, "path": poses(r.path)})
    empty = ComputePathThroughPoses.Goal()
    status, r = compute_path(node, route, empty, LIMIT)
    report["no_waypoints"] = None if r is None else {"error_code": r.error_code, "error_msg": r.error_msg}

    goal = ComputePathToPose.Goal()
    goal.start, goal.use_start = pose(request["start"]), True
    goal.goal = pose(request["odom_goal"], frame="odom")
    status, r = compute_path(node, single, goal, LIMIT)
    report["odom_goal"] = None if r is None else {"error_code": r.error_code, "error_msg": r.error_msg, "path": poses(r.path)}
    goal.goal = pose(request["odom_goal"], frame="nowhere")
    status, r = compute_path(node, single, goal, LIMIT)
    report["unknown_frame"] = None if r is None else {"error_code": r.error_code, "error_msg": r.error_msg}

    # Cancel while the large map's field settles.
    maps.publish(grid(request["large"]))
    if not maps.wait_for_all_acked(Duration(seconds=LIMIT)):
        errors.append(f"the large map was not acknowledged within {LIMIT} s")
    spin_until(node, lambda: False, 2.0)
    goal = ComputePathToPose.Goal()
    goal.start, goal.use_start = pose(request["large_start"]), True
    goal.goal = pose(request["large_goal"])
    sent = single.send_goal_async(goal)
    if not spin_until(node, sent.done, LIMIT) or not sent.result().accepted:
        errors.append("the large map's goal was not accepted")
    else:
        handle = sent.result()
        spin_until(node, lambda: False, request["settling_wait"])
        asked = time.monotonic()
        cancel = handle.cancel_goal_async()
        answered = spin_until(node, cancel.done, LIMIT)
        latency = time.monotonic() - asked
        result = handle.get_result_async()
        ended = spin_until(node, result.done, LIMIT)
        report["cancel"] = {
            "answered": answered,
            "latency_s": latency,
            "return_code": cancel.result().return_code if answered else None,
            "accepted": answered and cancel.result().return_code == CancelGoal.Response.ERROR_NONE,
            "status": result.result().status if ended else None,
            "canceled": ended and result.result().status == GoalStatus.STATUS_CANCELED,
        }
    write_report(report_path, report)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()

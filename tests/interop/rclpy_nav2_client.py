"""rclpy (ROS 2 Jazzy on rmw_fastrtps_cpp) as nav2's map server, navigator and RViz: it
serves maps, asks the planner for paths with rclpy's ActionClient on nav2's
ComputePathToPose (nav2_msgs built by tests/interop/build_ros_msgs.sh), and plans over the
topics (planner/start and goal_pose in, plan and planner/map_landscape out).

Usage: rclpy_nav2_client.py NAMESPACE REQUEST_JSON REPORT_JSON ; ROS_DOMAIN_ID selects the
domain. REQUEST_JSON: {"maps": [{"width", "height", "resolution", "origin": [x, y, qz, qw],
"data", "goals": [{"start": [x, y], "goal": [x, y], "planner_id"}], "topic_goal": [[x, y],
[x, y]] or null}], "map_topic": the map's topic under NAMESPACE (default "map")}. Each map is published (latched, as map_server does), then each goal
asked by the action and, if given, the topic goal. Every wait is bounded (60 s); REPORT_JSON
lists every path as [[x, y, z, qx, qy, qz, qw], ...] with its error code, and with each
topic goal's plan the landscape grid that came with it.
"""

import json
import sys

import rclpy
from rclpy_common import compute_path, grid, pose, spin_until, write_report
from rclpy.action import ActionClient
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Path
from nav2_msgs.action import ComputePathToPose

LIMIT = 60.0


def poses(path):
    return [
        [p.pose.position.x, p.pose.position.y, p.pose.position.z,
         p.pose.orientation.x, p.pose.orientation.y, p.pose.orientation.z, p.pose.orientation.w]
        for p in path.poses
    ]


def main():
    ns, request_path, report_path = sys.argv[1], sys.argv[2], sys.argv[3]
    request = json.load(open(request_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_nav2_client")
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    maps = node.create_publisher(OccupancyGrid, f"{ns}/{request.get('map_topic', 'map')}", latched)
    starts = node.create_publisher(PoseStamped, f"{ns}/planner/start", latched)
    goals = node.create_publisher(PoseStamped, f"{ns}/goal_pose", QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE))
    plans = []
    node.create_subscription(Path, f"{ns}/plan", lambda m: plans.append(m), latched)
    landscapes = []
    node.create_subscription(OccupancyGrid, f"{ns}/planner/map_landscape", lambda m: landscapes.append(m), latched)
    action = ActionClient(node, ComputePathToPose, f"{ns}/compute_path_to_pose")
    report = {"errors": [], "action": [], "topic": []}

    def fail(why):
        report["errors"].append(why)

    if not action.wait_for_server(timeout_sec=LIMIT):
        fail("no ComputePathToPose server")
    # A map or goal sent before the planner's readers matched would come late or not at
    # all (on another host discovery takes a while): wait for them.
    if not spin_until(node, lambda: maps.get_subscription_count() > 0 and goals.get_subscription_count() > 0, LIMIT):
        fail("the planner never subscribed to map and goal_pose")
    for m in request["maps"]:
        maps.publish(grid(m))
        # Delivered once the planner's reliable reader acknowledges it (a repair after a
        # lost first send can wait for a heartbeat); then give it the time to take it (it
        # says nothing when it has).
        if not maps.wait_for_all_acked(Duration(seconds=LIMIT)):
            fail(f"the {m['width']} x {m['height']} map was not acknowledged within {LIMIT} s")
        spin_until(node, lambda: False, 2.0 + m["width"] * m["height"] / 200000.0)
        for g in m["goals"]:
            goal = ComputePathToPose.Goal()
            goal.goal, goal.start = pose(g["goal"]), pose(g["start"])
            goal.planner_id, goal.use_start = g["planner_id"], True
            status, r = compute_path(node, action, goal, LIMIT)
            if r is None:
                fail(f"{status} within {LIMIT} s: {g}")
                continue
            report["action"].append({"error_code": r.error_code, "error_msg": r.error_msg, "path": poses(r.path),
                                     "frame": r.path.header.frame_id})
        if m.get("topic_goal"):
            start, goal = m["topic_goal"]
            before = len(plans)
            starts.publish(pose(start))
            spin_until(node, lambda: False, 0.5)
            goals.publish(pose(goal))
            # The landscape comes with the field: latched, from whichever request settled it.
            if not spin_until(node, lambda: len(plans) > before and landscapes, LIMIT):
                fail(f"no plan on the plan topic or no landscape on planner/map_landscape ({len(plans) - before} plans, {len(landscapes)} landscapes)")
            else:
                land = landscapes[-1]
                o = land.info.origin
                report["topic"].append({
                    "path": poses(plans[-1]),
                    "frame": plans[-1].header.frame_id,
                    "landscape": {
                        "frame": land.header.frame_id,
                        "width": land.info.width,
                        "height": land.info.height,
                        "resolution": land.info.resolution,
                        "origin": [o.position.x, o.position.y, o.orientation.z, o.orientation.w],
                        "data": list(land.data),
                    },
                })
    write_report(report_path, report)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()

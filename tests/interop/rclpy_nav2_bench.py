"""rclpy (ROS 2 Jazzy on rmw_fastrtps_cpp) driving the planner as a nav2 user would, timed:
it serves one map (latched, as map_server does), asks nav2's ComputePathToPose for paths,
and changes the map with nav2-style costmap updates (map_msgs/OccupancyGridUpdate on
map_updates), timing each request from sending the goal to holding the result.

Usage: rclpy_nav2_bench.py NAMESPACE REQUEST_JSON REPORT_JSON ; ROS_DOMAIN_ID selects the
domain. REQUEST_JSON: {"map": {"width", "height", "resolution", "data"}, "steps": [...]}
with steps {"plan": [[sx, sy], [gx, gy]], "label"} (poses in metres, the map's origin at
0) or {"block": [dx, dy], "size": n, "clear": [dx, dy] or null, "label"}: an n x n block of
obstacles put with its corner at the middle cell of the path planned last before the
first block (the anchor) shifted by (dx, dy) cells, and, if given, the block at "clear" taken away, in one update. Every wait
is bounded; REPORT_JSON lists each step with its seconds, and each plan's error code and
pose count.
"""

import json
import sys
import time

import rclpy
from rclpy_common import pose, spin_until, write_report
from rclpy.action import ActionClient
from rclpy.duration import Duration
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from nav2_msgs.action import ComputePathToPose

LIMIT = 300.0


def main():
    ns, request_path, report_path = sys.argv[1], sys.argv[2], sys.argv[3]
    request = json.load(open(request_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_nav2_bench")
    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    maps = node.create_publisher(OccupancyGrid, f"{ns}/map", latched)
    updates = node.create_publisher(OccupancyGridUpdate, f"{ns}/map_updates",
                                    QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
    action = ActionClient(node, ComputePathToPose, f"{ns}/compute_path_to_pose")
    report = {"errors": [], "steps": []}
    m = request["map"]
    width, height, resolution = m["width"], m["height"], m["resolution"]
    data = list(m["data"])

    def finish():
        write_report(report_path, report)
        node.destroy_node()
        rclpy.shutdown()

    if not action.wait_for_server(timeout_sec=60.0):
        report["errors"].append("no ComputePathToPose server")
        return finish()
    if not spin_until(node, lambda: maps.get_subscription_count() > 0 and updates.get_subscription_count() > 0, 60.0):
        report["errors"].append("the planner never subscribed to map and map_updates")
        return finish()
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.info.width, grid.info.height, grid.info.resolution = width, height, resolution
    grid.info.origin.orientation.w = 1.0
    grid.data = data
    maps.publish(grid)
    if not maps.wait_for_all_acked(Duration(seconds=60.0)):
        report["errors"].append("the map was not acknowledged within 60 s")
        return finish()
    # The planner says nothing when it has taken the map: give it the time to.
    spin_until(node, lambda: False, 3.0)
    middle, anchor = None, None
    for step in request["steps"]:
        if "plan" in step:
            start, goal = step["plan"]
            g = ComputePathToPose.Goal()
            g.goal, g.start, g.use_start = pose(goal), pose(start), True
            t = time.monotonic()
            sent = action.send_goal_async(g)
            if not spin_until(node, sent.done, LIMIT) or not sent.result().accepted:
                report["errors"].append(f"{step['label']}: goal not accepted")
                break
            result = sent.result().get_result_async()
            if not spin_until(node, result.done, LIMIT):
                report["errors"].append(f"{step['label']}: no result within {LIMIT} s")
                break
            seconds = time.monotonic() - t
            r = result.result().result
            poses = r.path.poses
            if poses:
                p = poses[len(poses) // 2].pose.position
                middle = (int(p.x / resolution), int(p.y / resolution))
            report["steps"].append({"label": step["label"], "seconds": seconds, "error_code": r.error_code,
                                    "poses": len(poses)})
        else:
            if anchor is None:
                anchor = middle
            if anchor is None:
                report["errors"].append(f"{step['label']}: no plan yet to put the block on")
                break
            n = step["size"]
            cells = {}
            if step.get("clear"):
                cx, cy = anchor[0] + step["clear"][0], anchor[1] + step["clear"][1]
                for y in range(cy, cy + n):
                    for x in range(cx, cx + n):
                        cells[(x, y)] = 0
            bx, by = anchor[0] + step["block"][0], anchor[1] + step["block"][1]
            for y in range(by, by + n):
                for x in range(bx, bx + n):
                    cells[(x, y)] = 100
            x0, y0 = min(x for x, _ in cells), min(y for _, y in cells)
            x1, y1 = max(x for x, _ in cells), max(y for _, y in cells)
            u = OccupancyGridUpdate()
            u.header.frame_id = "map"
            u.x, u.y, u.width, u.height = x0, y0, x1 - x0 + 1, y1 - y0 + 1
            for y in range(y0, y1 + 1):
                for x in range(x0, x1 + 1):
                    if (x, y) in cells:
                        data[y * width + x] = cells[(x, y)]
            u.data = [data[y * width + x] for y in range(y0, y1 + 1) for x in range(x0, x1 + 1)]
            t = time.monotonic()
            updates.publish(u)
            if not updates.wait_for_all_acked(Duration(seconds=60.0)):
                report["errors"].append(f"{step['label']}: the update was not acknowledged")
                break
            report["steps"].append({"label": step["label"], "seconds": time.monotonic() - t,
                                    "rect": [u.x, u.y, u.width, u.height]})
    finish()


if __name__ == "__main__":
    main()

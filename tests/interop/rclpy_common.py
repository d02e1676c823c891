"""What the rclpy scripts share: a bounded spin and a report the test can wait for."""

import json
import math
import os
import time

import rclpy
from geometry_msgs.msg import PoseStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid


def spin_until(node, done, seconds):
    """Spins `node` until `done()` or `seconds` pass; returns `done()`."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if done():
            return True
        rclpy.spin_once(node, timeout_sec=0.05)
    return done()


def write_report(path, report):
    """Writes `report` as JSON to `path` whole or not at all (the test polls for it)."""
    with open(path + ".tmp", "w") as f:
        json.dump(report, f)
    os.rename(path + ".tmp", path)


def compute_path(node, action, goal, seconds):
    """Sends `goal` to a ComputePathToPose ActionClient and waits, each step bounded by
    `seconds`: ("no answer", None), ("rejected", None), ("no result", None) or
    ("done", the result)."""
    sent = action.send_goal_async(goal)
    if not spin_until(node, sent.done, seconds):
        return "no answer", None
    if not sent.result().accepted:
        return "rejected", None
    result = sent.result().get_result_async()
    if not spin_until(node, result.done, seconds):
        return "no result", None
    return "done", result.result().result


def grid(m):
    """An OccupancyGrid in frame "map" from {"width", "height", "resolution", "data"} and
    an optional "origin": [x, y, qz, qw] (else at 0 unrotated)."""
    g = OccupancyGrid()
    g.header.frame_id = "map"
    g.info.width, g.info.height, g.info.resolution = m["width"], m["height"], m["resolution"]
    ox, oy, qz, qw = m.get("origin", [0.0, 0.0, 0.0, 1.0])
    g.info.origin.position.x, g.info.origin.position.y = float(ox), float(oy)
    g.info.origin.orientation.z, g.info.origin.orientation.w = float(qz), float(qw)
    g.data = m["data"]
    return g


def pose(xy, frame="map"):
    """A PoseStamped at (x, y) in `frame`, unrotated."""
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y = float(xy[0]), float(xy[1])
    p.pose.orientation.w = 1.0
    return p


def transform(node, parent, child, x, y, yaw):
    """A TransformStamped of `child` in `parent` now: at (x, y), turned by `yaw`."""
    t = TransformStamped()
    t.header.stamp = node.get_clock().now().to_msg()
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y = float(x), float(y)
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return t

"""What the rclpy scripts share: a bounded spin and a report the test can wait for."""

import json
import os
import time

import rclpy
from geometry_msgs.msg import PoseStamped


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


def pose(xy, frame="map"):
    """A PoseStamped at (x, y) in `frame`, unrotated."""
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y = float(xy[0]), float(xy[1])
    p.pose.orientation.w = 1.0
    return p

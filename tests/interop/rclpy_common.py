"""What the rclpy scripts share: a bounded spin and a report the test can wait for."""

import json
import os
import time

import rclpy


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

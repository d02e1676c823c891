"""rclpy as `ros2 node list`: the node names it discovers within five seconds, as JSON.
ROS_DOMAIN_ID and ROS_AUTOMATIC_DISCOVERY_RANGE say where it looks."""

import json
import time

import rclpy

rclpy.init()
node = rclpy.create_node("rclpy_viewer")
end = time.monotonic() + 5.0
while time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.1)
print(json.dumps(sorted(name for name, _ in node.get_node_names_and_namespaces())))
node.destroy_node()
rclpy.shutdown()

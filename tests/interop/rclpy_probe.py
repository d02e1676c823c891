"""ROS 2 itself (rclpy on rmw_fastrtps_cpp) looking at the suite, as `ros2 node list`,
`ros2 topic list -t`, `ros2 service list -t`, `ros2 param` and `ros2 topic echo` would.

Usage: rclpy_probe.py [--patience S] REPORT NODE... ; ROS_DOMAIN_ID selects the domain. It
waits (30 s at most) for every NODE, records the graph and, if it sees the planner, its
parameters, then listens to /clock, /world/animat, /planner/landscape_grid and /rosout until
the file REPORT.stop appears (or 120 s pass), records the graph again, then joins
/world/occupancy late (transient local, 10 s at most), and writes REPORT as JSON.
REPORT.ready appears once it listens. Every wait is bounded; a timeout is written into the
report. `--patience S` bounds the waits for the nodes and for the occupancy grid by S
seconds instead: for a caller that expects to see neither (a suite it has no credentials
for), whose evidence is what the probe hears while it listens.
"""

import os
import sys

import rclpy
from rclpy_common import spin_until, write_report
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rcl_interfaces.msg import Log, Parameter, ParameterType, ParameterValue
from rcl_interfaces.srv import DescribeParameters, GetParameters, ListParameters, SetParameters
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Clock
from visualization_msgs.msg import MarkerArray


def call(node, srv_type, name, request, errors):
    client = node.create_client(srv_type, name)
    if not client.wait_for_service(timeout_sec=10.0):
        errors.append(f"no service {name}")
        return None
    future = client.call_async(request)
    if not spin_until(node, future.done, 10.0):
        errors.append(f"no answer from {name}")
        return None
    return future.result()


def value_json(v):
    kinds = {
        ParameterType.PARAMETER_BOOL: ("bool", v.bool_value),
        ParameterType.PARAMETER_INTEGER: ("integer", v.integer_value),
        ParameterType.PARAMETER_DOUBLE: ("double", v.double_value),
        ParameterType.PARAMETER_STRING: ("string", v.string_value),
        ParameterType.PARAMETER_STRING_ARRAY: ("string_array", list(v.string_array_value)),
        ParameterType.PARAMETER_DOUBLE_ARRAY: ("double_array", list(v.double_array_value)),
    }
    return list(kinds.get(v.type, ("other", v.type)))


def parameters(node, target, errors):
    out = {}
    listed = call(node, ListParameters, f"/{target}/list_parameters", ListParameters.Request(), errors)
    if listed is None:
        return out
    names = list(listed.result.names)
    out["names"] = names
    got = call(node, GetParameters, f"/{target}/get_parameters", GetParameters.Request(names=names), errors)
    if got is not None:
        out["values"] = {n: value_json(v) for n, v in zip(names, got.values)}
    described = call(
        node, DescribeParameters, f"/{target}/describe_parameters", DescribeParameters.Request(names=names), errors
    )
    if described is not None:
        out["descriptors"] = {
            d.name: {"type": d.type, "description": d.description, "read_only": d.read_only}
            for d in described.descriptors
        }
    request = SetParameters.Request(
        parameters=[Parameter(name="shunting.a", value=ParameterValue(type=ParameterType.PARAMETER_DOUBLE, double_value=5.0))]
    )
    result = call(node, SetParameters, f"/{target}/set_parameters", request, errors)
    if result is not None:
        out["set"] = [[r.successful, r.reason] for r in result.results]
    return out


def main():
    args = sys.argv[1:]
    patience = None
    if args[:1] == ["--patience"]:
        patience, args = float(args[1]), args[2:]
    report, expected = args[0], args[1:]
    node_wait, grid_wait = (30.0, 10.0) if patience is None else (patience, patience)
    rclpy.init()
    node = rclpy.create_node("rclpy_probe")
    errors = []

    def seen():
        return {n for n, _ in node.get_node_names_and_namespaces()}

    if not spin_until(node, lambda: set(expected) <= seen(), node_wait):
        errors.append(f"nodes missing after {node_wait:g} s: {sorted(set(expected) - seen())}")
    # Give discovery a moment to deliver every endpoint of the nodes it has found.
    spin_until(node, lambda: False, 2.0)

    def graph_now():
        return {
            "nodes": sorted([n, ns] for n, ns in node.get_node_names_and_namespaces()),
            "topics": {t: types for t, types in node.get_topic_names_and_types()},
            "services": {s: types for s, types in node.get_service_names_and_types()},
        }

    graph = graph_now() | {"by_node": {}}
    for name in expected:
        if name not in seen():
            continue
        graph["by_node"][name] = {
            "publishes": {t: ty for t, ty in node.get_publisher_names_and_types_by_node(name, "/")},
            "subscribes": {t: ty for t, ty in node.get_subscriber_names_and_types_by_node(name, "/")},
            "services": {s: ty for s, ty in node.get_service_names_and_types_by_node(name, "/")},
        }
    params = parameters(node, "planner", errors) if "planner" in expected and "planner" in seen() else {}

    reliable = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
    clock, markers, logs = [], [], []
    node.create_subscription(Clock, "/clock", lambda m: clock.append(m.clock.sec * 10**9 + m.clock.nanosec), reliable)
    node.create_subscription(
        MarkerArray,
        "/world/animat",
        lambda m: markers.append(sorted({mk.header.frame_id for mk in m.markers})),
        reliable,
    )
    landscape_grids = []
    node.create_subscription(
        OccupancyGrid,
        "/planner/landscape_grid",
        lambda m: landscape_grids.append([m.header.frame_id, m.info.width, m.info.height, len(m.data), min(m.data)]),
        reliable,
    )
    latched = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    node.create_subscription(Log, "/rosout", lambda m: logs.append([m.name, m.level, m.msg]), latched)
    spin_until(node, lambda: False, 1.0)
    open(report + ".ready", "w").close()
    if not spin_until(node, lambda: os.path.exists(report + ".stop"), 120.0):
        errors.append("no stop file within 120 s")
    # What is still in flight.
    spin_until(node, lambda: False, 1.0)
    graph_at_end = graph_now()

    grids = []
    node.create_subscription(
        OccupancyGrid,
        "/world/occupancy",
        lambda m: grids.append(
            {
                "width": m.info.width,
                "height": m.info.height,
                "frame": m.header.frame_id,
                "stamp": m.header.stamp.sec * 10**9 + m.header.stamp.nanosec,
                "values": sorted(set(m.data)),
            }
        ),
        QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL),
    )
    if not spin_until(node, lambda: grids, grid_wait):
        errors.append(f"a late joiner got no /world/occupancy within {grid_wait:g} s")
    spin_until(node, lambda: False, 0.5)

    out = {
        "errors": errors,
        "graph": graph,
        "graph_at_end": graph_at_end,
        "parameters": params,
        "clock": clock,
        "markers": markers,
        "landscape_grids": landscape_grids,
        "rosout": logs,
        "occupancy": grids,
    }
    write_report(report, out)
    node.destroy_node()
    rclpy.shutdown()


if __name__ == "__main__":
    main()

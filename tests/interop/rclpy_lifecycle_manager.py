"""rclpy (ROS 2 Jazzy on rmw_fastrtps_cpp) as nav2's lifecycle_manager: it drives a
managed node through lifecycle_msgs' services, as nav2_lifecycle_manager does (configure,
activate; deactivate, cleanup and back; shutdown), watches it over a bond with bond_core's
own bondpy (tests/interop/bond_core/) as the manager does with bondcpp, and asks for a
plan with nav2's ComputePathToPose between the steps.

Usage: rclpy_lifecycle_manager.py NODE REQUEST_JSON REPORT_JSON ; ROS_DOMAIN_ID selects the
domain. NODE is the managed node's fully qualified name (`/planner_server`);
REQUEST_JSON: {"map": {"width", "height", "resolution", "data"}, "start": [x, y],
"goal": [x, y], "reference": true|false}. The map and the start are published latched
before the first step.

Steps, each reported with what the services answered: the states, the graph, then per
transition (by id, or by label where the step gives one) the answer of change_state,
get_state and get_available_transitions after it; a refused transition (activate while
active, one id from another state) is asked too. Where a step says "plan", a goal is sent
to NODE's ComputePathToPose and the report says whether it was accepted and its error
code. After each activation a bond to NODE's name on NAMESPACE/bond is started with
nav2's timeouts (heartbeat 4 s, period 0.1 s) and the report says whether it formed
within 2 s (nav2 waits half its bond_timeout); after each deactivation or shutdown,
whether it broke within 2 s. Every transition_event NODE publishes is reported as
[timestamp, transition id, label, start, goal].

With "reference", the same steps (without the refused ones and the plans, which rclpy's
own LifecycleNode would raise on or lacks) run against an rclpy LifecycleNode in this
process, under "reference": the answers ROS 2's rcl_lifecycle gives.

Every wait is bounded (30 s); a missing answer is reported under "errors".
"""

import json
import os
import sys
import threading

import rclpy
from rclpy.action import ActionClient
from rclpy.duration import Duration
from rclpy.lifecycle import LifecycleNode
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy_common import compute_path, grid, pose, spin_until, write_report
from geometry_msgs.msg import PoseStamped
from lifecycle_msgs.msg import Transition, TransitionEvent
from lifecycle_msgs.srv import ChangeState, GetAvailableStates, GetAvailableTransitions, GetState
from nav_msgs.msg import OccupancyGrid
from nav2_msgs.action import ComputePathToPose

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "bond_core"))
from bondpy.bondpy import Bond  # noqa: E402  (bond_core's, carried with its licence)

LIMIT = 30.0

# (transition id, label, whether to plan after it, whether rcl refuses it here)
STEPS = [
    ("plan",),
    (Transition.TRANSITION_CONFIGURE, ""),
    ("plan",),
    (Transition.TRANSITION_ACTIVATE, ""),
    ("bond formed",),
    ("plan",),
    (Transition.TRANSITION_ACTIVATE, "", "refused"),
    (0, "deactivate"),
    ("bond broken",),
    ("plan",),
    (Transition.TRANSITION_CLEANUP, ""),
    (Transition.TRANSITION_CONFIGURE, ""),
    (0, "activate"),
    ("bond formed",),
    ("plan",),
    (Transition.TRANSITION_UNCONFIGURED_SHUTDOWN, "", "refused"),
    (Transition.TRANSITION_ACTIVE_SHUTDOWN, ""),
    ("bond broken",),
    ("plan",),
]


def described(ts):
    return [[t.transition.id, t.transition.label, t.start_state.label, t.goal_state.label] for t in ts]


class Manager:
    def __init__(self, node, target, errors):
        self.node, self.target, self.errors = node, target.rstrip("/"), errors
        self.clients = {}
        self.events = []
        node.create_subscription(
            TransitionEvent, f"{self.target}/transition_event",
            lambda e: self.events.append([e.timestamp, e.transition.id, e.transition.label, e.start_state.label, e.goal_state.label]),
            10)

    def call(self, kind, name, request, spin):
        key = (kind, name)
        if key not in self.clients:
            self.clients[key] = self.node.create_client(kind, f"{self.target}/{name}")
        client = self.clients[key]
        if not client.wait_for_service(timeout_sec=LIMIT):
            self.errors.append(f"no service {self.target}/{name}")
            return None
        future = client.call_async(request)
        spin(future)
        if not future.done():
            self.errors.append(f"{self.target}/{name}: no answer within {LIMIT} s")
            return None
        return future.result()

    def steps(self, spin, plan=None, bond=None, refused=True):
        out = []
        r = self.call(GetAvailableStates, "get_available_states", GetAvailableStates.Request(), spin)
        out.append(["states", [[s.id, s.label] for s in r.available_states] if r else None])
        r = self.call(GetAvailableTransitions, "get_transition_graph", GetAvailableTransitions.Request(), spin)
        out.append(["graph", described(r.available_transitions) if r else None])
        r = self.call(GetState, "get_state", GetState.Request(), spin)
        out.append(["state", [r.current_state.id, r.current_state.label] if r else None])
        for step in STEPS:
            if step[0] == "plan":
                if plan is not None:
                    out.append(["plan", plan()])
                continue
            if step[0] in ("bond formed", "bond broken"):
                if bond is not None:
                    out.append([step[0], bond(step[0])])
                continue
            if len(step) > 2 and not refused:
                continue
            tid, label = step[0], step[1]
            r = self.call(ChangeState, "change_state", ChangeState.Request(transition=Transition(id=tid, label=label)), spin)
            s = self.call(GetState, "get_state", GetState.Request(), spin)
            a = self.call(GetAvailableTransitions, "get_available_transitions", GetAvailableTransitions.Request(), spin)
            out.append(["change", tid, label, r.success if r else None,
                        s.current_state.label if s else None,
                        described(a.available_transitions) if a else None])
        return out


def main():
    target, request_path, report_path = sys.argv[1], sys.argv[2], sys.argv[3]
    request = json.load(open(request_path))
    rclpy.init()
    node = rclpy.create_node("rclpy_lifecycle_manager")
    report = {"errors": []}
    errors = report["errors"]

    def spin(future):
        spin_until(node, future.done, LIMIT)

    latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL)
    ns = target.rstrip("/").rsplit("/", 1)[0]
    maps = node.create_publisher(OccupancyGrid, f"{ns}/map", latched)
    starts = node.create_publisher(PoseStamped, f"{ns}/planner/start", latched)
    maps.publish(grid(request["map"]))
    starts.publish(pose(request["start"]))
    action = ActionClient(node, ComputePathToPose, f"{ns}/compute_path_to_pose")

    def plan():
        if not action.wait_for_server(timeout_sec=LIMIT):
            errors.append("no ComputePathToPose server")
            return None
        goal = ComputePathToPose.Goal()
        goal.goal = pose(request["goal"])
        goal.use_start = False
        status, r = compute_path(node, action, goal, LIMIT)
        if status == "rejected":
            return {"accepted": False}
        if r is None:
            errors.append(f"a ComputePathToPose goal: {status}")
            return None
        return {"accepted": True, "error_code": r.error_code, "poses": len(r.path.poses)}

    # The map and the start reach the node before the first plan: wait until its
    # readers have them (reliable, latched: acknowledged).
    if not spin_until(node, lambda: maps.get_subscription_count() > 0 and starts.get_subscription_count() > 0, LIMIT):
        errors.append(f"{ns}/map and {ns}/planner/start were never subscribed")
    for publisher in (maps, starts):
        if not publisher.wait_for_all_acked(Duration(seconds=LIMIT)):
            errors.append(f"{publisher.topic_name} was not acknowledged within {LIMIT} s")
    # bondpy blocks in wait_until_formed/_broken while its subscription's callbacks run:
    # each bond's node spins in a thread of its own, until the bond is over. (A bond's
    # shutdown destroys its subscription behind its node's back, which leaves rclpy's
    # executor failing on it: a broken bond is left as it is, unspun.)
    bonds = []

    def bond(step):
        if step == "bond formed":
            watcher = rclpy.create_node(f"rclpy_lifecycle_manager_bond_{len(bonds)}", namespace=ns or "/")
            watching = rclpy.executors.SingleThreadedExecutor()
            watching.add_node(watcher)
            over = threading.Event()

            def watch():
                while rclpy.ok() and not over.is_set():
                    watching.spin_once(timeout_sec=0.05)

            thread = threading.Thread(target=watch, daemon=True)
            thread.start()
            b = Bond(watcher, "bond", target.rstrip("/").rsplit("/", 1)[-1])
            b.set_heartbeat_timeout(4.0)
            b.set_heartbeat_period(0.1)
            b.start()
            bonds.append((b, over, thread))
            return b.wait_until_formed(Duration(seconds=2.0))
        b, over, thread = bonds[-1]
        broken = b.wait_until_broken(Duration(seconds=2.0))
        over.set()
        thread.join()
        return broken

    manager = Manager(node, target, errors)
    report["steps"] = manager.steps(spin, plan, bond)
    spin_until(node, lambda: len(manager.events) >= 14, 5.0)
    report["events"] = manager.events
    if request.get("reference"):
        reference = LifecycleNode("lifecycle_reference")
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        executor.add_node(reference)

        def spin_both(future):
            executor.spin_until_future_complete(future, timeout_sec=LIMIT)

        ours = Manager(node, reference.get_fully_qualified_name(), errors)
        report["reference"] = ours.steps(spin_both, refused=False)
        end = node.get_clock().now().nanoseconds + 5 * 10**9
        while len(ours.events) < 14 and node.get_clock().now().nanoseconds < end:
            executor.spin_once(timeout_sec=0.05)
        report["reference_events"] = ours.events
    write_report(report_path, report)
    # Every thread that spins ends before rclpy does (one left in a wait at exit aborts).
    for b, over, thread in bonds:
        over.set()
        thread.join()
        b.shutdown()
    rclpy.shutdown()


if __name__ == "__main__":
    main()

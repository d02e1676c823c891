"""An independent DDS implementation (Cyclone DDS, Python) as a map server and RViz.

Usage: cyclone_map_client.py DOMAIN NAMESPACE REQUEST_JSON REPORT_JSON

Publishes the map in REQUEST_JSON on NAMESPACE/map (reliable, transient local, as nav2's
map_server does) and its start pose on NAMESPACE/planner/start, then, once the planner has matched, sends the goal on
NAMESPACE/goal_pose and waits for the path on NAMESPACE/plan (reliable, transient local,
as RViz subscribes to it). Then, as a costmap would, for each of the
request's "updates" ([x, y, width, height, data]) at most 10 a second: the update on
NAMESPACE/map_updates, the goal again, and the next path. Then, as `ros2 topic pub
--once` and scripts do, each of the request's "one_shot_goals" ([x, y]) from a writer of
its own, written as soon as the writer has matched the planner and deleted right after
(every second one in a participant of its own, which stays until the path is back), and
the path that answers it. Writes the first path's frame
and positions to REPORT_JSON, with the paths after the updates, the rate achieved and
the one-shot goals' paths. Gives up after 60 s.
"""

import json
import os
import sys
import time
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cyclone_peer as t  # noqa: E402  (sets the loopback-only configuration)
from cyclone_peer import DataReader, DataWriter, DomainParticipant, Policy, Qos, Topic, duration  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import int8, int32, sequence, uint32  # noqa: E402


@dataclass
class PoseStamped(IdlStruct, typename="geometry_msgs::msg::dds_::PoseStamped_"):
    header: t.Header
    pose: t.Pose


@dataclass
class Path(IdlStruct, typename="nav_msgs::msg::dds_::Path_"):
    header: t.Header
    poses: sequence[PoseStamped]


@dataclass
class OccupancyGridUpdate(IdlStruct, typename="map_msgs::msg::dds_::OccupancyGridUpdate_"):
    header: t.Header
    x: int32
    y: int32
    width: uint32
    height: uint32
    data: sequence[int8]


def positions(p):
    return [[q.pose.position.x, q.pose.position.y] for q in p.poses]


def next_path(plans, deadline):
    while time.time() < deadline:
        for p in plans.take(N=8):
            if isinstance(p, Path) and p.poses:
                return p
        time.sleep(0.002)
    return None


def pose(x, y, qz=0.0, qw=1.0):
    return t.Pose(t.Point(x, y, 0.0), t.Quaternion(0.0, 0.0, qz, qw))


def main():
    domain, ns, request_path, report_path = sys.argv[1], sys.argv[2].rstrip("/"), sys.argv[3], sys.argv[4]
    req = json.load(open(request_path))
    dp = DomainParticipant(int(domain))
    latched = Qos(
        Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
        Policy.Durability.TransientLocal,
        Policy.History.KeepLast(1),
    )
    volatile = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)), Policy.History.KeepLast(1))
    maps = DataWriter(dp, Topic(dp, f"rt{ns}/map", t.OccupancyGrid), qos=latched)
    starts = DataWriter(dp, Topic(dp, f"rt{ns}/planner/start", PoseStamped), qos=latched)
    goals = DataWriter(dp, Topic(dp, f"rt{ns}/goal_pose", PoseStamped), qos=volatile)
    plans = DataReader(dp, Topic(dp, f"rt{ns}/plan", Path), qos=latched)

    header = t.Header(t.Time(0, 0), "map")
    ox, oy, qz, qw = req["origin"]
    info = t.MapMetaData(t.Time(0, 0), req["resolution"], req["width"], req["height"], pose(ox, oy, qz, qw))
    maps.write(t.OccupancyGrid(header, info, req["data"]))
    starts.write(PoseStamped(header, pose(*req["start"])))
    deadline = time.time() + 60
    # A goal written before the planner's reader matched would be lost: wait for it, then
    # send the goal once (so that every path read below answers exactly one goal).
    while goals.get_matched_subscriptions() == [] and time.time() < deadline:
        time.sleep(0.01)
    goals.write(PoseStamped(header, pose(*req["goal"])))
    first = next_path(plans, deadline)
    if first is None:
        sys.exit("no path on plan within 60 s")
    report = {"frame": first.header.frame_id, "positions": positions(first), "after_updates": []}
    updates = req.get("updates", [])
    if updates:
        writer = DataWriter(dp, Topic(dp, f"rt{ns}/map_updates", OccupancyGridUpdate), qos=volatile)
        # Until the planner's reader has matched, an update would be lost.
        while writer.get_matched_subscriptions() == [] and time.time() < deadline:
            time.sleep(0.01)
        began = time.time()
        for k, (x, y, w, h, data) in enumerate(updates):
            # At most 10 a second: the next update waits for its tick and for the last path.
            time.sleep(max(0.0, began + 0.1 * k - time.time()))
            writer.write(OccupancyGridUpdate(header, x, y, w, h, data))
            # DDS orders samples per writer only: the goal goes once the planner has the
            # update (it takes map messages before goals).
            if not writer.wait_for_acks(duration(seconds=10)):
                sys.exit(f"update {k} not acknowledged within 10 s")
            goals.write(PoseStamped(header, pose(*req["goal"])))
            p = next_path(plans, deadline)
            if p is None:
                sys.exit(f"no path after update {k} within 60 s of the start")
            report["after_updates"].append(positions(p))
        report["updates_per_second"] = len(updates) / (time.time() - began)
    report["one_shot_paths"] = []
    for k, (x, y) in enumerate(req.get("one_shot_goals", [])):
        # The writer matches the planner's reader before the planner has processed the
        # writer's announcement: the sample arrives from a writer it does not know yet.
        owner = DomainParticipant(int(domain)) if k % 2 else dp
        once = DataWriter(owner, Topic(owner, f"rt{ns}/goal_pose", PoseStamped), qos=volatile)
        while once.get_matched_subscriptions() == [] and time.time() < deadline:
            time.sleep(0.001)
        once.write(PoseStamped(header, pose(x, y)))
        # The writer is gone at once; its participant stays until the path is back (one
        # that left at once could leave before the planner has heard of it:
        # docs/ros2-planning.md).
        del once
        p = next_path(plans, min(deadline, time.time() + 10))
        if p is None:
            sys.exit(f"no path for one-shot goal {k} ({x}, {y}) within 10 s")
        report["one_shot_paths"].append(positions(p))
        del owner
    json.dump(report, open(report_path, "w"))


if __name__ == "__main__":
    main()

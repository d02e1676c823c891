"""An independent DDS implementation (Cyclone DDS, Python) as a map server and RViz.

Usage: cyclone_map_client.py DOMAIN NAMESPACE REQUEST_JSON REPORT_JSON

Publishes the map in REQUEST_JSON on NAMESPACE/map (reliable, transient local, as nav2's
map_server does) and its start pose on NAMESPACE/planner/start, then sends the goal on
NAMESPACE/goal_pose once a second until a path arrives on NAMESPACE/plan (reliable,
transient local, as RViz subscribes to it). Writes the path's frame and positions to
REPORT_JSON. Gives up after 60 s.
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
from cyclonedds.idl.types import sequence  # noqa: E402


@dataclass
class PoseStamped(IdlStruct, typename="geometry_msgs::msg::dds_::PoseStamped_"):
    header: t.Header
    pose: t.Pose


@dataclass
class Path(IdlStruct, typename="nav_msgs::msg::dds_::Path_"):
    header: t.Header
    poses: sequence[PoseStamped]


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
    next_goal = 0.0
    while time.time() < deadline:
        if time.time() >= next_goal:
            goals.write(PoseStamped(header, pose(*req["goal"])))
            next_goal = time.time() + 1.0
        for p in plans.take(N=8):
            if isinstance(p, Path) and p.poses:
                report = {
                    "frame": p.header.frame_id,
                    "positions": [[q.pose.position.x, q.pose.position.y] for q in p.poses],
                }
                json.dump(report, open(report_path, "w"))
                return
        time.sleep(0.01)
    sys.exit("no path on plan within 60 s")


if __name__ == "__main__":
    main()

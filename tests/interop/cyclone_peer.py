"""An independent DDS implementation (Eclipse Cyclone DDS, Python binding) in the suite.

Usage: cyclone_peer.py DOMAIN TABLE_JSON REPORT_JSON EPISODES

Plays the decision node: answers every decision request on rt/world/state with the
decision table in TABLE_JSON (state index 2*class+carrying -> [action, iota R, S, W, T])
on rt/animat/decision. Meanwhile it reads other topics of the suite with their ROS 2
type names (DDS matches a reader to a writer only when topic and type names agree, so
every message received proves both). Stops after EPISODES results and writes
REPORT_JSON.

(Cyclone's builtin DCPSPublication reader would list the names directly, but taking
from it crashes cyclonedds-python 11.0.1.)
"""

import json
import os
import sys
import time
from dataclasses import dataclass

LOOPBACK = """<CycloneDDS><Domain id="any"><General>
<Interfaces><NetworkInterface name="lo"/></Interfaces><AllowMulticast>false</AllowMulticast>
</General><Discovery><Peers><Peer address="127.0.0.1"/></Peers>
<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>
</Discovery></Domain></CycloneDDS>"""
os.environ.setdefault("CYCLONEDDS_URI", LOOPBACK)

from cyclonedds.core import Policy, Qos  # noqa: E402
from cyclonedds.util import duration  # noqa: E402
from cyclonedds.domain import DomainParticipant  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import float32, float64, int8, int32, sequence, uint8, uint16, uint32, uint64  # noqa: E402
from cyclonedds.pub import DataWriter  # noqa: E402
from cyclonedds.sub import DataReader  # noqa: E402
from cyclonedds.topic import Topic  # noqa: E402


@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: int32
    nanosec: uint32


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class Point(IdlStruct, typename="geometry_msgs::msg::dds_::Point_"):
    x: float64
    y: float64
    z: float64


@dataclass
class Quaternion(IdlStruct, typename="geometry_msgs::msg::dds_::Quaternion_"):
    x: float64
    y: float64
    z: float64
    w: float64


@dataclass
class Pose(IdlStruct, typename="geometry_msgs::msg::dds_::Pose_"):
    position: Point
    orientation: Quaternion


@dataclass
class MapMetaData(IdlStruct, typename="nav_msgs::msg::dds_::MapMetaData_"):
    map_load_time: Time
    resolution: float32
    width: uint32
    height: uint32
    origin: Pose


@dataclass
class OccupancyGrid(IdlStruct, typename="nav_msgs::msg::dds_::OccupancyGrid_"):
    header: Header
    info: MapMetaData
    data: sequence[int8]


@dataclass
class AnimatState(IdlStruct, typename="rc_msgs::msg::dds_::AnimatState_"):
    header: Header
    episode_id: uint64
    step: uint32
    seq: uint32
    phase: uint8
    x: uint16
    y: uint16
    underfoot: uint8
    carrying: bool
    grid_version: uint64


@dataclass
class Decision(IdlStruct, typename="rc_msgs::msg::dds_::Decision_"):
    header: Header
    episode_id: uint64
    step: uint32
    seq: uint32
    action: int8
    iota_resource: int8
    iota_stone: int8
    iota_water: int8
    iota_trap: int8


@dataclass
class EpisodeEvent(IdlStruct, typename="rc_msgs::msg::dds_::EpisodeEvent_"):
    kind: uint8
    step: uint32
    x: uint16
    y: uint16


@dataclass
class EpisodeResult(IdlStruct, typename="rc_msgs::msg::dds_::EpisodeResult_"):
    header: Header
    episode_id: uint64
    outcome: uint8
    steps: uint32
    bridges: uint32
    path_x: sequence[uint16]
    path_y: sequence[uint16]
    events: sequence[EpisodeEvent]
    dropped: uint32


@dataclass
class ObjectGrid(IdlStruct, typename="rc_msgs::msg::dds_::ObjectGrid_"):
    header: Header
    episode_id: uint64
    step: uint32
    version: uint64
    width: uint16
    height: uint16
    cells: sequence[uint8]


@dataclass
class NextCell(IdlStruct, typename="rc_msgs::msg::dds_::NextCell_"):
    header: Header
    episode_id: uint64
    step: uint32
    seq: uint32
    x: uint16
    y: uint16


@dataclass
class Clock(IdlStruct, typename="rosgraph_msgs::msg::dds_::Clock_"):
    clock: Time


PHASE_MOVE = 2


def main():
    domain, table_path, report_path, episodes = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    table = json.load(open(table_path))
    dp = DomainParticipant(int(domain))
    reliable = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)), Policy.History.KeepLast(64))
    latched = Qos(
        Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)),
        Policy.Durability.TransientLocal,
        Policy.History.KeepLast(1),
    )
    occupancy = DataReader(dp, Topic(dp, "rt/world/occupancy", OccupancyGrid), qos=latched)
    states = DataReader(dp, Topic(dp, "rt/world/state", AnimatState), qos=reliable)
    results = DataReader(dp, Topic(dp, "rt/episode/result", EpisodeResult), qos=reliable)
    decisions = DataWriter(dp, Topic(dp, "rt/animat/decision", Decision), qos=reliable)
    others = {
        name: DataReader(dp, Topic(dp, name, ty), qos=reliable)
        for name, ty in [("rt/world/objects", ObjectGrid), ("rt/planner/next_cell", NextCell), ("rt/clock", Clock)]
    }

    report = {"received": {}, "occupancy": [], "results": [], "decisions_sent": 0, "states": 0}
    answered = set()
    deadline = time.time() + 120
    while len(report["results"]) < episodes and time.time() < deadline:
        busy = False
        for s in states.take(N=64):
            busy = True
            report["states"] += 1
            if s.phase == PHASE_MOVE or (s.episode_id, s.seq) in answered:
                continue
            answered.add((s.episode_id, s.seq))
            action, r, st, w, t = table[2 * s.underfoot + int(s.carrying)]
            decisions.write(
                Decision(s.header, s.episode_id, s.step, s.seq, action, r, st, w, t)
            )
            report["decisions_sent"] += 1
        for g in occupancy.take(N=16):
            report["occupancy"].append(
                {"width": g.info.width, "height": g.info.height, "occupied": sum(1 for v in g.data if v == 100),
                 "stones": sum(1 for v in g.data if v == 50), "frame": g.header.frame_id}
            )
        for r in results.take(N=16):
            report["results"].append({"episode_id": r.episode_id, "outcome": r.outcome, "steps": r.steps,
                                      "path": list(zip(r.path_x, r.path_y))})
        for name, reader in others.items():
            for _ in reader.take(N=64):
                report["received"][name] = report["received"].get(name, 0) + 1
        if not busy:
            time.sleep(0.0005)
    json.dump(report, open(report_path, "w"))
    if len(report["results"]) < episodes:
        sys.exit(f"only {len(report['results'])} of {episodes} results within the deadline")


if __name__ == "__main__":
    main()

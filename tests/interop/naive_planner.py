"""A deliberately naive planner on an independent DDS implementation (Cyclone DDS).

Usage: naive_planner.py [--ros-args -r __ns:=/NAME]

It honours the wire format of the planner contract (msgs/topics.json) and nothing
else: every move request on world/move is answered on planner/next_cell with the
neighbour nearest (Chebyshev) to the nearest resource of the latest object grid, and an
all-zero landscape on planner/landscape. It ignores iota values, obstacles and episode
ids. The conformance kit must tell it apart from a real planner: it is the kit's
negative control (tests/suite/conformance.rs). Runs until SIGTERM.
"""

import os
import signal
import sys
import time
from dataclasses import dataclass

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cyclone_peer as t  # noqa: E402  (sets the loopback-only configuration)
from cyclone_peer import DataReader, DataWriter, DomainParticipant, Policy, Qos, Topic, duration  # noqa: E402
from cyclonedds.idl import IdlStruct  # noqa: E402
from cyclonedds.idl.types import float64, sequence, uint8, uint16, uint32, uint64  # noqa: E402


@dataclass
class EpisodeSpec(IdlStruct, typename="rc_msgs::msg::dds_::EpisodeSpec_"):
    header: t.Header
    episode_id: uint64
    map_kind: uint8
    map_seed: uint64
    width: uint16
    height: uint16
    cells: sequence[uint8]
    start_x: uint16
    start_y: uint16
    wall_trigger: uint8
    wall_trigger_value: uint32
    wall_column: uint16
    wall_top: uint16
    wall_length: uint16
    step_limit: uint32
    genome: sequence[float64]
    hidden: uint8
    biases: bool
    tie_seed: uint64


@dataclass
class ActivityLandscape(IdlStruct, typename="rc_msgs::msg::dds_::ActivityLandscape_"):
    header: t.Header
    episode_id: uint64
    step: uint32
    seq: uint32
    grid_version: uint64
    width: uint16
    height: uint16
    activity: sequence[float64]


RESOURCE = 1


def namespace(argv):
    for i, a in enumerate(argv):
        if a == "-r" and i + 1 < len(argv) and argv[i + 1].startswith("__ns:="):
            return argv[i + 1][len("__ns:="):].rstrip("/")
    return ""


def main():
    ns = namespace(sys.argv[1:])
    dp = DomainParticipant(int(os.environ.get("ROS_DOMAIN_ID", "0")))
    qos = Qos(Policy.Reliability.Reliable(max_blocking_time=duration(milliseconds=100)), Policy.History.KeepLast(64))

    def topic(name, ty):
        return Topic(dp, f"rt{ns}/{name}", ty)

    readers = {
        "spec": DataReader(dp, topic("episode/spec", EpisodeSpec), qos=qos),
        "objects": DataReader(dp, topic("world/objects", t.ObjectGrid), qos=qos),
        "decision": DataReader(dp, topic("animat/decision", t.Decision), qos=qos),
        "move": DataReader(dp, topic("world/move", t.AnimatState), qos=qos),
    }
    answers = DataWriter(dp, topic("planner/next_cell", t.NextCell), qos=qos)
    landscapes = DataWriter(dp, topic("planner/landscape", ActivityLandscape), qos=qos)
    running = [True]
    signal.signal(signal.SIGTERM, lambda *_: running.__setitem__(0, False))
    grid = None
    while running[0]:
        busy = False
        for _ in readers["spec"].take(N=16):
            busy = True
        for _ in readers["decision"].take(N=64):
            busy = True
        for g in readers["objects"].take(N=16):
            busy = True
            if isinstance(g, t.ObjectGrid):  # not a writer's disposal
                grid = g
        for s in readers["move"].take(N=64):
            busy = True
            if grid is None or not isinstance(s, t.AnimatState):
                continue
            goals = [(i % grid.width, i // grid.width) for i, c in enumerate(grid.cells) if c == RESOURCE]
            x, y = s.x, s.y
            if goals:
                gx, gy = min(goals, key=lambda g: max(abs(g[0] - s.x), abs(g[1] - s.y)))
                x += (gx > s.x) - (gx < s.x)
                y += (gy > s.y) - (gy < s.y)
            answers.write(t.NextCell(s.header, s.episode_id, s.step, s.seq, x, y))
            landscapes.write(ActivityLandscape(s.header, s.episode_id, s.step, s.seq, s.grid_version,
                                               grid.width, grid.height, [0.0] * (grid.width * grid.height)))
        if not busy:
            time.sleep(0.001)


if __name__ == "__main__":
    main()

"""A planner for the river-crossing suite in Python, on rclpy: a template to start yours from.

Usage: python3 rclpy_planner.py [--ros-args -r __ns:=/NAME ...]

It answers the planner's side of the contract (msgs/topics.json, docs/swap-in-a-planner.md):
every move request on world/move is answered on planner/next_cell, and the landscape it
climbed is published on planner/landscape. The plan is the suite's wavefront, step for
step: Dijkstra from every cell whose class the animat's decision gives iota +1, through
the cells of iota 0, to every cell (orthogonal steps 1, diagonal sqrt 2); the landscape
is 1 / (1 + distance), -1 on a cell of iota -1, 0 where no target is reached; the animat
moves to its most active neighbour, ties (within a relative 1e-6) drawn from the
episode's tie stream. So an evolution over topics with this planner is the in-process
evolution with the wavefront (config.planner: wavefront), byte for byte (tested).

It needs rclpy and the rc_msgs Python package (colcon or rosidl builds it from
msgs/rc_msgs: docs/colcon.md). Runs until Ctrl-C or SIGTERM.
"""

import heapq
import json
import math
import signal
import sys
from pathlib import Path

import rclpy
import rclpy.executors
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rc_msgs.msg import ActivityLandscape, AnimatState, Decision, EpisodeSpec, NextCell, ObjectGrid

# The contract: topic names and QoS (msgs/topics.json, beside this file's parent).
CONTRACT = json.loads((Path(__file__).resolve().parents[1] / "msgs" / "topics.json").read_text())

# The 8-neighbourhood clockwise from north: the order ties are counted in.
NEIGHBOURS = [(0, -1), (1, -1), (1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1)]
TIE_TOLERANCE = 1e-6
MASK = (1 << 64) - 1


def tie_draw(seed, step):
    """The episode's tie stream at move `step`: SplitMix64's output number `step`."""
    z = (seed + 0x9E3779B97F4A7C15 * (step + 1)) & MASK
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


def landscape(width, height, signs):
    """The wavefront's landscape for a sign (-1, 0, +1) per cell, row-major."""
    dist = [math.inf] * len(signs)
    heap = [(0.0, i) for i, s in enumerate(signs) if s > 0]
    for _, i in heap:
        dist[i] = 0.0
    heapq.heapify(heap)
    while heap:
        d, i = heapq.heappop(heap)
        if d > dist[i]:
            continue
        x, y = i % width, i // width
        for dx, dy in NEIGHBOURS:
            nx, ny = x + dx, y + dy
            j = ny * width + nx
            if not (0 <= nx < width and 0 <= ny < height) or signs[j] != 0:
                continue
            step = math.sqrt(2) if dx and dy else 1.0
            if d + step < dist[j]:
                dist[j] = d + step
                heapq.heappush(heap, (d + step, j))
    return [1.0 / (1.0 + d) if d < math.inf else (-1.0 if s < 0 else 0.0) for d, s in zip(dist, signs)]


def next_cell(land, width, height, x, y, draw):
    """The most active in-grid neighbour of (x, y); among tied ones, the draw's pick."""
    around = [(x + dx, y + dy) for dx, dy in NEIGHBOURS if 0 <= x + dx < width and 0 <= y + dy < height]
    values = [land[cy * width + cx] for cx, cy in around]
    best = max(values)
    tied = [c for c, v in zip(around, values) if not best > v + TIE_TOLERANCE * abs(v)]
    return tied[(draw * len(tied)) >> 64]


class Planner(Node):
    def __init__(self):
        super().__init__("planner")
        method = self.declare_parameter("method", "wavefront").value
        if method != "wavefront":
            raise SystemExit(f"rclpy_planner: method {method!r}: this planner is the wavefront only")
        self.episode = None  # the current episode's id and tie seed
        self.early = []  # messages of a newer episode, until its spec comes
        self.grid = None  # the newest ObjectGrid of the episode
        self.decisions = {}  # seq -> Decision
        self.request = None  # the move request waiting for its decision or grid
        self.answered = None  # (request seq, landscape, next cell)
        self.out = {k: self.publisher(k, t) for k, t in [("landscape", ActivityLandscape), ("next_cell", NextCell)]}
        for key, ty, handler in [("spec", EpisodeSpec, self.on_spec), ("objects", ObjectGrid, self.on_grid),
                                 ("decision", Decision, self.on_decision), ("move", AnimatState, self.on_move)]:
            topic, qos = self.topic(key)
            self.create_subscription(ty, topic, handler, qos)

    def topic(self, key):
        t = next(t for t in CONTRACT["topics"] if t["key"] == key)
        q = t["qos"]
        return t["name"], QoSProfile(
            history=HistoryPolicy.KEEP_LAST, depth=q["depth"],
            reliability=ReliabilityPolicy.RELIABLE if q["reliability"] == "reliable" else ReliabilityPolicy.BEST_EFFORT,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if q["durability"] == "transient_local" else DurabilityPolicy.VOLATILE)

    def publisher(self, key, ty):
        topic, qos = self.topic(key)
        return self.create_publisher(ty, topic, qos)

    def current(self, msg, handler):
        """Whether `msg` is of the current episode; a newer one's waits for its spec."""
        if self.episode is not None and msg.episode_id == self.episode[0]:
            return True
        if self.episode is None or msg.episode_id > self.episode[0]:
            self.early = [m for m in self.early if m[0].episode_id == msg.episode_id][-63:] + [(msg, handler)]
        return False

    def on_spec(self, spec):
        if self.episode is not None and spec.episode_id <= self.episode[0]:
            return  # an old or repeated spec
        self.episode = (spec.episode_id, spec.tie_seed)
        self.grid, self.decisions, self.request, self.answered = None, {}, None, None
        early, self.early = self.early, []
        for msg, handler in early:
            if msg.episode_id == spec.episode_id:
                handler(msg)

    def on_grid(self, grid):
        if not self.current(grid, self.on_grid) or (self.grid and grid.version <= self.grid.version):
            return
        if len(grid.cells) == grid.width * grid.height and all(c <= ObjectGrid.TRAP for c in grid.cells):
            self.grid = grid
            self.try_answer()

    def on_decision(self, d):
        iotas = (d.iota_resource, d.iota_stone, d.iota_water, d.iota_trap)
        if not self.current(d, self.on_decision) or d.seq in self.decisions or any(v not in (-1, 0, 1) for v in iotas):
            return
        self.decisions = {s: v for s, v in self.decisions.items() if s > d.seq - 8}
        self.decisions[d.seq] = d
        self.try_answer()

    def on_move(self, s):
        if s.phase != AnimatState.PHASE_MOVE or not self.current(s, self.on_move):
            return
        if self.answered and self.answered[0] == s.seq:
            self.publish(*self.answered[1:])  # a repeated request: the same answer again
        elif s.seq > 0 and not (self.answered and s.seq < self.answered[0]):
            self.request = s
            self.try_answer()

    def try_answer(self):
        s, g = self.request, self.grid
        d = self.decisions.get(s.seq - 1) if s else None
        if d is None or g is None or g.version != s.grid_version:
            return
        self.request = None
        if not (s.x < g.width and s.y < g.height):
            return  # a cell off the grid it refers to
        iota = {ObjectGrid.GRASS: 0, ObjectGrid.RESOURCE: d.iota_resource, ObjectGrid.STONE: d.iota_stone,
                ObjectGrid.WATER: d.iota_water, ObjectGrid.TRAP: d.iota_trap}
        land = landscape(g.width, g.height, [iota[c] for c in g.cells])
        x, y = next_cell(land, g.width, g.height, s.x, s.y, tie_draw(self.episode[1], s.step))
        out = ActivityLandscape(header=s.header, episode_id=s.episode_id, step=s.step, seq=s.seq,
                                grid_version=g.version, width=g.width, height=g.height, activity=land)
        answer = NextCell(header=s.header, episode_id=s.episode_id, step=s.step, seq=s.seq, x=x, y=y)
        self.answered = (s.seq, out, answer)
        self.publish(out, answer)

    def publish(self, land, answer):
        self.out["landscape"].publish(land)
        self.out["next_cell"].publish(answer)


def main():
    rclpy.init(args=sys.argv)
    signal.signal(signal.SIGTERM, lambda *_: rclpy.try_shutdown())
    node = Planner()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    rclpy.try_shutdown()


if __name__ == "__main__":
    main()

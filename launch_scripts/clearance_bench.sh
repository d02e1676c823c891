#!/usr/bin/env bash
# The clearance comparison of docs/planners.md: generates Moving AI maps and scenarios
# (seeds 2-4, not the planner comparison's), makes each map cell 12 x 12 costmap cells of
# 5 cm, inflates the obstacles as nav2's costmaps do (inscribed radius 0.22 m,
# inflation_radius 0.55, cost_scaling_factor 10), and runs `planner clearance`: both
# planners on the costmap read as costs and read as obstacles only, printing one summary
# line a map. A few minutes, most of it the shunting settles. Results to
# target/clearance-bench/.
#
#   launch_scripts/clearance_bench.sh [--no-build]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
[ "${1:-}" = --no-build ] || (cd "$root" && cargo build --release --quiet -p rc_suite --bin planner)
p="$root/target/release/planner"
out="$root/target/clearance-bench"
mkdir -p "$out"
"$p" generate --kind rooms --size 32 --room 8 --scenarios 10 --seed 2 --out "$out/rooms-32"
"$p" generate --kind random --size 48 --density 0.1 --scenarios 10 --seed 3 --out "$out/random-48"
"$p" generate --kind maze --size 31 --scenarios 10 --seed 4 --out "$out/maze-31"
for m in rooms-32 random-48 maze-31; do
    "$p" clearance --map "$out/$m.map" --scen "$out/$m.map.scen" --json "$out/$m.json" 2>/dev/null
done

#!/usr/bin/env bash
# The planner comparison of the README: generates Moving AI maps and scenarios (seed 1)
# and runs `planner bench` with both planners on each, printing one summary line a run:
# cold plans (settle and climb) and plans from other starts on the field kept for the
# same goal, and a replan after a 10 x 10 block appears on each path (warm for the
# shunting field); with each path's length against the optimum as planned, as
# `grid.shortcut` makes it (pulled taut within its route, then straightened within line
# of sight), and the best its route allows (within two cells of it). About a minute,
# most of it the shunting settles of the 1024 x 1024 map.
# With --held-out, instead: the shunting planner's path lengths on maps of seeds 2 and 3
# that the settings were not chosen on (random and rooms kinds, 30 scenarios each).
# Maps and JSON results go to target/planner-bench/.
#
#   launch_scripts/planner_bench.sh [--no-build] [--held-out]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build=1 held_out=0
for arg in "$@"; do
    case "$arg" in
    --no-build) build=0 ;;
    --held-out) held_out=1 ;;
    -h | --help)
        sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'
        exit 0
        ;;
    *) echo "planner_bench.sh: unknown argument $arg (--no-build, --held-out)" >&2; exit 2 ;;
    esac
done
[ "$build" = 0 ] || (cd "$root" && cargo build --release --quiet -p rc_suite --bin planner)
p="$root/target/release/planner"
out="$root/target/planner-bench"
mkdir -p "$out"
if [ "$held_out" = 1 ]; then
    mkdir -p "$out/held-out"
    for seed in 2 3; do
        for spec in "random 64 0.1 8" "random 128 0.1 8" "random 128 0.2 8" "rooms 64 0.1 8" \
            "rooms 128 0.1 16" "random 256 0.1 8"; do
            set -- $spec
            m="$out/held-out/$1-$2-density-$3-room-$4-seed-$seed"
            "$p" generate --kind "$1" --size "$2" --density "$3" --room "$4" --scenarios 30 \
                --seed "$seed" --out "$m" >/dev/null
            "$p" bench --map "$m.map" --scen "$m.map.scen" --planner shunting \
                --json "$m-shunting.json" 2>/dev/null
        done
    done
    exit 0
fi
# The RC map keeps the animat's moves (corners cut); the others follow the Moving AI rule.
"$p" generate --kind rc --scenarios 30 --cut-corners --out "$out/rc"
"$p" generate --kind random --size 64 --scenarios 20 --out "$out/random-64"
"$p" generate --kind random --size 128 --scenarios 50 --out "$out/random-128"
"$p" generate --kind maze --size 63 --scenarios 20 --out "$out/maze-63"
"$p" generate --kind rooms --size 64 --scenarios 20 --out "$out/rooms-64"
"$p" generate --kind random --size 256 --scenarios 5 --out "$out/random-256"
"$p" generate --kind rooms --size 256 --room 16 --scenarios 5 --out "$out/rooms-256"
"$p" generate --kind random --size 1024 --scenarios 3 --out "$out/random-1024"
for m in rc random-64 random-128 maze-63 rooms-64 random-256 rooms-256 random-1024; do
    for planner in shunting wavefront; do
        rule=()
        [ "$m" = rc ] && rule=(--cut-corners)
        "$p" bench --map "$out/$m.map" --scen "$out/$m.map.scen" --planner "$planner" \
            "${rule[@]}" --changed-map --json "$out/$m-$planner.json" 2>/dev/null
    done
done

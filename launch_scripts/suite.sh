#!/usr/bin/env bash
# Starts the river-crossing node suite on a machine without ROS 2.
#
#   launch_scripts/suite.sh [MODE] [OPTIONS] [-- EVOLVER ARGS...]
#
# MODE
#   demo     play the committed champion (launch_scripts/champion.json) on one instance
#            of maps 1, 2, 3 and the Fig. 5 map through the nodes, then stop (exit 0
#            when the four episodes are done)
#   evolve   evolve in process and show a champion episode through the nodes every few
#            windows (evolver_node evolve --eval local); add `-- --eval topics` to run
#            every episode through the nodes
#   nodes    start the world, decision and planner nodes only, until Ctrl-C (drive them
#            from your own client, or from another terminal with evolver_node)
#
# OPTIONS
#   --domain N      ROS_DOMAIN_ID (default: $ROS_DOMAIN_ID, else 0)
#   --ns /NAME      run every node in this namespace (topics become /NAME/world/...)
#   --groups N      start N worker groups (world, decision, planner) in NS/groups/g1 ...
#                   NS/groups/gN, all serving the one evolver (default 1: one group, in
#                   NS itself); the evolver also takes any group another host starts
#                   under NS/groups (see the README); evolve with `-- --eval topics` to
#                   play every episode on them
#   --planner P     the planner: shunting (default) or wavefront, both served by
#                   planner_node (-p method:=P) and also used by the evolver's own
#                   in-process episodes (-p config.planner:=P); or any other command
#                   that honours msgs/topics.json (ROS arguments are appended to it)
#   --record DIR    record every topic into the rosbag2 bag DIR (default: bags/<UTC date-time>)
#   --no-record     record nothing
#   --secure        DDS Security (SROS2): every node joins with its own enclave's
#                   credentials (/rc/world, /rc/decision, /rc/planner, /rc/evolver,
#                   /rc/recorder), and a participant without credentials can neither
#                   read nor write; the keystore is $ROS_SECURITY_KEYSTORE, else
#                   target/keystore, made by launch_scripts/keystore.sh when missing
#   --debug         use debug builds (default: release)
#   --no-build      do not run cargo build first
#   -h, --help      this text (as the first argument)
#
# Traffic stays on loopback unless ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET is set (see the
# README). Every process this script starts is stopped, by its id, on exit or Ctrl-C.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

mode=demo
case "${1:-}" in
    demo | evolve | nodes) mode=$1; shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
esac
domain="${ROS_DOMAIN_ID:-0}"
ns=""
groups=1
planner=""
record=default
profile=release
build=1
secure=0
while [ $# -gt 0 ]; do
    case "$1" in
        --domain) domain="${2:?--domain needs a value}"; shift 2 ;;
        --ns) ns="${2:?--ns needs a value}"; shift 2 ;;
        --groups) groups="${2:?--groups needs a number}"; shift 2 ;;
        --planner) planner="${2:?--planner needs a command}"; shift 2 ;;
        --record) record="${2:?--record needs a directory}"; shift 2 ;;
        --no-record) record=""; shift ;;
        --secure) secure=1; shift ;;
        --debug) profile=debug; shift ;;
        --no-build) build=0; shift ;;
        --) shift; break ;;
        *) echo "suite.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    esac
done
case "$domain" in
    '' | *[!0-9]*) echo "suite.sh: --domain $domain is not a number" >&2; exit 2 ;;
esac
case "$groups" in
    '' | *[!0-9]* | 0) echo "suite.sh: --groups $groups is not a number of groups (1 or more)" >&2; exit 2 ;;
esac
if [ -n "$ns" ] && [ "${ns#/}" = "$ns" ]; then
    echo "suite.sh: --ns $ns must start with /" >&2
    exit 2
fi

if [ "$build" = 1 ]; then
    . "$root/launch_scripts/need_openssl.sh"
    flag=""
    [ "$profile" = release ] && flag="--release"
    echo "== building the node binaries ($profile)"
    (cd "$root" && cargo build $flag --quiet --bins -p rc_suite)
fi
bin="$root/target/$profile"
for b in world_node decision_node planner_node evolver_node recorder_node; do
    [ -x "$bin/$b" ] || { echo "suite.sh: $bin/$b is missing (run without --no-build)" >&2; exit 1; }
done
method=""
case "${planner:-shunting}" in
    shunting | wavefront) method="${planner:-shunting}"; planner="$bin/planner_node --ros-args -p method:=$method" ;;
esac

export ROS_DOMAIN_ID="$domain"
# enclave KIND: the ROS arguments that give a node its credentials (none without --secure).
enclave() { :; }
if [ "$secure" = 1 ]; then
    export ROS_SECURITY_KEYSTORE="${ROS_SECURITY_KEYSTORE:-$root/target/keystore}"
    export ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce
    bash "$root/launch_scripts/keystore.sh" "$ROS_SECURITY_KEYSTORE" \
        /rc/world /rc/decision /rc/planner /rc/evolver /rc/recorder
    enclave() { echo "--ros-args --enclave /rc/$1"; }
fi
ros_args=()
[ -n "$ns" ] && ros_args=(--ros-args -r "__ns:=$ns")
# The process id keeps two suites started in the same second apart.
logs="$root/target/suite-logs/$(date +%Y%m%d-%H%M%S)-$$"
mkdir -p "$logs"

pids=()
recorder_pid=""
# Stops processes by id: TERM, then KILL after $1 tenths of a second.
stop_pids() {
    local tenths=$1; shift
    kill -TERM "$@" 2>/dev/null || true
    for pid in "$@"; do
        for _ in $(seq "$tenths"); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -KILL "$pid" 2>/dev/null || true
        wait "$pid" 2>/dev/null || true
    done
}
stop() {
    trap - INT TERM EXIT
    if [ ${#pids[@]} -gt 0 ]; then
        echo "== stopping ${pids[*]}"
        # The recorder first, while the nodes can still repair what it lacks (it
        # records until its readers are quiet, up to 5 s), then the rest.
        rest=()
        for pid in "${pids[@]}"; do [ "$pid" = "$recorder_pid" ] || rest+=("$pid"); done
        if [ -n "$recorder_pid" ]; then stop_pids 100 "$recorder_pid"; fi
        if [ ${#rest[@]} -gt 0 ]; then stop_pids 50 "${rest[@]}"; fi
    fi
}
trap 'stop; exit 130' INT
trap 'stop; exit 143' TERM
trap stop EXIT

start() {
    local label=$1; shift
    "$@" >"$logs/$label.log" 2>&1 &
    pids+=($!)
    echo "   $label: pid $! (log $logs/$label.log)"
}

[ "$record" = default ] && record="$root/bags/$(date -u +%Y%m%d-%H%M%S)"
evolver_ros=(--ros-args)
[ -n "$ns" ] && evolver_ros+=(-r "__ns:=$ns")
[ -n "$method" ] && evolver_ros+=(-p "config.planner:=$method")
[ "$secure" = 1 ] && evolver_ros+=(--enclave /rc/evolver)
echo "== starting the suite on domain $domain${ns:+ in namespace $ns}, planner ${method:-$planner}"
if [ -n "$record" ]; then
    # shellcheck disable=SC2046 # enclave's words are separate arguments
    start recorder "$bin/recorder_node" --ros-args -p "out:=$record" ${ns:+-r "__ns:=$ns"} $(enclave recorder)
    recorder_pid=${pids[-1]}
    # The evolver waits for the recorder too (it subscribes to the episode specs).
    evolver_ros+=(-p expect_nodes:=4)
fi
if [ "$groups" = 1 ]; then
    # shellcheck disable=SC2046 # enclave's words are separate arguments
    start world "$bin/world_node" "${ros_args[@]}" $(enclave world)
    # shellcheck disable=SC2046
    start decision "$bin/decision_node" "${ros_args[@]}" $(enclave decision)
    # shellcheck disable=SC2086,SC2046 # the planner command may carry its own arguments
    start planner $planner "${ros_args[@]}" $(enclave planner)
    p="${ns:-}"
else
    for k in $(seq "$groups"); do
        g="${ns:-}/groups/g$k"
        # shellcheck disable=SC2046 # enclave's words are separate arguments
        start "world-g$k" "$bin/world_node" --ros-args -r "__ns:=$g" $(enclave world)
        # shellcheck disable=SC2046
        start "decision-g$k" "$bin/decision_node" --ros-args -r "__ns:=$g" $(enclave decision)
        # shellcheck disable=SC2086,SC2046 # the planner command may carry its own arguments
        start "planner-g$k" $planner --ros-args -r "__ns:=$g" $(enclave planner)
    done
    evolver_ros+=(-p "groups:=[\"${ns:-}/groups/*\"]")
    echo "   $groups worker groups in ${ns:-}/groups/g1 ... ${ns:-}/groups/g$groups; the evolver serves every group under ${ns:-}/groups"
    p="${ns:-}/groups/g1"
fi
cat <<EOF
== where to look
   occupancy grid   $p/world/occupancy   (nav_msgs/msg/OccupancyGrid, frame map: Foxglove, RViz)
   animat, path     $p/world/animat      (visualization_msgs/msg/MarkerArray)
   landscape        $p/planner/landscape_grid (nav_msgs/msg/OccupancyGrid on a log scale: Foxglove, RViz)
                    $p/planner/landscape (rc_msgs/msg/ActivityLandscape, the exact values)
   plans on a map   $p/map + $p/planner/start + $p/goal_pose -> $p/plan (nav_msgs/msg/Path);
                    nav2's action $p/compute_path_to_pose
   results          $p/episode/result    (rc_msgs/msg/EpisodeResult)
   sim time         $p/clock             (rosgraph_msgs/msg/Clock)
   node logs        $logs/
EOF
if [ -n "$record" ]; then
    echo "   bag              $record (rosbag2 with MCAP: Foxglove, rosbags, ros2 bag)"
fi

evolver=("$bin/evolver_node")
case "$mode" in
    demo)
        echo "== demo: the committed champion on maps 1, 2, 3 and the Fig. 5 map"
        "${evolver[@]}" demo --genome "$root/launch_scripts/champion.json" --json "$logs/demo.jsonl" "$@" "${evolver_ros[@]}" \
            2>&1 | tee "$logs/evolver.log"
        status=${PIPESTATUS[0]}
        echo "== episodes: $logs/demo.jsonl"
        exit "$status"
        ;;
    evolve)
        echo "== evolving (Ctrl-C stops everything)"
        "${evolver[@]}" evolve "$@" "${evolver_ros[@]}" 2>&1 | tee "$logs/evolver.log"
        exit "${PIPESTATUS[0]}"
        ;;
    nodes)
        echo "== nodes running; Ctrl-C stops them"
        while true; do
            for pid in "${pids[@]}"; do
                kill -0 "$pid" 2>/dev/null || { echo "suite.sh: process $pid exited; see $logs" >&2; exit 1; }
            done
            sleep 1
        done
        ;;
esac

#!/usr/bin/env bash
# Runs the project's tests, in tiers (.config/nextest.toml picks each tier's tests;
# CONTRIBUTING.md has what each needs and how long it takes):
#
#   bash tests/run.sh          the full run: every tier, and what CI runs (the README's
#                              test command)
#   bash tests/run.sh quick    formatting, lints, docs, unit and in-process tests: no root,
#                              no Python, no network
#   bash tests/run.sh dds      node processes over DDS, judged by rclpy, Cyclone DDS,
#                              rosbags and mcap (installs them into a venv); the vendor check
#   bash tests/run.sh net      the tests that make network namespaces (root)
#
# The DDS and network tiers run inside a private network namespace when root may make
# one: DDS discovery multicasts, and in there it reaches nothing but the run's own
# loopback, whatever runs beside it. Without root they run on the host's loopback, each
# test on its own domain, and the namespace tests say that they are skipped.
set -euo pipefail
cd "$(dirname "$0")/.."

tier=${1:-full}
case $tier in
quick | dds | net | full) ;;
*)
    echo "usage: bash tests/run.sh [quick|dds|net|full]" >&2
    exit 2
    ;;
esac
start=$SECONDS
# Each stage's heading, with the time the run has taken so far.
stage() { echo "== [$((SECONDS - start)) s] $*"; }

# The figure tests draw labels with DejaVu Sans (Debian's fonts-dejavu-core).
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
if [ ! -f "$font" ]; then
    if [ "$(id -u)" != 0 ]; then
        echo "the figure tests need $font (Debian: sudo apt-get install fonts-dejavu-core)" >&2
        exit 1
    fi
    stage "installing fonts-dejavu-core (for $font)"
    apt-get update -qq && apt-get install -y -qq fonts-dejavu-core
fi

# OpenSSL for DDS Security, as the main command needs it too.
. launch_scripts/need_openssl.sh

if ! cargo nextest --version > /dev/null 2>&1; then
    stage "installing cargo-nextest"
    cargo install --locked cargo-nextest
fi

# Independent clients (rosbags, mcap, Cyclone DDS's Python binding, ROS 2 Jazzy's rclpy
# on Fast DDS) in a private venv, and rc_msgs (with nav2's ComputePathToPose and
# map_msgs' OccupancyGridUpdate) built for rclpy by ROS 2's own rosidl toolchain from the
# venv's wheels (and bond_core's bond), again whenever the definitions, the wheels or
# the script change.
py=target/py
ros=target/ros
export RC_PYTHON="$PWD/$py/bin/python" RC_ROS_MSGS="$PWD/$ros/install"
python_clients() {
    local stamp=$py/.requirements want
    if ! cmp -s tests/requirements.txt "$stamp" 2> /dev/null; then
        stage "installing tests/requirements.txt into $py"
        python3 -m venv "$py"
        "$py/bin/pip" install --quiet --disable-pip-version-check -r tests/requirements.txt
        cp tests/requirements.txt "$stamp"
    fi
    # ROS 2's own tools (ros2cli, launch, launch_ros), from the sources the repository
    # carries: built from a copy, as setuptools writes its build files beside the sources.
    want=$(cd tests/interop/ros2_tools && find . -type f -print0 | sort -z | xargs -0 sha256sum |
        cat - ../../requirements.txt | sha256sum)
    if [ "$(cat "$py/.ros2_tools" 2> /dev/null)" != "$want" ]; then
        stage "installing ROS 2's tools (tests/interop/ros2_tools) into $py"
        rm -rf target/ros2_tools
        cp -r tests/interop/ros2_tools target/ros2_tools
        "$py/bin/pip" install --quiet --disable-pip-version-check --no-deps --no-build-isolation \
            target/ros2_tools/rosidl_runtime_py target/ros2_tools/ros2cli/*/ \
            target/ros2_tools/launch/*/ target/ros2_tools/launch_ros/*/
        echo "$want" > "$py/.ros2_tools"
    fi
    want=$(cat msgs/rc_msgs/package.xml msgs/rc_msgs/CMakeLists.txt msgs/rc_msgs/msg/*.msg \
        msgs/std/nav2_msgs/action/*.action msgs/std/map_msgs/msg/*.msg msgs/std/bond/msg/*.msg \
        msgs/std/tf2_msgs/msg/*.msg tests/interop/ros2_tools/rcl_interfaces/*/srv/*.srv \
        tests/requirements.txt \
        tests/interop/build_ros_msgs.sh |
        sha256sum)
    if [ "$(cat "$ros/.stamp" 2> /dev/null)" != "$want" ]; then
        stage "building rc_msgs and nav2_msgs with rosidl into $ros/install"
        rm -rf "$ros/install"
        bash tests/interop/build_ros_msgs.sh "$py" "$ros/build" "$ros/install"
        echo "$want" > "$ros/.stamp"
    fi
}

# Runs "$@" (a function of this script) in the background, its output into a log that
# is printed when it is awaited; `awaited NAME` fails when the job failed.
declare -A bg_pids
beside() {
    local name=$1
    shift
    mkdir -p target/run-logs
    stage "$name: started beside what follows (target/run-logs/$name.log)"
    ("$@") > "target/run-logs/$name.log" 2>&1 &
    bg_pids[$name]=$!
}
awaited() {
    local name=$1 rc=0
    wait "${bg_pids[$name]}" || rc=$?
    unset 'bg_pids[$name]'
    stage "$name: done (exit $rc)"
    cat "target/run-logs/$name.log"
    return $rc
}
# A run that stops early stops what it started beside it too, by id (with the job's
# own children: pip, rosidl, cargo).
stop_beside() {
    local p
    for p in "${bg_pids[@]}"; do
        pkill -P "$p" 2> /dev/null || true
        kill "$p" 2> /dev/null || true
    done
}
trap stop_beside EXIT

lints() {
    stage "cargo fmt --check"
    cargo fmt --all -- --check
    # In the tests' target directory, whose build scripts and proc-macros they reuse (a
    # directory of their own cost a second build of those: 177 s of CPU for clippy
    # against 126). The tests run without cargo (below), so the lock is the lints' alone.
    stage "cargo clippy"
    cargo clippy --workspace --all-targets --locked -- -D warnings
    stage "cargo doc"
    RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet
}

# Builds what the tests run: the test binaries and, for the packages' integration tests,
# every binary of the workspace, in one build (a separate `cargo build --bins` resolves
# features without the dev-dependencies and would build the shared crates twice). It
# writes down what it built, so that the tests run from that without calling cargo.
reuse=target/nextest-reuse
build_tests() {
    stage "cargo nextest: building the tests and the binaries"
    mkdir -p "$reuse"
    cargo nextest list --workspace --locked --cargo-quiet --list-type binaries-only \
        --message-format json > "$reuse/binaries.json"
    cargo metadata --format-version 1 --locked --no-deps > "$reuse/cargo-metadata.json"
}

# colcon (docs/colcon.md): rc_msgs and rc_suite built and installed into target/colcon as a
# ROS 2 user builds them (`colcon build --cargo-args --release`), with rc_suite's build
# directory linked to target/, so that its cargo build is target/release's: the release
# planner node the nav2 tests drive (nav2 users run that one) is this build's. At a lower
# priority when beside the tests, which come first. Then the tests that use the install.
colcon_ws=target/colcon
export RC_COLCON_INSTALL="$PWD/$colcon_ws/install"
colcon_build() {
    stage "colcon build --cargo-args --release (rc_msgs and rc_suite into $colcon_ws/install)"
    local venv=$PWD/$py
    mkdir -p "$colcon_ws/build"
    ln -sfn "$PWD/target" "$colcon_ws/build/rc_suite"
    # Each package's output goes to its log; on a failure, the end of it.
    (cd "$colcon_ws" && PATH="$venv/bin:$PATH" AMENT_PREFIX_PATH="$venv" CMAKE_PREFIX_PATH="$venv" \
        nice -n 10 colcon --log-base log build --base-paths ../.. --event-handlers console_direct- \
        --cargo-args --release --locked \
        --cmake-args -DPython3_EXECUTABLE="$venv/bin/python" -DBUILD_TESTING=OFF) || {
        tail -n 40 "$colcon_ws"/log/latest_build/*/stdout_stderr.log >&2
        return 1
    }
}
after_colcon='binary_id(rc_suite_tests::nav2) | binary_id(rc_suite_tests::colcon) | binary_id(rc_suite_tests::launch)'

# Runs nextest with profile $1 (and a filter expression $2, if given), in a private
# network namespace when one can be made.
tests() {
    local profile=$1
    stage "cargo nextest ($profile${2:+: $2})"
    local run=(cargo nextest run --binaries-metadata "$reuse/binaries.json"
        --cargo-metadata "$reuse/cargo-metadata.json" --profile "$profile" ${2:+-E "$2"})
    if [ "$profile" = quick ]; then
        "${run[@]}"
        return
    fi
    if unshare -n true 2> /dev/null; then
        unshare -n sh -c 'ip link set lo up && ip link set lo multicast on && exec "$@"' sh "${run[@]}"
    else
        stage "(no private network namespace without root: the DDS tests run on the host's loopback, each on its own domain)"
        "${run[@]}"
    fi
}

doctests() {
    stage "cargo test --doc"
    cargo test --workspace --locked --doc --quiet
}

case $tier in
quick)
    lints
    build_tests
    tests quick
    doctests
    ;;
dds)
    python_clients
    # The vendored crates' registry releases, for tests/suite/vendor.rs (run offline).
    bash vendor/vendor.sh fetch
    build_tests
    colcon_build
    tests dds
    ;;
net)
    python_clients
    build_tests
    tests net
    ;;
full)
    # What can run at once runs at once: the Python clients install while the tests
    # build, and the lints run beside the tests, which hold to their bounds under load
    # (the DDS tier passes beside a two-process CPU hog: tests/beside_a_hog.sh).
    beside python python_clients
    bash vendor/vendor.sh fetch
    build_tests
    awaited python
    beside lints lints
    beside colcon colcon_build
    tests default "not ($after_colcon)"
    awaited colcon
    tests default "$after_colcon"
    doctests
    awaited lints
    ;;
esac
echo "== tests/run.sh $tier: passed in $((SECONDS - start)) s"

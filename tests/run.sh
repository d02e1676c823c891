#!/usr/bin/env bash
# Runs every test of the project: formatting, lints, and every crate's tests (unit,
# integration and command-line). This is the README's test command and what CI runs.
# Suite-level tests start several node processes talking over DDS on loopback.
set -euo pipefail
cd "$(dirname "$0")/.."

# The figure tests draw labels with DejaVu Sans (Debian's fonts-dejavu-core).
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
if [ ! -f "$font" ]; then
    echo "== installing fonts-dejavu-core (for $font)"
    apt-get update -qq && apt-get install -y -qq fonts-dejavu-core
fi

# OpenSSL for DDS Security, as the main command needs it too.
. launch_scripts/need_openssl.sh

# Independent clients (rosbags, mcap, Cyclone DDS's Python binding, ROS 2 Jazzy's rclpy on
# Fast DDS) in a private venv.
py=target/py
stamp="$py/.requirements"
if ! cmp -s tests/requirements.txt "$stamp" 2>/dev/null; then
    echo "== installing tests/requirements.txt into $py"
    python3 -m venv "$py"
    "$py/bin/pip" install --quiet --disable-pip-version-check -r tests/requirements.txt
    cp tests/requirements.txt "$stamp"
fi
export RC_PYTHON="$PWD/$py/bin/python"

# rc_msgs (and nav2's ComputePathToPose, map_msgs' OccupancyGridUpdate) for rclpy, built by
# ROS 2's own rosidl toolchain from the venv's wheels, again whenever the definitions, the
# wheels or the script change.
ros=target/ros
want=$(cat msgs/rc_msgs/package.xml msgs/rc_msgs/CMakeLists.txt msgs/rc_msgs/msg/*.msg \
    msgs/std/nav2_msgs/action/*.action msgs/std/map_msgs/msg/*.msg tests/requirements.txt \
    tests/interop/build_ros_msgs.sh |
    sha256sum)
if [ "$(cat "$ros/.stamp" 2>/dev/null)" != "$want" ]; then
    echo "== building rc_msgs and nav2_msgs with rosidl into $ros/install"
    rm -rf "$ros/install"
    bash tests/interop/build_ros_msgs.sh "$py" "$ros/build" "$ros/install"
    echo "$want" > "$ros/.stamp"
fi
export RC_ROS_MSGS="$PWD/$ros/install"

# The vendored crates' registry releases, for tests/suite/vendor.rs (run offline below).
bash vendor/vendor.sh fetch

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy"
cargo clippy --workspace --all-targets --locked -- -D warnings
echo "== cargo doc"
RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps --locked --quiet
echo "== cargo test"
# Build first, then run inside a private network namespace: DDS discovery multicasts,
# and in there it reaches nothing but this run's own loopback (with multicast on, so
# that participants find each other), whatever runs beside it.
cargo build --workspace --bins --locked --quiet
cargo test --workspace --locked --no-run --quiet
if unshare -n true 2>/dev/null; then
    unshare -n sh -c 'ip link set lo up && ip link set lo multicast on && exec cargo test --workspace --locked --offline'
else
    echo "== (no private network namespace without root: the DDS tests run on the host's loopback, each on its own domain)"
    cargo test --workspace --locked --offline
fi


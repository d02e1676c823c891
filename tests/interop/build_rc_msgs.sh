#!/usr/bin/env bash
# Builds msgs/rc_msgs with ROS 2's own rosidl toolchain, from the PyPI wheels in a venv, the
# way a colcon workspace builds it (CMake: configure, build, install), so that rclpy can use
# the suite's own types. tests/run.sh calls it; the rclpy tests read the result.
#
#   tests/interop/build_rc_msgs.sh VENV BUILD_DIR INSTALL_DIR
set -euo pipefail
venv=$(cd "$1" && pwd)
build=$2
install=$3
root="$(cd "$(dirname "$0")/../.." && pwd)"
py="$venv/bin/python"
export PATH="$venv/bin:$PATH" AMENT_PREFIX_PATH="$venv"

# The wheels' CMake files name the include directories of the machine that built them
# (/opt/python/cp311-cp311/...): point them at this machine's Python headers and the venv's
# numpy. Idempotent.
inc=$("$py" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
npy=$("$py" -c 'import numpy; print(numpy.get_include())')
if [ ! -f "$inc/Python.h" ]; then
    echo "build_rc_msgs.sh: no Python.h in $inc (install the Python development headers)" >&2
    exit 1
fi
{ grep -rlZ '/opt/python/cp' "$venv/share" --include='*.cmake' || true; } | xargs -0 -r sed -i \
    -e "s#/opt/python/cp[0-9]*-cp[0-9]*/include/python3\.[0-9]*#$inc#g" \
    -e "s#/opt/python/cp[0-9]*-cp[0-9]*/lib/python3\.[0-9]*/site-packages/numpy/_core/include#$npy#g"

mkdir -p "$(dirname "$build")"
rm -rf "$build"
cmake -S "$root/msgs/rc_msgs" -B "$build" -DCMAKE_INSTALL_PREFIX="$install" \
    -DCMAKE_PREFIX_PATH="$venv" -DPython3_EXECUTABLE="$py" -DBUILD_TESTING=OFF >"$build.log" 2>&1 ||
    { tail -30 "$build.log" >&2; exit 1; }
cmake --build "$build" -j"$(nproc)" >>"$build.log" 2>&1 || { tail -30 "$build.log" >&2; exit 1; }
cmake --install "$build" >>"$build.log" 2>&1 || { tail -30 "$build.log" >&2; exit 1; }

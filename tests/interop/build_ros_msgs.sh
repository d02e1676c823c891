#!/usr/bin/env bash
# Builds msgs/rc_msgs with ROS 2's own rosidl toolchain, from the PyPI wheels in a venv, the
# way a colcon workspace builds it (CMake: configure, build, install), so that rclpy can use
# the suite's own types; a minimal nav2_msgs (the planner's two actions, from
# msgs/std/nav2_msgs), for rclpy's ActionClient; a minimal map_msgs (only
# OccupancyGridUpdate); bond_core's bond; a minimal tf2_msgs (only TFMessage); and
# composition_interfaces, which launch_ros imports.
# tests/run.sh calls it; the rclpy tests read the result.
#
#   tests/interop/build_ros_msgs.sh VENV BUILD_DIR INSTALL_DIR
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
    echo "build_ros_msgs.sh: no Python.h in $inc (install the Python development headers)" >&2
    exit 1
fi
{ grep -rlZ '/opt/python/cp' "$venv/share" --include='*.cmake' || true; } | xargs -0 -r sed -i \
    -e "s#/opt/python/cp[0-9]*-cp[0-9]*/include/python3\.[0-9]*#$inc#g" \
    -e "s#/opt/python/cp[0-9]*-cp[0-9]*/lib/python3\.[0-9]*/site-packages/numpy/_core/include#$npy#g"

mkdir -p "$build"
log="$build/build.log"
: >"$log"

# One package: configure, build and install it into $install (which later packages find).
package() {
    local name=$1 src=$2
    rm -rf "$build/$name"
    { cmake -S "$src" -B "$build/$name" -DCMAKE_INSTALL_PREFIX="$install" \
        -DCMAKE_PREFIX_PATH="$install;$venv" -DPython3_EXECUTABLE="$py" -DBUILD_TESTING=OFF &&
        cmake --build "$build/$name" -j"$(nproc)" &&
        cmake --install "$build/$name"; } >>"$log" 2>&1 ||
        { tail -30 "$log" >&2; echo "build_ros_msgs.sh: $name failed (log: $log)" >&2; exit 1; }
}

package rc_msgs "$root/msgs/rc_msgs"

# A package of standard interfaces made of the suite's copies of their definitions
# (msgs/std/NAME/..., or those of the ROS 2 tools' sources in tests/interop/ros2_tools),
# under the standard package's name and dependencies:
#   interfaces NAME VERSION LICENSE DESCRIPTION "DEPENDENCIES" FILE...
interfaces() {
    local name=$1 version=$2 license=$3 description=$4 deps=$5 src="$build/$1_src" d f from
    shift 5
    from=$root/msgs/std/$name
    [ -d "$from" ] || from=$(echo "$root"/tests/interop/ros2_tools/*/"$name")
    rm -rf "$src"
    for f in "$@"; do
        mkdir -p "$src/$(dirname "$f")"
        cp "$from/$f" "$src/$f"
    done
    {
        printf '<?xml version="1.0"?>\n<package format="3">\n  <name>%s</name>\n' "$name"
        printf '  <version>%s</version>\n  <description>%s</description>\n' "$version" "$description"
        printf '  <maintainer email="maintainers@river-crossing.invalid">river-crossing maintainers</maintainer>\n'
        printf '  <license>%s</license>\n' "$license"
        printf '  <buildtool_depend>ament_cmake</buildtool_depend>\n'
        printf '  <buildtool_depend>rosidl_default_generators</buildtool_depend>\n'
        for d in $deps; do printf '  <depend>%s</depend>\n' "$d"; done
        printf '  <exec_depend>rosidl_default_runtime</exec_depend>\n'
        printf '  <member_of_group>rosidl_interface_packages</member_of_group>\n'
        printf '  <export><build_type>ament_cmake</build_type></export>\n</package>\n'
    } >"$src/package.xml"
    {
        printf 'cmake_minimum_required(VERSION 3.8)\nproject(%s)\n' "$name"
        printf 'find_package(ament_cmake REQUIRED)\nfind_package(rosidl_default_generators REQUIRED)\n'
        for d in $deps; do printf 'find_package(%s REQUIRED)\n' "$d"; done
        printf 'rosidl_generate_interfaces(${PROJECT_NAME}\n'
        for f in "$@"; do printf '  "%s"\n' "$f"; done
        printf '  DEPENDENCIES %s\n)\nament_package()\n' "$deps"
    } >"$src/CMakeLists.txt"
    package "$name" "$src"
}

# nav2's planner actions, for rclpy's ActionClient.
interfaces nav2_msgs 1.3.0 Apache-2.0 "nav2's ComputePathToPose and ComputePathThroughPoses actions, for the suite's rclpy tests." \
    "builtin_interfaces geometry_msgs nav_msgs action_msgs" action/ComputePathToPose.action action/ComputePathThroughPoses.action
# What nav2's costmaps publish on costmap_updates (the suite's map_updates).
interfaces map_msgs 2.4.1 BSD-3-Clause "map_msgs' OccupancyGridUpdate alone, for the suite's rclpy clients." \
    std_msgs msg/OccupancyGridUpdate.msg
# What bondpy (tests/interop/bond_core/) imports, as nav2's lifecycle manager watches its
# servers.
interfaces bond 4.0.0 BSD-3-Clause "bond_core's messages, for the suite's rclpy lifecycle manager." \
    std_msgs msg/Constants.msg msg/Status.msg
# What /tf and /tf_static carry, for the rclpy TF broadcaster.
interfaces tf2_msgs 0.36.4 BSD-3-Clause "tf2_msgs' TFMessage alone, for the suite's rclpy TF broadcaster." \
    geometry_msgs msg/TFMessage.msg
# What launch_ros imports (for its composable-node actions), for `ros2 launch`.
interfaces composition_interfaces 2.0.2 Apache-2.0 "rcl_interfaces' composition_interfaces, for ros2launch." \
    rcl_interfaces srv/ListNodes.srv srv/LoadNode.srv srv/UnloadNode.srv

#!/usr/bin/env bash
# Builds msgs/rc_msgs with ROS 2's own rosidl toolchain, from the PyPI wheels in a venv, the
# way a colcon workspace builds it (CMake: configure, build, install), so that rclpy can use
# the suite's own types; a minimal nav2_msgs (only ComputePathToPose, from
# msgs/std/nav2_msgs), for rclpy's ActionClient; a minimal map_msgs (only
# OccupancyGridUpdate); bond_core's bond; and a minimal tf2_msgs (only TFMessage).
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

# nav2_msgs with ComputePathToPose alone: the suite's copy of nav2's definition, in a
# package of nav2's name and dependencies.
nav2="$build/nav2_msgs_src"
rm -rf "$nav2"
mkdir -p "$nav2/action"
cp "$root/msgs/std/nav2_msgs/action/ComputePathToPose.action" "$nav2/action/"
cat >"$nav2/package.xml" <<'XML'
<?xml version="1.0"?>
<package format="3">
  <name>nav2_msgs</name>
  <version>1.3.0</version>
  <description>nav2's ComputePathToPose action alone, for the suite's rclpy tests.</description>
  <maintainer email="maintainers@river-crossing.invalid">river-crossing maintainers</maintainer>
  <license>Apache-2.0</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>builtin_interfaces</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>action_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export><build_type>ament_cmake</build_type></export>
</package>
XML
cat >"$nav2/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.8)
project(nav2_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(action_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "action/ComputePathToPose.action"
  DEPENDENCIES builtin_interfaces geometry_msgs nav_msgs action_msgs
)
ament_package()
CMAKE
package nav2_msgs "$nav2"

# map_msgs with OccupancyGridUpdate alone (nav2's costmaps publish it on map_updates): the
# suite's copy of the definition, for the rclpy map-update benchmark.
map="$build/map_msgs_src"
rm -rf "$map"
mkdir -p "$map/msg"
cp "$root/msgs/std/map_msgs/msg/OccupancyGridUpdate.msg" "$map/msg/"
cat >"$map/package.xml" <<'XML'
<?xml version="1.0"?>
<package format="3">
  <name>map_msgs</name>
  <version>2.4.1</version>
  <description>map_msgs' OccupancyGridUpdate alone, for the suite's rclpy clients.</description>
  <maintainer email="maintainers@river-crossing.invalid">river-crossing maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export><build_type>ament_cmake</build_type></export>
</package>
XML
cat >"$map/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.8)
project(map_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/OccupancyGridUpdate.msg"
  DEPENDENCIES std_msgs
)
ament_package()
CMAKE
package map_msgs "$map"

# bond (bond_core), with its Status and Constants: what bondpy (tests/interop/bond_core/)
# imports, as nav2's lifecycle manager watches its servers.
bond="$build/bond_src"
rm -rf "$bond"
mkdir -p "$bond/msg"
cp "$root/msgs/std/bond/msg/Status.msg" "$root/msgs/std/bond/msg/Constants.msg" "$bond/msg/"
cat >"$bond/package.xml" <<'XML'
<?xml version="1.0"?>
<package format="3">
  <name>bond</name>
  <version>4.0.0</version>
  <description>bond_core's messages, for the suite's rclpy lifecycle manager.</description>
  <maintainer email="maintainers@river-crossing.invalid">river-crossing maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>std_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export><build_type>ament_cmake</build_type></export>
</package>
XML
cat >"$bond/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.8)
project(bond)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Constants.msg"
  "msg/Status.msg"
  DEPENDENCIES std_msgs
)
ament_package()
CMAKE
package bond "$bond"

# tf2_msgs with TFMessage alone: what /tf and /tf_static carry, for the rclpy TF
# broadcaster.
tf2="$build/tf2_msgs_src"
rm -rf "$tf2"
mkdir -p "$tf2/msg"
cp "$root/msgs/std/tf2_msgs/msg/TFMessage.msg" "$tf2/msg/"
cat >"$tf2/package.xml" <<'XML'
<?xml version="1.0"?>
<package format="3">
  <name>tf2_msgs</name>
  <version>0.36.4</version>
  <description>tf2_msgs' TFMessage alone, for the suite's rclpy TF broadcaster.</description>
  <maintainer email="maintainers@river-crossing.invalid">river-crossing maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>ament_cmake</buildtool_depend>
  <buildtool_depend>rosidl_default_generators</buildtool_depend>
  <depend>geometry_msgs</depend>
  <exec_depend>rosidl_default_runtime</exec_depend>
  <member_of_group>rosidl_interface_packages</member_of_group>
  <export><build_type>ament_cmake</build_type></export>
</package>
XML
cat >"$tf2/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.8)
project(tf2_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TFMessage.msg"
  DEPENDENCIES geometry_msgs
)
ament_package()
CMAKE
package tf2_msgs "$tf2"

#!/usr/bin/env bash
# Rebuilds this directory's copies of ROS 2's pure-Python tools from git clones of their
# repositories, at the commits pinned below (each its jazzy release tag), leaving out
# their tests and the packages the suite's tests do not run. No registry serves these
# packages, so the repository carries them; tests/run.sh installs them into its venv.
#
#   tests/interop/ros2_tools/fetch.sh CLONES_DIR
#
# CLONES_DIR holds one clone per repository, named as below (ros2cli, launch, ...).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
clones=$1

# repository tag commit paths... (rcl_interfaces: composition_interfaces' services, which
# launch_ros imports; tests/interop/build_ros_msgs.sh builds them with rosidl)
pins=(
    "ros2cli 0.32.2 de6cd27284937044d8dff47a617581c28865210c ros2cli ros2action ros2interface ros2lifecycle ros2node ros2param ros2pkg ros2run ros2service ros2topic"
    "launch 3.4.3 09403fcebedb68dd259e9ab6b35bd8712b6596ec launch launch_xml launch_yaml"
    "launch_ros 0.26.6 62c56e53e86812023697fe330c83d327f54e7b18 launch_ros ros2launch"
    "rosidl_runtime_py 0.13.1 df2361f64ecb85f65f4bf22e804424e0f1ac4197 package.xml setup.py resource rosidl_runtime_py"
    "rcl_interfaces 2.0.2 003987ecb81a32802ab27dd6d325b8c6b8b813cc composition_interfaces/srv"
)
for pin in "${pins[@]}"; do
    read -r repo tag commit paths <<<"$pin"
    got=$(git -C "$clones/$repo" rev-parse "$tag^{commit}")
    if [ "$got" != "$commit" ]; then
        echo "fetch.sh: $repo's $tag is $got, not the pinned $commit" >&2
        exit 1
    fi
    rm -rf "${here:?}/$repo"
    mkdir -p "$here/$repo"
    # shellcheck disable=SC2086 # the paths are words
    git -C "$clones/$repo" archive "$commit" LICENSE $paths | tar -x -C "$here/$repo"
    find "$here/$repo" -type d -name test -prune -exec rm -rf {} +
    find "$here/$repo" -name '.*' -prune -exec rm -rf {} +
done

<!--
  The river-crossing suite for machines with ROS 2 (Jazzy or later):

    ros2 launch launch_scripts/suite.launch.xml bin:=$PWD/target/release
    ros2 launch launch_scripts/suite.launch.xml bin:=$PWD/target/release namespace:=/rc1 evolver:=evolve
    ros2 launch launch_scripts/suite.launch.xml bin:=$PWD/target/release method:=wavefront

  More worker groups: launch_scripts/group.launch.xml once per group, and groups:= here
  (the evolver's `groups` parameter, e.g. [/groups/*]).

  Build the binaries first (cargo build, release profile, all bins). They are plain
  executables on ros2-client (no rclcpp), so they are started with executable actions,
  each with its ROS arguments. Domain: ROS_DOMAIN_ID as usual. They stay on loopback
  unless ROS_AUTOMATIC_DISCOVERY_RANGE is SUBNET or SYSTEM_DEFAULT (see the README).
-->
<launch>
  <arg name="bin" default="target/release" description="directory of the node binaries"/>
  <arg name="namespace" default="/" description="namespace of every node"/>
  <arg name="planner" default="$(var bin)/planner_node" description="planner executable (any that honours msgs/topics.json)"/>
  <arg name="method" default="shunting" description="shunting or wavefront: the planner node's method and the evolver's own episodes"/>
  <arg name="evolver" default="demo --genome launch_scripts/champion.json" description="evolver_node subcommand and its options"/>
  <arg name="groups" default="[]" description="the evolver's worker groups: namespaces, or NS/* for every group under NS ([]: its own namespace)"/>

  <executable cmd="$(var bin)/world_node --ros-args -r __ns:=$(var namespace)" name="world" output="screen"/>
  <executable cmd="$(var bin)/decision_node --ros-args -r __ns:=$(var namespace)" name="decision" output="screen"/>
  <executable cmd="$(var planner) --ros-args -r __ns:=$(var namespace) -p method:=$(var method)" name="planner" output="screen"/>
  <executable cmd="$(var bin)/evolver_node $(var evolver) --ros-args -r __ns:=$(var namespace) -p config.planner:=$(var method) -p groups:=$(var groups)" name="evolver" output="screen"/>
</launch>

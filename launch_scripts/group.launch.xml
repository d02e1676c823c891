<!--
  One worker group of the river-crossing suite (world, decision and planner nodes in a
  namespace of their own), for an evolver that serves several groups:

    ros2 launch launch_scripts/group.launch.xml namespace:=/groups/g1
    ros2 launch launch_scripts/group.launch.xml namespace:=/groups/g2
    ros2 launch launch_scripts/suite.launch.xml groups:='[/groups/*]' evolver:=evolve eval:=topics

  (the evolver plays every episode over topics, on the groups; see the README).

  Launch it once per group, on this host or another (the same ROS_DOMAIN_ID, and
  ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET or ROS_STATIC_PEERS on both sides: see the README).
-->
<launch>
  <arg name="bin" default="$(dirname)/../target/release" description="directory of the node binaries"/>
  <arg name="namespace" default="/groups/g1" description="the group's namespace"/>
  <arg name="planner" default="$(var bin)/planner_node" description="planner executable (any that honours msgs/topics.json)"/>
  <arg name="method" default="shunting" description="shunting or wavefront: the planner node's method"/>

  <executable cmd="$(var bin)/world_node --ros-args -r __ns:=$(var namespace)" name="world" output="screen"/>
  <executable cmd="$(var bin)/decision_node --ros-args -r __ns:=$(var namespace)" name="decision" output="screen"/>
  <executable cmd="$(var planner) --ros-args -r __ns:=$(var namespace) -p method:=$(var method)" name="planner" output="screen"/>
</launch>

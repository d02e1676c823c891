<!--
  One worker group of the river-crossing suite (world, decision and planner nodes in a
  namespace of their own), for an evolver that serves several groups:

    ros2 launch rc_suite group.launch.xml namespace:=/groups/g1
    ros2 launch rc_suite group.launch.xml namespace:=/groups/g2
    ros2 launch rc_suite suite.launch.xml groups:='[/groups/*]' evolver:=evolve eval:=topics

  (the evolver plays every episode over topics, on the groups; see the README).

  Launch it once per group, on this host or another (the same ROS_DOMAIN_ID, and
  ROS_AUTOMATIC_DISCOVERY_RANGE=SUBNET or ROS_STATIC_PEERS on both sides: see the README).
-->
<launch>
  <arg name="namespace" default="/groups/g1" description="the group's namespace"/>
  <arg name="planner" default="$(find-pkg-prefix rc_suite)/lib/rc_suite/planner_node" description="planner executable (any that honours msgs/topics.json)"/>
  <arg name="method" default="shunting" description="shunting or wavefront: the planner node's method"/>

  <node pkg="rc_suite" exec="world_node" namespace="$(var namespace)" output="screen"/>
  <node pkg="rc_suite" exec="decision_node" namespace="$(var namespace)" output="screen"/>
  <executable cmd="$(var planner) --ros-args -r __ns:=$(var namespace) -p method:=$(var method)" name="planner" output="screen"/>
</launch>

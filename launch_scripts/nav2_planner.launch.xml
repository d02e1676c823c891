<!--
  The shunting planner in the place of nav2's planner_server (docs/nav2.md), for machines
  with ROS 2 and nav2:

    ros2 launch rc_suite nav2_planner.launch.xml

  It starts planner_node under planner_server's name with launch_scripts/nav2_params.yaml
  (a managed node, for nav2's lifecycle_manager; list planner_server among the manager's
  node_names as for nav2's own), reading nav2's global costmap from
  global_costmap/costmap and its updates from global_costmap/costmap_updates. nav2's
  planner_server hosts that costmap itself; this node does not, so run a costmap beside
  it (nav2_costmap_2d's standalone node under the name global_costmap, or your own).
  Build and install the suite with colcon first (docs/colcon.md).
-->
<launch>
  <arg name="params_file" default="$(dirname)/nav2_params.yaml" description="the planner_server section, nav2's layout"/>
  <node pkg="rc_suite" exec="planner_node" name="planner_server" ros_args="--params-file $(var params_file) -r map:=global_costmap/costmap -r map_updates:=global_costmap/costmap_updates" output="screen"/>
</launch>

# The planner node in the place of nav2's planner_server (docs/nav2.md): nav2's own
# layout for that server's section, so a nav2 params file takes it in place of its
# planner_server section. Start it under nav2's name:
#
#   planner_node --ros-args -r __node:=planner_server --params-file launch_scripts/nav2_params.yaml
#
# Every value here is tested (tests/suite/nav2.rs); `planner_node --print-parameters`
# lists every parameter with what it means.
planner_server:
  ros__parameters:
    # nav2's lifecycle_manager brings it up (configure, activate) and keeps a bond.
    managed: true
    bond_heartbeat_period: 0.1
    # nav2's global costmap's frames: the robot's pose for use_start false is
    # map -> base_link from /tf and /tf_static.
    global_frame: map
    robot_base_frame: base_link
    transform_tolerance: 0.3
    # The map is nav2's global costmap (the launch file remaps map to
    # global_costmap/costmap): 99 and 100 obstacles, 1-98 costs that keep paths off walls.
    grid:
      costmap: true
    expected_planner_frequency: 20.0
    planner_plugins: ["GridBased"]
    GridBased:
      plugin: "rc_planner::Shunting"
      tolerance: 0.5
      allow_unknown: true

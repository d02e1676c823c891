<!--
  The river-crossing suite for machines with ROS 2 (Jazzy or later), once colcon has built
  and installed it (docs/colcon.md) and its setup script is sourced:

    ros2 launch rc_suite suite.launch.xml
    ros2 launch rc_suite suite.launch.xml evolver:=evolve seed:=3
    ros2 launch rc_suite suite.launch.xml evolver:=evolve eval:=topics method:=wavefront namespace:=/rc1

  (or `ros2 launch launch_scripts/suite.launch.xml` from the repository, the same file).

  The demo plays the genome on maps 1, 2, 3 and the Fig. 5 map and the launch ends when it
  is done; an evolution ends at its criterion or at max_tournaments. Either writes its
  JSON (the demo's episodes, one a line; the run's result) to `json`, by default in the
  launch's log directory. `ros2 launch -s FILE` lists the arguments.

  More worker groups: launch_scripts/group.launch.xml once per group, and groups:= here
  (the evolver's `groups` parameter, e.g. [/groups/*]), with evolver:=evolve eval:=topics.

  The nodes are executables on ros2-client (no rclcpp) in the package rc_suite, started
  as ROS nodes; `planner` is any command, started as it is given. Domain: ROS_DOMAIN_ID as
  usual. They stay on loopback unless ROS_AUTOMATIC_DISCOVERY_RANGE is SUBNET or
  SYSTEM_DEFAULT (see the README). The defaults of seed, eval and max_tournaments are the
  evolver node's own (tests/suite/launch.rs compares them).
-->
<launch>
  <arg name="namespace" default="/" description="namespace of every node"/>
  <arg name="planner" default="$(find-pkg-prefix rc_suite)/lib/rc_suite/planner_node" description="planner executable (any that honours msgs/topics.json)"/>
  <arg name="method" default="shunting" description="shunting or wavefront: the planner node's method and the evolver's own episodes"/>
  <arg name="evolver" default="demo" description="demo (play the genome through the nodes) or evolve"/>
  <arg name="genome" default="$(dirname)/champion.json" description="demo: the genome to play (JSON)"/>
  <arg name="seed" default="1" description="demo: the maps' instances; evolve: the run's seed"/>
  <arg name="eval" default="local" description="evolve: local (episodes in process, champions through the nodes) or topics (every episode through the nodes)"/>
  <arg name="max_tournaments" default="500000" description="evolve: stop after this many tournaments (or at the criterion)"/>
  <arg name="json" default="$(log_dir)/evolver-$(var evolver).json" description="where the evolver writes its JSON"/>
  <arg name="groups" default="[]" description="the evolver's worker groups: namespaces, or NS/* for every group under NS ([]: its own namespace)"/>

  <log unless="$(or $(equals $(var evolver) demo) $(equals $(var evolver) evolve))" message="evolver:=$(var evolver): it is demo or evolve"/>
  <shutdown unless="$(or $(equals $(var evolver) demo) $(equals $(var evolver) evolve))" reason="unknown evolver subcommand"/>

  <node pkg="rc_suite" exec="world_node" namespace="$(var namespace)" output="screen"/>
  <node pkg="rc_suite" exec="decision_node" namespace="$(var namespace)" output="screen"/>
  <executable cmd="$(var planner) --ros-args -r __ns:=$(var namespace) -p method:=$(var method)" name="planner" output="screen"/>
  <node if="$(equals $(var evolver) demo)" pkg="rc_suite" exec="evolver_node" args="demo --genome $(var genome) --seed $(var seed) --json $(var json)" namespace="$(var namespace)" ros_args="-p config.planner:=$(var method) -p groups:=$(var groups)" output="screen" on_exit="shutdown"/>
  <node if="$(equals $(var evolver) evolve)" pkg="rc_suite" exec="evolver_node" args="evolve --json $(var json)" namespace="$(var namespace)" ros_args="-p seed:=$(var seed) -p eval:=$(var eval) -p max_tournaments:=$(var max_tournaments) -p config.planner:=$(var method) -p groups:=$(var groups)" output="screen" on_exit="shutdown"/>
</launch>

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<!-- For colcon (colcon-ros-cargo and cargo-ament-build): docs/colcon.md. Its name, version
     and licence are the crate's (tests/suite/colcon.rs compares them). -->
<package format="3">
  <name>rc_suite</name>
  <version>0.1.0</version>
  <description>The river-crossing animat suite: the world, decision, planner (also in the place of nav2's planner_server), evolver and recorder nodes, the planner, evolver and bag commands, and their launch files.</description>
  <maintainer email="maintainers@river-crossing.invalid">river-crossing maintainers</maintainer>
  <license>MIT OR Apache-2.0</license>
  <!-- No dependency on rc_msgs: the nodes carry their own types (msgs/), and without one
       colcon builds the two packages side by side. rc_msgs is for ROS 2's own tools. -->

  <export>
    <build_type>ament_cargo</build_type>
  </export>
</package>

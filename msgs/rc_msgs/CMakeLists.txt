# Builds rc_msgs for ROS 2 (colcon build in a workspace that links or copies msgs/rc_msgs),
# so that ros2 topic echo, ros2 bag and RViz know the suite's own types.
cmake_minimum_required(VERSION 3.8)
project(rc_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(std_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/ActivityLandscape.msg"
  "msg/AnimatState.msg"
  "msg/Decision.msg"
  "msg/EpisodeEvent.msg"
  "msg/EpisodeResult.msg"
  "msg/EpisodeSpec.msg"
  "msg/NextCell.msg"
  "msg/ObjectGrid.msg"
  "msg/WindowStats.msg"
  DEPENDENCIES std_msgs
)

ament_package()

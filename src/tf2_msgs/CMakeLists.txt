# tf2_msgs for a workspace without ROS 2's own (the Jazzy PyPI wheels do not ship it).
# Only TFMessage, defined exactly as upstream (ros2/geometry2), so its RIHS01 type hash is the one RViz,
# Foxglove and tf2_ros expect. On a full ROS 2 install, skip this package: colcon build --packages-skip tf2_msgs
cmake_minimum_required(VERSION 3.8)
project(tf2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TFMessage.msg"
  DEPENDENCIES geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()

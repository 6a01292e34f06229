<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bakebot_web</name>
  <version>0.1.0</version>
  <description>Web view of the BakeBot-AKG graph: a recipe's verbs, action cores and parameters, a live run with help requests and the robot, and the AKG coverage results, served on localhost over ROS.</description>
  <maintainer email="dev@bakebot-akg.invalid">BakeBot-AKG developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>bakebot_interfaces</exec_depend>
  <exec_depend>bakebot_commander</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-defusedxml</exec_depend>
  <exec_depend>python3-pil</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

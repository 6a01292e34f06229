<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bakebot_executive</name>
  <version>0.1.0</version>
  <description>BakeBot plan inference, the baking-primitive state machine and the human-help fallback.</description>
  <maintainer email="dev@bakebot-akg.invalid">BakeBot-AKG developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>bakebot_interfaces</exec_depend>
  <test_depend>bakebot_config</test_depend>

  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>recipe_parser</exec_depend>
  <exec_depend>akg_reasoner</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-rich</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bakebot_bench</name>
  <version>0.1.0</version>
  <description>Benches and evaluations of the BakeBot-AKG executive (chaos kills on the real graph, coverage of the held-out recipes, bridge faults, the journal's cost), kept out of the runtime packages. Runs from a checkout: it uses the tests' helpers.</description>
  <maintainer email="dev@bakebot-akg.invalid">BakeBot-AKG developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>bakebot_interfaces</exec_depend>
  <exec_depend>bakebot_config</exec_depend>
  <exec_depend>bakebot_executive</exec_depend>
  <exec_depend>recipe_parser</exec_depend>
  <exec_depend>akg_reasoner</exec_depend>
  <exec_depend>pr2_sim_bridge</exec_depend>
  <exec_depend>bakebot_bringup</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

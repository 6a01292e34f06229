<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>akg_reasoner</name>
  <version>0.1.0</version>
  <description>The Actionable Knowledge Graph (RDF/Turtle) and the reasoner that maps verbs to action cores, groups and motion parameters.</description>
  <maintainer email="dev@bakebot-akg.invalid">BakeBot-AKG developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>bakebot_interfaces</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>recipe_parser</exec_depend>   <!-- recipe_parser.diagnostics: the /diagnostics helper -->
  <exec_depend>bakebot_config</exec_depend>
  <exec_depend>python3-rdflib</exec_depend>
  <exec_depend>python3-nltk</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>

  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

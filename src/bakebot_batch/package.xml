<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bakebot_batch</name>
  <version>0.1.0</version>
  <description>Corpus runs on Ray: sharded, resumable recipe-parse, akg-coverage and bakebot-batch (parse, AKG, plan inference and the headless simulator per worker).</description>
  <maintainer email="dev@bakebot-akg.invalid">BakeBot-AKG developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>recipe_parser</exec_depend>
  <exec_depend>akg_reasoner</exec_depend>
  <exec_depend>bakebot_executive</exec_depend>
  <exec_depend>pr2_sim_bridge</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

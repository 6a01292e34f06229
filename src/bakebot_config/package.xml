<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>bakebot_config</name>
  <version>0.1.0</version>
  <description>find_config(package, name): where a package's params file (src/PACKAGE/config/NAME, or share/PACKAGE/config/NAME once installed) is. Standard library only, so every node, the bring-up and the tests import it without ROS.</description>
  <maintainer email="dev@bakebot-akg.invalid">BakeBot-AKG developers</maintainer>
  <license>Apache-2.0</license>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>

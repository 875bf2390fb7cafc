<?xml version="1.0"?>
<package format="2">
  <name>lamarck_learning</name>
  <version>0.1.0</version>
  <description>RevDE lifetime-learning service: learns a newborn's CPG brain through one or many sim servers.</description>
  <maintainer email="lamarck@example.org">Lamarck suite maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>lamarck_core</depend>
  <depend>lamarck_conversions</depend>
  <depend>lamarck_msgs</depend>
  <depend>roscpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>cli11</build_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>python3-nose</test_depend>
</package>

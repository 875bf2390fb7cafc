<?xml version="1.0"?>
<package format="2">
  <name>lamarck_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo simulation service: evaluates CPG brains of modular robots on the point-navigation
    task, and shows an evaluation live in rviz.</description>
  <maintainer email="lamarck@example.org">Lamarck suite maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>lamarck_core</depend>
  <depend>lamarck_conversions</depend>
  <depend>lamarck_msgs</depend>
  <depend>roscpp</depend>
  <depend>libmujoco-dev</depend>
  <depend>libglfw3-dev</depend>
  <depend>libpng-dev</depend>
  <depend>yaml-cpp</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>cli11</build_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <test_depend>liburdfdom-tools</test_depend>
  <test_depend>rosbash</test_depend>
  <test_depend>python3-nose</test_depend>
  <test_depend>xvfb</test_depend>
</package>

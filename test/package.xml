<?xml version="1.0"?>
<package format="2">
  <name>lamarck_tests</name>
  <version>0.1.0</version>
  <description>rostest integration tests of the suite: they start the real nodes.</description>
  <maintainer email="lamarck@example.org">Lamarck suite maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>lamarck_msgs</depend>
  <depend>lamarck_sim</depend>
  <build_depend>lamarck_conversions</build_depend>
  <build_depend>lamarck_evolution</build_depend>
  <build_depend>roscpp</build_depend>
  <build_depend>sensor_msgs</build_depend>
  <build_depend>tf2_ros</build_depend>
  <build_depend>libmujoco-dev</build_depend>
  <test_depend>robot_state_publisher</test_depend>
  <test_depend>liburdfdom-tools</test_depend>
  <!-- The tests' configurations are lamarck_core's; they start the nodes of these packages. -->
  <test_depend>lamarck_core</test_depend>
  <test_depend>lamarck_learning</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>geometry_msgs</test_depend>
  <!-- test_install_space.py: clones the repository and builds its install space. -->
  <test_depend>git</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>visualization_msgs</test_depend>
</package>

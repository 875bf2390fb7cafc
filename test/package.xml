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
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>tf2_msgs</test_depend>
  <test_depend>visualization_msgs</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>lamarck_conversions</name>
  <version>0.1.0</version>
  <description>What the suite's nodes share: conversions between lamarck_msgs and the core's types, name
    lists from parameters, the default configuration's path, and a simulated robot's state as rviz
    messages (tf frames and markers).</description>
  <maintainer email="lamarck@example.org">Lamarck suite maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>lamarck_core</depend>
  <depend>lamarck_msgs</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>libmujoco-dev</depend>
</package>

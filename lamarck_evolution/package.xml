<?xml version="1.0"?>
<package format="2">
  <name>lamarck_evolution</name>
  <version>0.1.0</version>
  <description>The evolver node (Lamarckian, Darwinian and fixed-body runs recorded to rosbag, resumable),
    and the report that turns bags into the paper's figures.</description>
  <maintainer email="lamarck@example.org">Lamarck suite maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>lamarck_core</depend>
  <depend>lamarck_msgs</depend>
  <depend>lamarck_sim</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>tf2_msgs</depend>
  <depend>visualization_msgs</depend>
  <exec_depend>ffmpeg</exec_depend>
  <exec_depend>xvfb</exec_depend>
  <exec_depend>python3-rosbag</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>rospy</exec_depend>  <!-- replay.py, progress_display.py -->
  <test_depend>rostest</test_depend>
</package>

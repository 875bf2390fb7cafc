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
  <depend>lamarck_conversions</depend>
  <depend>lamarck_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>roslz4</depend>
  <build_depend>libbz2-dev</build_depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>visualization_msgs</depend>
  <build_depend>nlohmann-json-dev</build_depend>
  <build_depend>cli11</build_depend>
  <build_depend>libmujoco-dev</build_depend>
  <!-- report.py, export_robot, make_test_bags.py, progress_display.py; the report runs the
       commands render (lamarck_sim) and body_measures through rosrun, and replay.launch opens
       lamarck_sim's rviz file: lamarck_sim is needed at run time only. -->
  <exec_depend>lamarck_sim</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>rosbash</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>ffmpeg</exec_depend>
  <exec_depend>xvfb</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>python3-nose</test_depend>
  <test_depend>chromium-browser</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>lamarck_core</name>
  <version>0.1.0</version>
  <description>ROS-free core of the Lamarckian/Darwinian robot evolution suite: bodies, CPG brains,
    MJCF building and MuJoCo simulation, point-navigation task, genotypes, RevDE, evolution operators.</description>
  <maintainer email="lamarck@example.org">Lamarck suite maintainers</maintainer>
  <license>MIT</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>yaml-cpp</depend>
  <!-- MuJoCo 2.2.2: Debian's package (libmujoco-dev); rosdistro has no key for it, so rosdep
       is told to skip it where MuJoCo is installed otherwise (README, "Installing"). -->
  <depend>libmujoco-dev</depend>
  <test_depend>gtest</test_depend>
</package>

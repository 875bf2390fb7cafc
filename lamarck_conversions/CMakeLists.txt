cmake_minimum_required(VERSION 3.10)
project(lamarck_conversions)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Log lines and assertions name their source file relative to the package, so that no binary
# carries the path of the tree it was built in.
add_compile_options(-fmacro-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=${PROJECT_NAME}/)

find_package(catkin REQUIRED COMPONENTS lamarck_core lamarck_msgs roscpp roslib geometry_msgs sensor_msgs
  visualization_msgs tf2_ros)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES lamarck_conversions
  CATKIN_DEPENDS lamarck_core lamarck_msgs roscpp roslib geometry_msgs sensor_msgs visualization_msgs tf2_ros
)

include_directories(include ${catkin_INCLUDE_DIRS})

# What the nodes and commands of every package share: the conversions between lamarck_msgs and
# the core's types, name lists from parameters, the default configuration's path (found through
# the package lamarck_core, in the devel and the install space), and a simulated robot's state
# as rviz messages (tf frames and markers).
add_library(lamarck_conversions src/conversions.cpp src/crash_report.cpp src/default_config.cpp src/master_watch.cpp src/parameters.cpp
  src/run_messages.cpp src/scene_messages.cpp src/scene_publisher.cpp)
target_link_libraries(lamarck_conversions ${catkin_LIBRARIES} mujoco::mujoco)
add_dependencies(lamarck_conversions ${catkin_EXPORTED_TARGETS})

install(TARGETS lamarck_conversions
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # To and from messages, without a ROS master; the example robots are read from config/robots/.
  catkin_add_gtest(test_conversions test/test_conversions.cpp)
  target_link_libraries(test_conversions lamarck_conversions ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_conversions PRIVATE
    LAMARCK_ROBOT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config/robots")
endif()

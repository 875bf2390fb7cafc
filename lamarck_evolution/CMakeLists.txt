cmake_minimum_required(VERSION 3.10)
project(lamarck_evolution)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Log lines and assertions name their source file relative to the package, so that no binary
# carries the path of the tree it was built in.
add_compile_options(-fmacro-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=${PROJECT_NAME}/)

find_package(catkin REQUIRED COMPONENTS lamarck_core lamarck_conversions lamarck_msgs roscpp rosbag roslz4 sensor_msgs
  std_msgs tf2_msgs visualization_msgs)
find_package(BZip2 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)

# The report's package, lamarck_report (src/lamarck_report, see setup.py), into the Python path.
catkin_python_setup()

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES lamarck_evolution_ros
  CATKIN_DEPENDS lamarck_core lamarck_conversions lamarck_msgs roscpp rosbag sensor_msgs std_msgs tf2_msgs
  visualization_msgs)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(lamarck_evolution_ros src/run_record.cpp src/bag_repair.cpp src/evolver.cpp src/evolver_learning.cpp
  src/learner_reports.cpp src/replay_source.cpp src/replay_scene.cpp)
target_link_libraries(lamarck_evolution_ros ${catkin_LIBRARIES} BZip2::BZip2 mujoco::mujoco)
add_dependencies(lamarck_evolution_ros ${catkin_EXPORTED_TARGETS})

add_executable(evolver src/evolver_node.cpp)
target_link_libraries(evolver lamarck_evolution_ros ${catkin_LIBRARIES})
# What the launch files run as the evolver: it starts the evolver again when it crashes.
add_executable(supervised_evolver src/supervised_evolver_main.cpp)

# Replay from a run's bag without simulation: live in rviz, or as a standard replay bag.
add_executable(replay src/replay_main.cpp)
target_link_libraries(replay lamarck_evolution_ros ${catkin_LIBRARIES} CLI11::CLI11)
add_executable(export_replay src/export_replay_main.cpp)
target_link_libraries(export_replay lamarck_evolution_ros ${catkin_LIBRARIES} CLI11::CLI11)
add_executable(export_urdf src/export_urdf_main.cpp)
target_link_libraries(export_urdf lamarck_evolution_ros ${catkin_LIBRARIES} CLI11::CLI11)

add_executable(ted src/ted_main.cpp)
target_link_libraries(ted ${catkin_LIBRARIES} CLI11::CLI11)

add_executable(body_measures src/body_measures_main.cpp)
target_link_libraries(body_measures ${catkin_LIBRARIES} nlohmann_json::nlohmann_json)

add_executable(body_variation src/body_variation_main.cpp)
target_link_libraries(body_variation ${catkin_LIBRARIES} nlohmann_json::nlohmann_json CLI11::CLI11)

# Where cluster.launch finds it: $(find lamarck_evolution)/scripts/env_loader.sh
install(PROGRAMS scripts/env_loader.sh DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
catkin_install_python(PROGRAMS scripts/report.py scripts/export_robot scripts/progress_display.py
                      scripts/make_test_bags.py scripts/compare_body_variation scripts/plan_study scripts/run_summary
                      scripts/play_replay
                      DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_report.py)
  catkin_add_nosetests(test/test_ted_command.py)
  catkin_add_nosetests(test/test_report_page.py)
  catkin_add_nosetests(test/test_report_truth.py)
  catkin_add_nosetests(test/test_progress_display.py)
  catkin_add_nosetests(test/test_findings.py)
  catkin_add_nosetests(test/test_summaries.py)
  catkin_add_nosetests(test/test_statistics.py)
  # Starts real runs through scripts/run_study.sh (the repository's, beside the package).
  catkin_add_nosetests(test/test_study_command.py)
  catkin_add_nosetests(test/test_body_variation.py)
  # export_robot, export_urdf and report.py failing in one line; --force, --rank.
  catkin_add_nosetests(test/test_export_commands.py)
  # play_replay stopped by SIGTERM or Ctrl-C leaves nothing running and /use_sim_time as it was.
  catkin_add_nosetests(test/test_play_replay.py)
endif()

install(TARGETS lamarck_evolution_ros evolver supervised_evolver replay export_replay export_urdf ted body_measures body_variation
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
# The launch files (launch/ of the repository; launch/ here is a link to it, so that
# `roslaunch lamarck_evolution FILE` finds them in the devel space too).
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../launch/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/launch)

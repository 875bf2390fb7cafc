cmake_minimum_required(VERSION 3.10)
project(lamarck_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Log lines and assertions name their source file relative to the package, so that no binary
# carries the path of the tree it was built in.
add_compile_options(-fmacro-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=${PROJECT_NAME}/)

find_package(catkin REQUIRED COMPONENTS lamarck_core lamarck_conversions lamarck_msgs roscpp)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(yaml-cpp REQUIRED)
set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PNG REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES lamarck_sim_ros
  CATKIN_DEPENDS lamarck_core lamarck_conversions lamarck_msgs roscpp
)

include_directories(include ${catkin_INCLUDE_DIRS})

# The server logic (the message conversions, the scene messages and the default configuration's
# path are lamarck_conversions').
add_library(lamarck_sim_ros src/sim_server.cpp)
target_link_libraries(lamarck_sim_ros ${catkin_LIBRARIES})
add_dependencies(lamarck_sim_ros ${catkin_EXPORTED_TARGETS})

add_executable(sim_server src/sim_server_node.cpp)
target_link_libraries(sim_server lamarck_sim_ros ${catkin_LIBRARIES})

add_executable(watch src/watch_main.cpp)
target_link_libraries(watch lamarck_sim_ros ${catkin_LIBRARIES} CLI11::CLI11)

# A command that needs no ROS master.
add_executable(evaluate src/evaluate_main.cpp)
target_link_libraries(evaluate lamarck_sim_ros ${catkin_LIBRARIES} nlohmann_json::nlohmann_json CLI11::CLI11)

# A configuration as the suite reads it (base files merged, every key), for scripts.
add_executable(config src/config_main.cpp)
target_link_libraries(config lamarck_sim_ros ${catkin_LIBRARIES} yaml-cpp CLI11::CLI11)
# The URDF of a robot file's body: needs no ROS master.
# (Target names are the workspace's: lamarck_evolution has an export_urdf for a run's bag.)
add_executable(lamarck_sim_export_urdf src/export_urdf_main.cpp)
set_target_properties(lamarck_sim_export_urdf PROPERTIES OUTPUT_NAME export_urdf)
target_link_libraries(lamarck_sim_export_urdf lamarck_sim_ros ${catkin_LIBRARIES} CLI11::CLI11)

# Offscreen pictures of a robot with MuJoCo's renderer: needs an X display (or xvfb-run -a).
add_executable(render src/render_main.cpp src/offscreen_renderer.cpp src/render_scene.cpp)
target_link_libraries(render lamarck_sim_ros ${catkin_LIBRARIES} mujoco::mujoco glfw PNG::PNG nlohmann_json::nlohmann_json
  CLI11::CLI11)

install(TARGETS lamarck_sim_ros sim_server watch evaluate config lamarck_sim_export_urdf render
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The physics timestep study (docs/timestep_study.md): lamarck_sim/scripts/timestep_study.sh runs
# the program, which simulates and writes the study's CSV, then the report, which computes the
# statistics from it.
add_executable(timestep_study src/timestep_study.cpp)
target_link_libraries(timestep_study lamarck_sim_ros ${catkin_LIBRARIES})
install(TARGETS timestep_study RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
catkin_install_python(PROGRAMS scripts/timestep_study_report.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(DIRECTORY rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_render.py)
  catkin_add_nosetests(test/test_config_command.py)
  catkin_add_nosetests(test/test_timestep_study_report.py)
  # The fuzz targets over their corpus and past findings, without libFuzzer (docs/fuzzing.md).
  set(LAMARCK_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../test/fuzz)
  catkin_add_gtest(test_fuzz_corpus test/test_fuzz_corpus.cpp ${LAMARCK_FUZZ_DIR}/targets/body_checks.cpp
    ${LAMARCK_FUZZ_DIR}/targets/messages.cpp ${LAMARCK_FUZZ_DIR}/targets/text_files.cpp)
  target_include_directories(test_fuzz_corpus PRIVATE ${LAMARCK_FUZZ_DIR}/targets)
  target_link_libraries(test_fuzz_corpus lamarck_sim_ros ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_fuzz_corpus PRIVATE LAMARCK_FUZZ_DIR="${LAMARCK_FUZZ_DIR}")
endif()

cmake_minimum_required(VERSION 3.10)
project(lamarck_tests)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(catkin REQUIRED COMPONENTS lamarck_msgs lamarck_conversions lamarck_evolution roscpp sensor_msgs tf2_ros)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(mujoco REQUIRED)
  include_directories(${catkin_INCLUDE_DIRS})
  # A rostest with a C++ test node of its own (it needs MuJoCo to compute the simulated poses).
  add_rostest_gtest(test_robot_state robot_state.test src/test_robot_state.cpp)
  target_link_libraries(test_robot_state ${catkin_LIBRARIES} mujoco::mujoco)
  file(GLOB LAMARCK_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/*.test)
  list(REMOVE_ITEM LAMARCK_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/robot_state.test)
  foreach(test_file ${LAMARCK_ROSTESTS})
    add_rostest(${test_file})
  endforeach()
  # A clean clone's install space, built and run on its own (minutes: it builds the whole suite).
  catkin_add_nosetests(test_install_space.py TIMEOUT 3600)
  # The style of every Python file of the repository (flake8, .flake8).
  catkin_add_nosetests(test_python_style.py)
  # The format of every C++ file of the repository (clang-format, .clang-format).
  catkin_add_nosetests(test_cpp_style.py)
  # Every installed command answers --help.
  catkin_add_nosetests(test_help.py)
  # watch.launch with relative paths, and staying up after its walk.
  catkin_add_nosetests(test_watch_launch.py)
  # Every node refusing a parameter of the wrong type or out of range, also through the launch files.
  catkin_add_nosetests(test_node_parameters.py)
  # Every launch argument documented (roslaunch --ros-args).
  catkin_add_nosetests(test_launch_args.py)
  # The commands of README.md and docs/ run as written (test/doc_commands.py sorts them): about
  # 5 minutes, most of it the runs, viewers and studies each started and stopped.
  catkin_add_nosetests(test_doc_commands.py TIMEOUT 1800)
  # docs/study.md's tables and docs/images made from today's run summaries and report code.
  catkin_add_nosetests(test_study_docs.py)
  # An ordinary shutdown of a node with a fast master probe: exit 0, no failed assertion.
  catkin_add_nosetests(test_shutdown.py)
endif()

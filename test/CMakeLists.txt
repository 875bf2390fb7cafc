cmake_minimum_required(VERSION 3.10)
project(lamarck_tests)

find_package(catkin REQUIRED COMPONENTS lamarck_msgs)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB LAMARCK_ROSTESTS ${CMAKE_CURRENT_SOURCE_DIR}/*.test)
  foreach(test_file ${LAMARCK_ROSTESTS})
    add_rostest(${test_file})
  endforeach()
  # A clean clone's install space, built and run on its own (minutes: it builds the whole suite).
  catkin_add_nosetests(test_install_space.py TIMEOUT 3600)
  # The style of every Python file of the repository (flake8, .flake8).
  catkin_add_nosetests(test_python_style.py)
endif()

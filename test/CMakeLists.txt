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
endif()

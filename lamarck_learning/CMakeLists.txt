cmake_minimum_required(VERSION 3.10)
project(lamarck_learning)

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

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES lamarck_learning_ros
  CATKIN_DEPENDS lamarck_core lamarck_conversions lamarck_msgs roscpp)

include_directories(include ${catkin_INCLUDE_DIRS})

add_library(lamarck_learning_ros src/learner.cpp)
target_link_libraries(lamarck_learning_ros ${catkin_LIBRARIES})
add_dependencies(lamarck_learning_ros ${catkin_EXPORTED_TARGETS})

add_executable(learner src/learner_node.cpp)
target_link_libraries(learner lamarck_learning_ros ${catkin_LIBRARIES})

add_executable(learn src/learn_main.cpp)
target_link_libraries(learn ${catkin_LIBRARIES} nlohmann_json::nlohmann_json CLI11::CLI11)

install(TARGETS lamarck_learning_ros learner learn
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_nosetests(test/test_learn_command.py)
endif()

cmake_minimum_required(VERSION 3.10)
project(lamarck_core)

# The core builds inside the catkin workspace, and also on its own (plain CMake + CTest), which
# is how its unit tests can be run without any ROS:
#   cmake -S src -B build-core -DLAMARCK_STANDALONE=ON && make -C build-core && ctest --test-dir build-core
option(LAMARCK_STANDALONE "Build the core without catkin" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# Log lines and assertions name their source file relative to the package, so that no binary
# carries the path of the tree it was built in.
add_compile_options(-fmacro-prefix-map=${CMAKE_CURRENT_SOURCE_DIR}/=${PROJECT_NAME}/)

if(NOT LAMARCK_STANDALONE)
  find_package(catkin REQUIRED)
endif()
set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

if(catkin_FOUND)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES lamarck_core
  )
endif()

file(GLOB LAMARCK_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/lib/*.cpp)
add_library(lamarck_core ${LAMARCK_CORE_SOURCES})
target_include_directories(lamarck_core PUBLIC include)
target_link_libraries(lamarck_core PUBLIC mujoco::mujoco yaml-cpp Threads::Threads)

set(LAMARCK_TESTS_ENABLED OFF)
if(catkin_FOUND AND CATKIN_ENABLE_TESTING)
  set(LAMARCK_TESTS_ENABLED ON)
elseif(NOT catkin_FOUND)
  find_package(GTest REQUIRED)
  enable_testing()
  set(LAMARCK_TESTS_ENABLED ON)
endif()

if(LAMARCK_TESTS_ENABLED)
  file(GLOB LAMARCK_CORE_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/test/test_*.cpp)
  foreach(test_source ${LAMARCK_CORE_TESTS})
    get_filename_component(test_name ${test_source} NAME_WE)
    if(catkin_FOUND)
      catkin_add_gtest(${test_name} ${test_source} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
      target_link_libraries(${test_name} lamarck_core gtest_main)
    else()
      add_executable(${test_name} ${test_source})
      target_link_libraries(${test_name} lamarck_core GTest::gtest_main)
      add_test(NAME ${test_name} COMMAND ${test_name} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/..)
    endif()
    target_compile_definitions(${test_name} PRIVATE LAMARCK_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config")
  endforeach()
endif()

if(catkin_FOUND)
  install(TARGETS lamarck_core
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
  # The suite's configurations (config/ of the repository; config/ here is a link to it, so that
  # $(find lamarck_core)/config resolves in the devel space too). Every package's nodes and
  # commands find their default configuration here.
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../config/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)
endif()

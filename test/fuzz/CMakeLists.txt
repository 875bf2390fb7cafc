# libFuzzer targets over the decoders of the suite (docs/fuzzing.md). A project of its own, built
# with clang, outside the catkin build; run_fuzzers.sh configures it. The message targets need
# the lamarck_msgs headers of a catkin build: LAMARCK_MSGS_INCLUDE (default: the workspace's
# devel/include).
cmake_minimum_required(VERSION 3.10)
project(lamarck_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

get_filename_component(LAMARCK_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(LAMARCK_MSGS_INCLUDE ${LAMARCK_ROOT}/devel/include CACHE PATH "Generated lamarck_msgs headers")
if(NOT EXISTS ${LAMARCK_MSGS_INCLUDE}/lamarck_msgs/RobotBody.h)
  message(FATAL_ERROR "No lamarck_msgs headers in ${LAMARCK_MSGS_INCLUDE}: build the catkin workspace first")
endif()

set(OpenGL_GL_PREFERENCE GLVND)
find_package(mujoco REQUIRED)
find_package(yaml-cpp REQUIRED)

set(FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

# The code under test, instrumented for coverage and the sanitizers.
add_library(fuzz_core STATIC
  ${LAMARCK_ROOT}/src/lib/body.cpp
  ${LAMARCK_ROOT}/src/lib/config.cpp
  ${LAMARCK_ROOT}/src/lib/cpg.cpp
  ${LAMARCK_ROOT}/src/lib/mjcf_builder.cpp
  ${LAMARCK_ROOT}/src/lib/morphology.cpp
  ${LAMARCK_ROOT}/src/lib/robot_file.cpp
  ${LAMARCK_ROOT}/src/lib/tree_edit_distance.cpp
  ${LAMARCK_ROOT}/lamarck_conversions/src/conversions.cpp
  targets/body_checks.cpp
  targets/messages.cpp
  targets/text_files.cpp)
target_include_directories(fuzz_core PUBLIC targets ${LAMARCK_ROOT}/src/include
  ${LAMARCK_ROOT}/lamarck_conversions/include ${LAMARCK_MSGS_INCLUDE})
target_compile_options(fuzz_core PUBLIC ${FUZZ_FLAGS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(fuzz_core PUBLIC -fsanitize=address,undefined)
target_link_libraries(fuzz_core PUBLIC mujoco::mujoco yaml-cpp roscpp roscpp_serialization rostime cpp_common)

foreach(target robot_body_message evaluate_request robot_file config)
  add_executable(fuzz_${target} entry/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} fuzz_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()

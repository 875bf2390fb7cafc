cmake_minimum_required(VERSION 3.10)
project(lamarck_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

# Every .msg and .srv file in msg/ and srv/.
add_message_files(DIRECTORY msg)
add_service_files(DIRECTORY srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

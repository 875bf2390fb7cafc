// Serves Evaluate and Watch; see lamarck_sim/sim_server.hpp.
#include <ros/ros.h>

#include "lamarck_sim/sim_server.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_server");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    lamarck_sim::SimServer server(nh, private_nh);
    // Two threads, so that a long Watch does not hold up Evaluate.
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_server: %s", e.what());
    return 1;
  }
  return 0;
}

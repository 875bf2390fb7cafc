// Runs one evolution; see lamarck_evolution/evolver.hpp.
#include <ros/ros.h>

#include "lamarck_evolution/evolver.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "evolver");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    lamarck_evolution::Evolver evolver(nh, private_nh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    const bool complete = evolver.run();
    ros::shutdown();
    return complete ? 0 : 1;
  } catch (const std::exception& e) {
    ROS_FATAL("evolver: %s", e.what());
    return 1;
  }
}

// Runs one evolution; see lamarck_evolution/evolver.hpp.
#include <ros/ros.h>

#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_evolution/evolver.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "evolver");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    lamarck_evolution::Evolver evolver(nh, private_nh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    double master_probe_period = 1.0;
    private_nh.param("master_probe_period", master_probe_period, master_probe_period);
    const lamarck_conversions::MasterWatch master({}, master_probe_period);
    const bool complete = evolver.run();
    ros::shutdown();
    return complete ? 0 : 1;
  } catch (const std::exception& e) {
    ROS_FATAL("evolver: %s", e.what());
    return 1;
  }
}

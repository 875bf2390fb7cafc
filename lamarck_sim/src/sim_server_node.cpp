// Serves Evaluate and Watch; see lamarck_sim/sim_server.hpp.
#include <ros/ros.h>

#include <algorithm>

#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_sim/sim_server.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_server");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    lamarck_sim::SimServer server(nh, private_nh);
    // Several requests at once: a long Watch does not hold up Evaluate, and the pieces of several
    // learners (each keeps two open per server) run side by side instead of waiting in line.
    int parallel = 4;
    private_nh.param("parallel_requests", parallel, parallel);
    ros::AsyncSpinner spinner(static_cast<std::uint32_t>(std::max(1, parallel)));
    spinner.start();
    double master_probe_period = 1.0;
    private_nh.param("master_probe_period", master_probe_period, master_probe_period);
    const lamarck_conversions::MasterWatch master(server.serviceNames(), master_probe_period);
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_server: %s", e.what());
    return 1;
  }
  return 0;
}

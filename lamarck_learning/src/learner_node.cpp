// Serves Learn; see lamarck_learning/learner.hpp.
#include <ros/ros.h>

#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_learning/learner.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "learner");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    lamarck_learning::Learner learner(nh, private_nh);
    int parallel = 4;
    private_nh.param("parallel_requests", parallel, 4);
    ros::AsyncSpinner spinner(static_cast<std::uint32_t>(std::max(1, parallel)));
    spinner.start();
    double master_probe_period = 1.0;
    private_nh.param("master_probe_period", master_probe_period, master_probe_period);
    const lamarck_conversions::MasterWatch master({learner.serviceName()}, master_probe_period);
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("learner: %s", e.what());
    return 1;
  }
  return 0;
}

// Serves Learn; see lamarck_learning/learner.hpp.
#include <ros/ros.h>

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
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("learner: %s", e.what());
    return 1;
  }
  return 0;
}

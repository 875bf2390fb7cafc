// Serves Learn; see lamarck_learning/learner.hpp.
#include <ros/ros.h>

#include "lamarck_conversions/command_help.hpp"
#include "lamarck_conversions/crash_report.hpp"
#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_learning/learner.hpp"

namespace {

constexpr const char* kUsage =
    "usage: rosrun lamarck_learning learner _sim_servers:=[NS/evaluate, ...] [_param:=value ...]\n"
    "Serves learn: learns a body's brain with RevDE on the given sim servers.\n"
    "Parameters: ~sim_servers, ~parallel_requests (4), ~calls_per_server, ~startup_timeout, ~deadline_factor,\n"
    "~deadline_floor, ~first_deadline, ~probe_period, ~wait_log_period, ~max_learning_steps,\n"
    "~master_probe_period. See lamarck_learning/learner.hpp and docs/cluster.md.\n";

}  // namespace

int main(int argc, char** argv) {
  if (lamarck_conversions::printHelpIfAsked(argc, argv, kUsage)) {
    return 0;
  }
  lamarck_conversions::installCrashReport("learner");
  ros::init(argc, argv, "learner");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    const int parallel = lamarck_conversions::readInt(private_nh, "parallel_requests", 4, 1);
    const double master_probe_period =
        lamarck_conversions::readDouble(private_nh, "master_probe_period", 1.0, lamarck_conversions::above(0.0));
    lamarck_learning::Learner learner(nh, private_nh);
    ros::AsyncSpinner spinner(static_cast<std::uint32_t>(parallel));
    spinner.start();
    const lamarck_conversions::MasterWatch master({learner.serviceName()}, master_probe_period);
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("learner: %s", e.what());
    return 1;
  }
  return 0;
}

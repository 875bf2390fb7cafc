// Serves Evaluate and Watch; see lamarck_sim/sim_server.hpp.
#include <ros/ros.h>

#include <algorithm>

#include "lamarck_conversions/command_help.hpp"
#include "lamarck_conversions/crash_report.hpp"
#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_sim/sim_server.hpp"

namespace {

constexpr const char* kUsage =
    "usage: rosrun lamarck_sim sim_server [_threads:=N] [_config:=FILE] [_param:=value ...]\n"
    "Serves evaluate (a batch of brains on one body), watch (one brain live for rviz) and server_info.\n"
    "Parameters: ~threads (0: every core), ~parallel_requests (4), ~max_vectors, ~max_simulated_seconds,\n"
    "~max_steps, ~master_probe_period,\n"
    "~frame_rate (Hz of watched frames), ~fixed_frame, ~frame_prefix, ~config (pins the server to a file's\n"
    "settings). See lamarck_sim/sim_server.hpp.\n";

}  // namespace

int main(int argc, char** argv) {
  if (lamarck_conversions::printHelpIfAsked(argc, argv, kUsage)) {
    return 0;
  }
  lamarck_conversions::installCrashReport("sim_server");
  ros::init(argc, argv, "sim_server");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    // Several requests at once: a long Watch does not hold up Evaluate, and the pieces of several
    // learners (each keeps two open per server) run side by side instead of waiting in line.
    const int parallel = lamarck_conversions::readInt(private_nh, "parallel_requests", 4, 1);
    const double master_probe_period =
        lamarck_conversions::readDouble(private_nh, "master_probe_period", 1.0, lamarck_conversions::above(0.0));
    lamarck_sim::SimServer server(nh, private_nh);
    ros::AsyncSpinner spinner(static_cast<std::uint32_t>(parallel));
    spinner.start();
    const lamarck_conversions::MasterWatch master(server.serviceNames(), master_probe_period);
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_server: %s", e.what());
    return 1;
  }
  return 0;
}

// Runs one evolution; see lamarck_evolution/evolver.hpp. ~working_dir (launch files pass the
// caller's directory) is where relative paths (~config, ~bag) are taken from; without it they
// are taken from the node's own working directory (roslaunch's: ~/.ros).
#include <ros/ros.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "lamarck_conversions/command_help.hpp"
#include "lamarck_conversions/crash_report.hpp"
#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_evolution/evolver.hpp"

namespace {

constexpr const char* kUsage =
    "usage: rosrun lamarck_evolution evolver _config:=FILE _mode:=MODE _seed:=N _bag:=RUN.bag _learners:=[NS/learn]\n"
    "Runs one evolution (mode lamarckian, darwinian, fixed_body_lamarckian or fixed_body_darwinian) on the\n"
    "given learners and records it in the bag. Other parameters: ~working_dir (relative paths are taken from\n"
    "it), ~max_in_flight, ~learn_deadline_factor, ~learn_deadline_floor, ~learn_first_deadline,\n"
    "~learn_silence_limit, ~probe_period,\n"
    "~progress_min_interval, ~progress_max_interval, ~master_probe_period, ~open_call_wait. See\n"
    "lamarck_evolution/evolver.hpp.\n";

}  // namespace

int main(int argc, char** argv) {
  if (lamarck_conversions::printHelpIfAsked(argc, argv, kUsage)) {
    return 0;
  }
  lamarck_conversions::installCrashReport("evolver");
  ros::init(argc, argv, "evolver");
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  try {
    const std::string working_dir = lamarck_conversions::readString(private_nh, "working_dir", "");
    const double master_probe_period =
        lamarck_conversions::readDouble(private_nh, "master_probe_period", 1.0, lamarck_conversions::above(0.0));
    const double open_call_wait =
        lamarck_conversions::readDouble(private_nh, "open_call_wait", 10.0, lamarck_conversions::atLeast(0.0));
    if (!working_dir.empty()) {
      std::error_code error;
      std::filesystem::current_path(working_dir, error);
      if (error) {
        throw std::runtime_error("~working_dir " + working_dir + ": " + error.message());
      }
    }
    auto evolver = std::make_unique<lamarck_evolution::Evolver>(nh, private_nh);
    ros::AsyncSpinner spinner(1);
    spinner.start();
    auto master = std::make_unique<lamarck_conversions::MasterWatch>(std::vector<std::string>{}, master_probe_period);
    const bool complete = evolver->run();
    // Wind down before roscpp does: no master probe, spinner callback or Learn call may still be
    // inside roscpp while ros::shutdown() tears its connections down.
    master.reset();
    const bool calls_closed = evolver->waitForOpenCalls(open_call_wait);
    if (!calls_closed) {
      ROS_WARN("evolver: Learn calls still open after %g s (~open_call_wait); their results are not needed",
               open_call_wait);
    }
    evolver.reset();  // its bag closed, its publisher unadvertised
    spinner.stop();
    ros::shutdown();
    if (!calls_closed) {
      // A call to a frozen learner may still be inside roscpp: ending without the static
      // destructors keeps it from meeting a roscpp torn down under it. The bag is closed.
      std::fflush(nullptr);
      std::_Exit(complete ? 0 : 1);
    }
    return complete ? 0 : 1;
  } catch (const std::exception& e) {
    ROS_FATAL("evolver: %s", e.what());
    return 1;
  }
}

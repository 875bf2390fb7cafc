// watch ROBOT_FILE [--speed S] [--config FILE] [--loop B] [--working-dir DIR]
//
// Asks a running sim_server (service "watch") to simulate a robot file live for rviz; with
// --loop it walks again and again until stopped.
#include <lamarck_msgs/Watch.h>
#include <ros/ros.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/robot_file.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "watch", ros::init_options::AnonymousName);
  std::vector<std::string> args;
  ros::removeROSArgs(argc, argv, args);
  std::string robot_path;
  std::string config_path;  // empty: the default configuration
  double speed = 1.0;
  bool loop = false;
  std::string working_dir;
  CLI::App app{"Watch a robot file walk in rviz, simulated live by a running sim_server (service \"watch\")"};
  app.add_option("robot", robot_path, "robot file (YAML: body and brain)")->required();
  app.add_option("--speed", speed, "times real time (0: as fast as possible)")->check(CLI::NonNegativeNumber);
  app.add_option("--config", config_path, "configuration file (default: config/paper.yaml of lamarck_core)");
  app.add_option("--loop", loop, "true: walk again from the start until stopped");
  app.add_option("--working-dir", working_dir,
                 "relative paths are taken from here (launch files pass the caller's directory)");
  std::vector<const char*> cli_args;
  for (const std::string& a : args) {
    cli_args.push_back(a.c_str());
  }
  try {
    app.parse(static_cast<int>(cli_args.size()), cli_args.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const auto resolved = [&](const std::string& path) {
    return working_dir.empty() || path.empty() || std::filesystem::path(path).is_absolute()
               ? path
               : (std::filesystem::path(working_dir) / path).string();
  };
  robot_path = resolved(robot_path);
  config_path = resolved(config_path);
  try {
    const lamarck::Config config = lamarck::loadConfig(lamarck_conversions::configPathOrDefault(config_path));
    const lamarck::RobotFile robot = lamarck::loadRobotFile(robot_path);
    lamarck_msgs::Watch srv;
    srv.request.settings = lamarck::simulationSettingsYaml(config);
    srv.request.body =
        lamarck_conversions::bodyToMsg(lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules));
    srv.request.brain = lamarck_conversions::weightsToMsg(robot.brain);
    srv.request.task = lamarck_conversions::taskToMsg(config.task);
    srv.request.speed = speed;
    ros::NodeHandle nh;
    if (!ros::service::waitForService("watch", ros::Duration(30.0))) {
      std::cerr << "watch: no sim_server offers the watch service\n";
      return 1;
    }
    // Each walk's line names the robot (its file's name, else the file) and the walk.
    const std::string robot_name =
        (robot.name.empty() ? std::filesystem::path(robot_path).filename().string() : robot.name);
    int walk = 0;
    do {
      ++walk;
      if (!ros::service::call("watch", srv)) {
        if (!ros::ok()) {
          break;  // stopped during a walk
        }
        std::cerr << "watch: the call failed\n";
        return 1;
      }
      if (!srv.response.success) {
        std::cerr << "watch: " << srv.response.message << std::endl;
        return 1;
      }
      std::cout << "watch: " << robot_name << ", walk " << walk << ": fitness " << srv.response.fitness << std::endl;
    } while (loop && ros::ok());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "watch: " << e.what() << std::endl;
    return 2;
  }
}

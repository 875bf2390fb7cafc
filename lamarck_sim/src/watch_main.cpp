// watch ROBOT_FILE [--speed S] [--config FILE]
//
// Asks a running sim_server (service "watch") to simulate a robot file live for rviz.
#include <lamarck_msgs/Watch.h>
#include <ros/ros.h>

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
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--speed" && i + 1 < args.size()) {
      speed = std::stod(args[++i]);
    } else if (args[i] == "--config" && i + 1 < args.size()) {
      config_path = args[++i];
    } else if (robot_path.empty()) {
      robot_path = args[i];
    } else {
      std::cerr << "usage: watch ROBOT_FILE [--speed S] [--config FILE]\n";
      return 2;
    }
  }
  if (robot_path.empty()) {
    std::cerr << "usage: watch ROBOT_FILE [--speed S] [--config FILE]\n";
    return 2;
  }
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
    if (!ros::service::call("watch", srv)) {
      std::cerr << "watch: the call failed\n";
      return 1;
    }
    std::cout << (srv.response.success ? "fitness " + std::to_string(srv.response.fitness) : srv.response.message)
              << std::endl;
    return srv.response.success ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "watch: " << e.what() << std::endl;
    return 2;
  }
}

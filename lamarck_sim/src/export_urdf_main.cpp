// export_urdf ROBOT_FILE [--out ROBOT.urdf [--force]] [--config FILE] [--prefix P]
//
// Writes the URDF of a robot file's body, built from the model the simulator compiles of it
// with the configuration's robot and physics settings (links, boxes, masses, inertias, hinge
// joints and their limits; the core as the root link). Without --out it goes to standard
// output, e.g. for a launch file's <param name="robot_description" command="..."/>.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lamarck_conversions/command_help.hpp"
#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/urdf_builder.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write the URDF of a robot file's body (a run's individual: rosrun lamarck_evolution export_urdf)"};
  std::string robot_path;
  std::string config_path;  // empty: the default configuration
  std::string out_path;     // empty: standard output
  std::string prefix;
  app.add_option("robot", robot_path, "robot file (YAML: body and brain)")->required();
  bool force = false;
  app.add_option("--out", out_path, "the URDF file to write (default: standard output)");
  app.add_flag("--force", force, "replace the --out file when it exists");
  app.add_option("--config", config_path, "configuration file (default: config/paper.yaml of lamarck_core)");
  app.add_option("--prefix", prefix, "before every link's name, e.g. robot_1/");
  CLI11_PARSE(app, argc, argv);
  try {
    lamarck_conversions::refuseToReplace(out_path, force);
    if (std::filesystem::path(robot_path).extension() == ".bag") {
      throw std::invalid_argument(robot_path + " is a bag: rosrun lamarck_evolution export_urdf " + robot_path +
                                  " --best writes the URDF of a run's individual");
    }
    const lamarck::Config config = lamarck::loadConfig(lamarck_conversions::configPathOrDefault(config_path));
    const lamarck::RobotFile robot = lamarck::loadRobotFile(robot_path);
    const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules);
    const std::string urdf = lamarck::buildUrdf(body, config.robot, config.physics, prefix);
    if (!lamarck_conversions::writeToFileOrStdout(urdf, out_path)) {
      return 0;
    }
    std::cerr << "export_urdf: wrote " << out_path << " (" << body.size() << " modules, " << body.hinges().size()
              << " hinges)" << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export_urdf: " << e.what() << std::endl;
    return 1;
  }
}

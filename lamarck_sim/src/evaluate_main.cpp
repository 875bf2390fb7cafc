// evaluate ROBOT_FILE [--threads N] [--repeat K] [--mjcf OUT.xml] [--config FILE]
//
// Simulates a robot file's body and brain on the point-navigation task, without a ROS master,
// and prints one JSON object: fitness, targets reached, final position, evaluations per second.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Evaluate a robot file on the point-navigation task"};
  std::string robot_path;
  std::string config_path;  // empty: the default configuration
  std::string mjcf_path;
  int threads = 0;
  int repeat = 1;
  app.add_option("robot", robot_path, "robot file (YAML: body and brain)")->required();
  app.add_option("--config", config_path, "configuration file (default: config/paper.yaml of lamarck_core)");
  app.add_option("--threads", threads, "simulation threads (0: all cores)")->check(CLI::NonNegativeNumber);
  app.add_option("--repeat", repeat, "evaluate the brain this many times (for timing)")->check(CLI::PositiveNumber);
  app.add_option("--mjcf", mjcf_path, "write the simulated MJCF model to this file");
  CLI11_PARSE(app, argc, argv);

  try {
    const lamarck::Config config = lamarck::loadConfig(lamarck_conversions::configPathOrDefault(config_path));
    const lamarck::RobotFile robot = lamarck::loadRobotFile(robot_path);
    const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules);
    const lamarck::Simulator simulator(body, config);
    if (!mjcf_path.empty()) {
      std::ofstream out(mjcf_path);
      out << simulator.mjcf();
      if (!out) {
        throw std::runtime_error("cannot write " + mjcf_path);
      }
    }
    const std::vector<std::vector<double>> batch(static_cast<std::size_t>(repeat), robot.brain);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<lamarck::EvaluationResult> results = simulator.evaluate(batch, config.task, threads);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const lamarck::EvaluationResult& r = results.front();
    nlohmann::json out;
    out["robot"] = robot.name;
    out["fitness"] = r.stable ? nlohmann::json(r.fitness) : nlohmann::json(nullptr);
    out["stable"] = r.stable;
    if (!r.stable) {
      out["problem"] = r.problem;
    }
    out["targets_reached"] = r.targets_reached;
    out["final_position"] = {r.final_position[0], r.final_position[1], r.final_position[2]};
    out["distance"] = std::hypot(r.final_position[0], r.final_position[1]);
    out["evaluations"] = repeat;
    out["threads"] = threads;
    out["seconds"] = seconds;
    out["seconds_per_evaluation"] = seconds / repeat;
    out["evaluations_per_second"] = repeat / seconds;
    // Time inside mj_step alone, per evaluation: with one thread, seconds_per_evaluation over
    // this is what the controller, steering, sampling and setting up add to the physics.
    double stepping = 0.0;
    for (const lamarck::EvaluationResult& result : results) {
      stepping += result.stepping_seconds;
    }
    out["stepping_seconds_per_evaluation"] = stepping / repeat;
    out["timestep"] = config.physics.timestep;
    out["integrator"] = lamarck::enumName(config.physics.integrator);
    std::cout << out.dump() << std::endl;
    return r.stable ? 0 : 3;
  } catch (const std::exception& e) {
    nlohmann::json out;
    out["error"] = e.what();
    std::cout << out.dump() << std::endl;
    std::cerr << "evaluate: " << e.what() << std::endl;
    return 2;
  }
}

// learn ROBOT_FILE [--seed S] [--threads N] [--config FILE] [--out LEARNED.yaml]
//
// Learns a robot file's brain with RevDE, simulating in this process (no ROS master), and
// prints JSON: fitness before and after learning, evaluations, wall time.
#include <CLI/CLI.hpp>
#include <chrono>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/learning.hpp"
#include "lamarck_core/robot_file.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Learn a robot file's brain with RevDE"};
  std::string robot_path;
  std::string config_path;  // empty: the default configuration
  std::string out_path;
  std::uint64_t seed = 1;
  int threads = 0;
  app.add_option("robot", robot_path, "robot file (YAML: body and inherited brain)")->required();
  app.add_option("--seed", seed, "RevDE's seed");
  app.add_option("--threads", threads, "simulation threads (0: all cores)");
  app.add_option("--config", config_path, "configuration file (default: config/paper.yaml of lamarck_core)");
  app.add_option("--out", out_path, "write the robot with its learned brain to this file");
  CLI11_PARSE(app, argc, argv);
  try {
    const lamarck::Config config = lamarck::loadConfig(lamarck_conversions::configPathOrDefault(config_path));
    lamarck::RobotFile robot = lamarck::loadRobotFile(robot_path);
    const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules);
    const auto start = std::chrono::steady_clock::now();
    lamarck::LearningOutcome outcome;
    if (body.hinges().empty()) {
      outcome = lamarck::learnBrain(body, robot.brain, seed, config, nullptr);
    } else {
      const lamarck::Simulator simulator(body, config);
      outcome = lamarck::learnBrain(body, robot.brain, seed, config,
                                    lamarck::inProcessEvaluator(simulator, config.task, threads));
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    nlohmann::json out;
    out["robot"] = robot.name;
    out["learned"] = outcome.learned;
    out["fitness_before"] = outcome.fitness_before;
    out["fitness_after"] = outcome.fitness_after;
    out["evaluations"] = outcome.evaluations;
    out["seed"] = seed;
    out["threads"] = threads;
    out["seconds"] = seconds;
    out["evaluations_per_second"] = seconds > 0.0 ? outcome.evaluations / seconds : 0.0;
    out["best_fitness_history"] = outcome.best_fitness_history;
    out["weights"] = outcome.weights;
    if (!out_path.empty()) {
      robot.brain = outcome.weights;
      std::ofstream file(out_path);
      file << lamarck::robotFileToYaml(robot);
      if (!file) {
        throw std::runtime_error("cannot write " + out_path);
      }
    }
    std::cout << out.dump() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    nlohmann::json out;
    out["error"] = e.what();
    std::cout << out.dump() << std::endl;
    std::cerr << "learn: " << e.what() << std::endl;
    return 2;
  }
}

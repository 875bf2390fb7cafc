// timestep_study --csv FILE [--seed S] [--robots N] [--threads T] [--duration D]
//                [--config FILE] [--robot-dir DIR] [--screen-timestep DT] [--screen-integrator NAME]
//
// The simulations of the physics timestep study (docs/timestep_study.md).
// lamarck_sim/scripts/timestep_study.sh runs it and then timestep_study_report.py, which computes
// the study's statistics, tables and choice from the CSV this program writes.
//
// A fixed set of robots (the example robot files plus random bodies with random N(0, 1) CPG
// brains that are seen to move) is simulated at the paper's setting, 0.0005 s RK4, which is
// the reference, at 0.00025 s RK4, which measures the reference's own numerical noise, and at
// every candidate setting (larger timesteps, other integrators, joint armature). Each
// evaluation runs in one thread and is timed alone. The CSV has one row per robot and setting:
// the setting, its role (reference, noise, armature_reference: the reference of the settings
// with its armature, which change the model itself; or candidate), the robot, its fitness, the
// core's final distance from the start, whether the simulation stayed stable, and the seconds
// the evaluation took; "# key: value" lines before the header give the study's parameters.
// Progress goes to stderr.
//
// Random robots are kept only when they end more than 0.1 m from the start at a screening
// setting (default 0.0005 s Euler: cheap, and close to the reference; a coarse RK4 step is a
// bad screen, because robots that blow up numerically look like robots that move).
//
// Every random draw comes from lamarck::Rng streams derived from --seed, so with the same
// configuration and robot files the robot set (and so every fitness in the CSV) is the
// same on every rerun and for any --threads; only the timings vary.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/cpg.hpp"
#include "lamarck_core/random.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"
#include "lamarck_core/worker_pool.hpp"

namespace {

// Purposes of this program's random streams (deriveSeed coordinates).
constexpr std::uint64_t kStreamBody = 101;
constexpr std::uint64_t kStreamBrain = 102;
constexpr std::uint64_t kStreamOrder = 103;

constexpr int kBrainsPerBody = 3;              // brains tried on each random body while screening
constexpr double kMovingDistance = 0.1;        // m: a robot "moves" when it ends farther than this
constexpr int kCandidateBodiesPerRobot = 200;  // give up after this many random bodies per robot

struct Setting {
  double timestep = 0.0005;
  lamarck::Integrator integrator = lamarck::Integrator::kRk4;
  double armature = 0.0;
  const char* role = "candidate";  // or reference, noise, armature_reference (the CSV's role column)

  std::string label() const {
    std::ostringstream out;
    out << lamarck::enumName(integrator) << " " << timestep << " s";
    if (armature > 0.0) {
      out << ", armature " << armature;
    }
    return out.str();
  }
};

struct Robot {
  std::string name;
  std::string origin;  // "file" or "random"
  lamarck::Body body;
  std::vector<double> brain;
};

struct Outcome {
  double fitness = std::numeric_limits<double>::quiet_NaN();
  double distance = 0.0;  // final xy distance of the core from the start
  bool stable = false;
  std::string problem;
  double seconds = 0.0;  // wall time of the single-threaded evaluation
};

lamarck::Config withSetting(const lamarck::Config& base, const Setting& s) {
  lamarck::Config c = base;
  c.physics.timestep = s.timestep;
  c.physics.integrator = s.integrator;
  c.physics.armature = s.armature;
  return c;
}

/// Simulates one robot with one setting in the calling thread and times the evaluation alone
/// (compiling the model is not part of an evaluation's cost: a sim server compiles once).
Outcome simulate(const Robot& robot, const lamarck::Config& config) {
  Outcome out;
  try {
    const lamarck::Simulator simulator(robot.body, config);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<lamarck::EvaluationResult> results = simulator.evaluate({robot.brain}, config.task, 1);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const lamarck::EvaluationResult& r = results.front();
    out.fitness = r.fitness;
    out.distance = std::hypot(r.final_position[0], r.final_position[1]);
    out.stable = r.stable && std::isfinite(r.fitness);
    out.problem = r.stable ? (std::isfinite(r.fitness) ? "" : "non-finite fitness") : r.problem;
  } catch (const std::exception& e) {
    out.stable = false;
    out.problem = e.what();
  }
  return out;
}

/// A random tree of 2..max modules: the core, then bricks and hinges at random open slots with
/// random rotations. Returns nothing for a body that Body::fromSpecs rejects, one in which two
/// modules claim the same grid cell (development never builds those: they would overlap in
/// space), or one without a hinge (it cannot move).
std::optional<lamarck::Body> randomBody(std::uint64_t seed, std::uint64_t index, int max_modules) {
  lamarck::Rng rng(lamarck::deriveSeed(seed, {kStreamBody, index}));
  const int most = std::max(2, std::min(10, max_modules));
  const int target = 2 + static_cast<int>(rng.below(static_cast<std::uint64_t>(most - 1)));
  std::vector<lamarck::ModuleSpec> specs{lamarck::ModuleSpec{0, 0, -1, 0}};
  struct OpenSlot {
    int parent;
    int slot;
  };
  std::vector<OpenSlot> open;
  const auto addSlots = [&open](int module, lamarck::ModuleType type) {
    for (int s = 0; s < lamarck::slotCount(type); ++s) {
      open.push_back(OpenSlot{module, s});
    }
  };
  addSlots(0, lamarck::ModuleType::kCore);
  while (static_cast<int>(specs.size()) < target && !open.empty()) {
    const auto pick = static_cast<std::size_t>(rng.below(open.size()));
    const OpenSlot at = open[pick];
    open.erase(open.begin() + static_cast<std::ptrdiff_t>(pick));
    const auto type = rng.bernoulli(0.5) ? lamarck::ModuleType::kHinge : lamarck::ModuleType::kBrick;
    const int rotation = static_cast<int>(rng.below(2));
    specs.push_back(lamarck::ModuleSpec{static_cast<int>(type), rotation, at.parent, at.slot});
    addSlots(static_cast<int>(specs.size()) - 1, type);
  }
  try {
    lamarck::Body body = lamarck::Body::fromSpecs(specs, max_modules);
    std::set<lamarck::GridPosition> cells;
    for (const lamarck::Module& m : body.modules()) {
      if (!cells.insert(m.grid).second) {
        return std::nullopt;
      }
    }
    if (body.hinges().empty()) {
      return std::nullopt;
    }
    return body;
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::vector<double> randomBrain(std::uint64_t seed, std::uint64_t body_index, std::uint64_t brain_index, int length) {
  lamarck::Rng rng(lamarck::deriveSeed(seed, {kStreamBrain, body_index, brain_index}));
  std::vector<double> brain(static_cast<std::size_t>(length));
  for (double& w : brain) {
    w = rng.normal(0.0, 1.0);
  }
  return brain;
}

/// The example robots in `dir` (*.yaml, in name order) that load and fit the configuration.
std::vector<Robot> fileRobots(const std::string& dir, const lamarck::Config& config) {
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      paths.push_back(entry.path());
    }
  }
  if (ec) {
    std::cerr << "timestep_study: no robot files read from " << dir << ": " << ec.message() << "\n";
  }
  std::sort(paths.begin(), paths.end());
  std::vector<Robot> robots;
  for (const auto& path : paths) {
    try {
      const lamarck::RobotFile file = lamarck::loadRobotFile(path.string());
      lamarck::Body body = lamarck::Body::fromSpecs(file.modules, config.robot.max_modules);
      const lamarck::CpgLayout layout = lamarck::CpgLayout::fromBody(body, config.cpg);
      const std::string problem = lamarck::checkWeights(layout, file.brain);
      if (!problem.empty()) {
        throw std::runtime_error("brain: " + problem);
      }
      if (body.hinges().empty()) {
        throw std::runtime_error("the body has no hinge");
      }
      robots.push_back(
          Robot{file.name.empty() ? path.stem().string() : file.name, "file", std::move(body), file.brain});
    } catch (const std::exception& e) {
      std::cerr << "timestep_study: skipping " << path.string() << ": " << e.what() << "\n";
    }
  }
  return robots;
}

/// Random bodies with random brains that end more than kMovingDistance from the start at the
/// screening setting, in candidate order (so the set does not depend on the thread count).
std::vector<Robot> movingRandomRobots(std::size_t wanted, std::uint64_t seed, const lamarck::Config& screen,
                                      int threads, std::size_t& bodies_screened) {
  std::vector<Robot> robots;
  const std::uint64_t last = static_cast<std::uint64_t>(kCandidateBodiesPerRobot) * std::max<std::size_t>(wanted, 1);
  std::uint64_t index = 0;
  bodies_screened = 0;
  while (robots.size() < wanted) {
    // One round: enough candidate bodies to keep the workers busy.
    struct Candidate {
      std::uint64_t index;
      std::vector<Robot> tries;  // the same body with kBrainsPerBody brains
    };
    std::vector<Candidate> round;
    const std::size_t round_size = std::max<std::size_t>(2, static_cast<std::size_t>(threads));
    while (round.size() < round_size && index < last) {
      const std::uint64_t i = index++;
      std::optional<lamarck::Body> body = randomBody(seed, i, screen.robot.max_modules);
      if (!body) {
        continue;
      }
      const int length = lamarck::CpgLayout::fromBody(*body, screen.cpg).parameterCount();
      Candidate c{i, {}};
      for (int b = 0; b < kBrainsPerBody; ++b) {
        c.tries.push_back(Robot{"random_" + std::to_string(i) + "_" + std::to_string(b), "random", *body,
                                randomBrain(seed, i, static_cast<std::uint64_t>(b), length)});
      }
      round.push_back(std::move(c));
    }
    if (round.empty()) {
      std::ostringstream out;
      out << "only " << robots.size() << " of " << wanted << " random robots moved more than " << kMovingDistance
          << " m after " << last << " candidate bodies";
      throw std::runtime_error(out.str());
    }
    std::vector<Outcome> outcomes(round.size() * kBrainsPerBody);
    lamarck::parallelFor(outcomes.size(), threads, [&](std::size_t k, int /*worker*/) {
      outcomes[k] = simulate(round[k / kBrainsPerBody].tries[k % kBrainsPerBody], screen);
    });
    for (std::size_t c = 0; c < round.size() && robots.size() < wanted; ++c) {
      ++bodies_screened;
      for (std::size_t b = 0; b < kBrainsPerBody; ++b) {
        const Outcome& o = outcomes[c * kBrainsPerBody + b];
        if (o.stable && o.distance > kMovingDistance) {
          robots.push_back(round[c].tries[b]);
          break;
        }
      }
    }
    std::cerr << "screening: " << robots.size() << " of " << wanted << " moving random robots after " << bodies_screened
              << " bodies\n";
  }
  return robots;
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) {
    return "n/a";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

/// The shortest text that reads back as the same double ("nan" and "inf" included).
std::string exact(double v) {
  std::array<char, 32> text{};
  const std::to_chars_result written =
      std::to_chars(text.data(), text.data() + text.size(), v, std::chars_format::general);
  return {text.data(), written.ptr};
}

/// A CSV field that cannot split its row: commas become semicolons, line breaks spaces.
std::string csvField(std::string text) {
  for (char& c : text) {
    c = c == ',' ? ';' : (c == '\n' || c == '\r') ? ' ' : c;
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Simulate robots at 0.0005 s RK4 and at candidate physics settings, and write the timestep study's CSV"};
  std::uint64_t seed = 1;
  int robot_count = 30;
  int threads = 2;
  double duration = 40.0;
  std::string config_path;  // empty: the default configuration
  std::string robot_dir;
  std::string csv_path;
  double screen_timestep = 0.0005;
  std::string screen_integrator = "Euler";
  app.add_option("--csv", csv_path, "write every robot's outcome at every setting to this CSV file")->required();
  app.add_option("--seed", seed, "seed of the random robots");
  app.add_option("--robots", robot_count, "number of robots (example files first, then random ones)")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "evaluations run in parallel (each single-threaded)")
      ->check(CLI::PositiveNumber);
  app.add_option("--duration", duration, "simulated seconds per evaluation")->check(CLI::PositiveNumber);
  app.add_option("--config", config_path, "configuration file (the task and the robot modules)");
  app.add_option("--robot-dir", robot_dir, "directory of example robot files (default: robots/ beside the config)");
  app.add_option("--screen-timestep", screen_timestep, "timestep of the screening of random robots")
      ->check(CLI::PositiveNumber);
  app.add_option("--screen-integrator", screen_integrator, "integrator of the screening (Euler, RK4, implicit)");
  CLI11_PARSE(app, argc, argv);

  try {
    config_path = lamarck_conversions::configPathOrDefault(config_path);
    lamarck::Config config = lamarck::loadConfig(config_path);
    config.task.duration = duration;
    lamarck::validateTask(config.task);
    if (robot_dir.empty()) {
      robot_dir = (std::filesystem::path(config_path).parent_path() / "robots").string();
    }

    using lamarck::Integrator;
    const Setting screening{screen_timestep, lamarck::parseEnum<Integrator>("--screen-integrator", screen_integrator),
                            0.0};
    // The reference first: the report's speed-ups are against the first setting's cost.
    std::vector<Setting> settings{{0.0005, Integrator::kRk4, 0.0, "reference"},
                                  {0.00025, Integrator::kRk4, 0.0, "noise"}};
    for (double dt : {0.001, 0.002, 0.0025, 0.004, 0.005}) {
      settings.push_back(Setting{dt, Integrator::kRk4, 0.0});
    }
    for (const Integrator integrator : {Integrator::kEuler, Integrator::kImplicit}) {
      for (double dt : {0.0005, 0.001, 0.002, 0.004}) {
        settings.push_back(Setting{dt, integrator, 0.0});
      }
    }
    // Armature changes the model itself: its effect alone at the reference timestep (which is
    // also the reference of the armature settings), and the larger timesteps it is meant to make
    // stable.
    settings.push_back(Setting{0.0005, Integrator::kRk4, 0.002, "armature_reference"});
    for (const Setting& s : std::vector<Setting>{{0.002, Integrator::kRk4, 0.002},
                                                 {0.0025, Integrator::kRk4, 0.002},
                                                 {0.004, Integrator::kRk4, 0.002},
                                                 {0.005, Integrator::kRk4, 0.002},
                                                 {0.002, Integrator::kEuler, 0.002},
                                                 {0.004, Integrator::kEuler, 0.002},
                                                 {0.002, Integrator::kImplicit, 0.002},
                                                 {0.004, Integrator::kImplicit, 0.002}}) {
      settings.push_back(s);
    }
    std::vector<Setting> checked = settings;
    checked.push_back(screening);
    for (const Setting& s : checked) {
      lamarck::validateConfig(withSetting(config, s));
      lamarck::stepsPer(1.0 / config.task.control_rate, s.timestep, "control");
      lamarck::stepsPer(1.0 / config.task.sample_rate, s.timestep, "sample");
    }
    // Fail before hours of simulation rather than after them.
    std::ofstream csv(csv_path);
    if (!csv) {
      throw std::runtime_error("cannot write " + csv_path);
    }

    // The robots.
    std::vector<Robot> robots = fileRobots(robot_dir, config);
    const std::size_t from_files = robots.size();
    const std::size_t wanted_random = robots.size() < static_cast<std::size_t>(robot_count)
                                          ? static_cast<std::size_t>(robot_count) - robots.size()
                                          : 0;
    std::size_t bodies_screened = 0;
    std::vector<Robot> random =
        movingRandomRobots(wanted_random, seed, withSetting(config, screening), threads, bodies_screened);
    for (Robot& r : random) {
      robots.push_back(std::move(r));
    }
    std::cerr << "robots: " << robots.size() << " (" << from_files << " from " << robot_dir << ", " << random.size()
              << " random)\n";

    // Every (robot, setting) evaluation, in a seeded random order so that a slow spell of the
    // machine does not fall on one setting alone.
    const std::size_t n_robots = robots.size();
    const std::size_t n_settings = settings.size();
    std::vector<std::vector<Outcome>> outcome(n_settings, std::vector<Outcome>(n_robots));
    lamarck::Rng order_rng(lamarck::deriveSeed(seed, {kStreamOrder}));
    const std::vector<int> order = order_rng.permutation(static_cast<int>(n_settings * n_robots));
    std::atomic<std::size_t> done{0};
    std::mutex print_mutex;
    const auto study_start = std::chrono::steady_clock::now();
    lamarck::parallelFor(order.size(), threads, [&](std::size_t k, int /*worker*/) {
      const auto job = static_cast<std::size_t>(order[k]);
      const std::size_t s = job / n_robots;
      const std::size_t r = job % n_robots;
      outcome[s][r] = simulate(robots[r], withSetting(config, settings[s]));
      const std::size_t finished = ++done;
      const std::lock_guard<std::mutex> lock(print_mutex);
      const Outcome& o = outcome[s][r];
      std::cerr << "[" << finished << "/" << order.size() << "] " << settings[s].label() << "  " << robots[r].name
                << "  F = " << (o.stable ? fixed(o.fitness, 4) : "unstable: " + o.problem) << "  "
                << fixed(o.seconds, 3) << " s  ("
                << fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - study_start).count(), 0)
                << " s elapsed)\n";
    });

    csv << "# seed: " << seed << "\n"
        << "# threads: " << threads << "\n"
        << "# duration: " << exact(config.task.duration) << "\n"
        << "# config: " << config_path << "\n"
        << "# bodies_screened: " << bodies_screened << "\n"
        << "# brains_per_body: " << kBrainsPerBody << "\n"
        << "# moving_distance: " << exact(kMovingDistance) << "\n"
        << "# screen_timestep: " << exact(screening.timestep) << "\n"
        << "# screen_integrator: " << lamarck::enumName(screening.integrator) << "\n"
        << "setting,role,timestep,integrator,armature,robot,origin,modules,hinges,fitness,distance,stable,seconds,"
           "problem\n";
    for (std::size_t s = 0; s < n_settings; ++s) {
      for (std::size_t r = 0; r < n_robots; ++r) {
        const Outcome& o = outcome[s][r];
        csv << s << "," << settings[s].role << "," << exact(settings[s].timestep) << ","
            << lamarck::enumName(settings[s].integrator) << "," << exact(settings[s].armature) << ","
            << csvField(robots[r].name) << "," << robots[r].origin << "," << robots[r].body.size() << ","
            << robots[r].body.hinges().size() << "," << exact(o.fitness) << "," << exact(o.distance) << ","
            << (o.stable ? 1 : 0) << "," << exact(o.seconds) << "," << csvField(o.problem) << "\n";
      }
    }
    csv.close();
    if (!csv) {
      throw std::runtime_error("cannot write " + csv_path);
    }
    std::cerr << "timestep_study: " << n_settings * n_robots << " evaluations written to " << csv_path << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "timestep_study: " << e.what() << std::endl;
    return 2;
  }
}

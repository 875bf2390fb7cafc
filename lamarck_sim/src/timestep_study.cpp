// timestep_study [--seed S] [--robots N] [--threads T] [--duration D] [--config FILE]
//                [--robot-dir DIR] [--details FILE.csv] [--screen-timestep DT]
//                [--screen-integrator NAME]
//
// Chooses the physics timestep and integrator by measurement (README, "Physics timestep").
//
// A fixed set of robots (the example robot files plus random bodies with random N(0, 1) CPG
// brains that are seen to move) is simulated at the paper's setting, 0.0005 s RK4, which is
// the reference, and at 0.00025 s RK4, which measures the reference's own numerical noise.
// Then every candidate setting (larger timesteps, other integrators, joint armature) is
// compared with the reference over the same robots: rank correlation, absolute fitness
// differences, unstable simulations, and the cost of one single-threaded evaluation.
// A setting passes when
//   (a) Spearman's rank correlation with the reference is at least 0.95,
//   (b) the median |F - F_ref| is at most min(3 x noise floor, 0.05),
//   (c) no robot's simulation went unstable;
// the fastest passing setting is the choice. Settings with joint armature change the model
// itself, so they are also compared with the reference at the same armature (a second table,
// for information). The markdown tables go to stdout, progress to stderr.
//
// Random robots are kept only when they end more than 0.1 m from the start at a screening
// setting (default 0.0005 s Euler: cheap, and close to the reference; a coarse RK4 step is a
// bad screen, because robots that blow up numerically look like robots that move).
//
// Every random draw comes from lamarck::Rng streams derived from --seed, so with the same
// configuration and robot files the robot set (and so every fitness in the table) is the
// same on every rerun and for any --threads; only the timings vary.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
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
#include <numeric>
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

constexpr int kBrainsPerBody = 3;        // brains tried on each random body while screening
constexpr double kMovingDistance = 0.1;  // m: a robot "moves" when it ends farther than this
constexpr double kMinSpearman = 0.95;    // criterion (a)
constexpr double kNoiseFactor = 3.0;     // criterion (b): median |dF| <= min(3 noise, 0.05)
constexpr double kMaxMedianDifference = 0.05;
constexpr int kCandidateBodiesPerRobot = 200;  // give up after this many random bodies per robot
constexpr double kFlownOff = 10.0;             // m: a core this far from the start has blown up

struct Setting {
  double timestep = 0.0005;
  lamarck::Integrator integrator = lamarck::Integrator::kRk4;
  double armature = 0.0;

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

double median(std::vector<double> v) {
  if (v.empty()) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Ranks 1..n, tied values sharing the average of their ranks.
std::vector<double> averageRanks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&v](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> ranks(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) {
      ++j;
    }
    const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (std::size_t k = i; k <= j; ++k) {
      ranks[order[k]] = rank;
    }
    i = j + 1;
  }
  return ranks;
}

/// Spearman's rank correlation: Pearson's correlation of the average ranks (NaN when either
/// side is constant or fewer than two pairs exist).
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const std::vector<double> ra = averageRanks(a);
  const std::vector<double> rb = averageRanks(b);
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
  const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - ma) * (rb[i] - mb);
    saa += (ra[i] - ma) * (ra[i] - ma);
    sbb += (rb[i] - mb) * (rb[i] - mb);
  }
  if (saa <= 0.0 || sbb <= 0.0) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return sab / std::sqrt(saa * sbb);
}

struct Row {
  Setting setting;
  double cost = 0.0;
  int flown_off = 0;
  double speedup = 0.0;
  double rho = 0.0;
  double median_diff = 0.0;
  double max_diff = 0.0;
  int unstable = 0;
  int compared = 0;
  bool pass = false;
};

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) {
    return "n/a";
  }
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << v;
  return out.str();
}

/// Compares one setting's outcomes with a reference's, over the robots stable in both. The
/// cost is the median over the stable evaluations (an unstable one stops early).
Row compare(const Setting& setting, const std::vector<Outcome>& outcomes, const std::vector<Outcome>& ref) {
  Row row;
  row.setting = setting;
  std::vector<double> seconds;
  std::vector<double> all_seconds;
  std::vector<double> a;
  std::vector<double> b;
  std::vector<double> diffs;
  for (std::size_t r = 0; r < outcomes.size(); ++r) {
    const Outcome& o = outcomes[r];
    all_seconds.push_back(o.seconds);
    if (!o.stable) {
      ++row.unstable;
      continue;
    }
    seconds.push_back(o.seconds);
    row.flown_off += o.distance > kFlownOff ? 1 : 0;
    if (!ref[r].stable) {
      continue;
    }
    a.push_back(ref[r].fitness);
    b.push_back(o.fitness);
    diffs.push_back(std::fabs(o.fitness - ref[r].fitness));
  }
  row.compared = static_cast<int>(diffs.size());
  row.cost = median(seconds.empty() ? all_seconds : seconds);
  row.rho = spearman(a, b);
  row.median_diff = median(diffs);
  row.max_diff =
      diffs.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(diffs.begin(), diffs.end());
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Choose the physics timestep and integrator by comparing fitness with 0.0005 s RK4"};
  std::uint64_t seed = 1;
  int robot_count = 30;
  int threads = 2;
  double duration = 40.0;
  std::string config_path;  // empty: the default configuration
  std::string robot_dir;
  std::string details_path;
  double screen_timestep = 0.0005;
  std::string screen_integrator = "Euler";
  app.add_option("--seed", seed, "seed of the random robots");
  app.add_option("--robots", robot_count, "number of robots (example files first, then random ones)")
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", threads, "evaluations run in parallel (each single-threaded)")
      ->check(CLI::PositiveNumber);
  app.add_option("--duration", duration, "simulated seconds per evaluation")->check(CLI::PositiveNumber);
  app.add_option("--config", config_path, "configuration file (the task and the robot modules)");
  app.add_option("--robot-dir", robot_dir, "directory of example robot files (default: robots/ beside the config)");
  app.add_option("--details", details_path, "also write every robot's fitness per setting to this CSV file");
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
    const Setting reference{0.0005, Integrator::kRk4, 0.0};
    const Setting fine{0.00025, Integrator::kRk4, 0.0};
    const Setting screening{screen_timestep, lamarck::parseEnum<Integrator>("--screen-integrator", screen_integrator),
                            0.0};
    std::vector<Setting> settings{reference, fine};
    for (double dt : {0.001, 0.002, 0.0025, 0.004, 0.005}) {
      settings.push_back(Setting{dt, Integrator::kRk4, 0.0});
    }
    for (const Integrator integrator : {Integrator::kEuler, Integrator::kImplicit}) {
      for (double dt : {0.0005, 0.001, 0.002, 0.004}) {
        settings.push_back(Setting{dt, integrator, 0.0});
      }
    }
    // Armature changes the model itself: its effect alone at the reference timestep, and the
    // larger timesteps it is meant to make stable.
    settings.push_back(Setting{0.0005, Integrator::kRk4, 0.002});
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

    // Robots whose reference is unstable cannot be compared; they are reported and left out.
    const std::vector<Outcome>& ref = outcome[0];
    std::vector<std::size_t> comparable;
    for (std::size_t r = 0; r < n_robots; ++r) {
      if (ref[r].stable) {
        comparable.push_back(r);
      } else {
        std::cerr << "timestep_study: the reference is unstable for " << robots[r].name << ": " << ref[r].problem
                  << "\n";
      }
    }
    int moving = 0;
    for (std::size_t r : comparable) {
      moving += ref[r].distance > kMovingDistance ? 1 : 0;
    }
    std::vector<double> noise_diffs;
    for (std::size_t r : comparable) {
      if (outcome[1][r].stable) {
        noise_diffs.push_back(std::fabs(outcome[1][r].fitness - ref[r].fitness));
      }
    }
    const double noise_floor = median(noise_diffs);
    const double threshold = std::min(kNoiseFactor * noise_floor, kMaxMedianDifference);

    std::vector<Row> rows;
    for (std::size_t s = 0; s < n_settings; ++s) {
      Row row = compare(settings[s], outcome[s], ref);
      row.pass = row.rho >= kMinSpearman && row.median_diff <= threshold && row.unstable == 0;
      rows.push_back(row);
    }
    for (Row& row : rows) {
      row.speedup = rows.front().cost / row.cost;
    }

    std::cout << "# Physics timestep study\n\n"
              << "- robots: " << n_robots << " (" << from_files << " example robot files, " << random.size()
              << " random bodies with N(0, 1) CPG brains, seed " << seed << "; " << bodies_screened
              << " random bodies screened at " << screening.label() << ", up to " << kBrainsPerBody
              << " brains each, keeping those that end > " << kMovingDistance << " m from the start)\n"
              << "- task: " << config.task.duration << " s per evaluation, config " << config_path << "\n"
              << "- moving > " << kMovingDistance << " m in the reference: " << moving << " of " << comparable.size()
              << (comparable.size() < n_robots ? " (robots with an unstable reference left out)" : "") << "\n"
              << "- reference: " << reference.label() << "; noise floor, median |F(" << fine.label()
              << ") - F(reference)|: " << fixed(noise_floor, 5) << "\n"
              << "- pass: Spearman >= " << kMinSpearman << ", median |dF| <= min(" << kNoiseFactor << " x noise floor, "
              << kMaxMedianDifference << ") = " << fixed(threshold, 5) << ", no unstable robot\n"
              << "- cost: median wall time of one single-threaded evaluation (stable ones), " << threads
              << " evaluations in parallel; speed-up = reference cost / cost\n"
              << "- unstable: MuJoCo warning or NaN; \"> " << kFlownOff
              << " m\": stable by that test but the core ended farther than " << kFlownOff
              << " m away, a numerical blow-up (not a pass criterion)\n\n";
    const auto printTable = [](const std::vector<Row>& table, bool with_pass) {
      std::cout
          << "| setting | cost per evaluation (s) | speed-up | Spearman | median abs dF | max abs dF | unstable | > "
          << kFlownOff << " m |" << (with_pass ? " pass |" : "") << "\n"
          << "|---|---:|---:|---:|---:|---:|---:|---:|" << (with_pass ? "---|" : "") << "\n";
      for (const Row& row : table) {
        std::cout << "| " << row.setting.label() << " | " << fixed(row.cost, 3) << " | " << fixed(row.speedup, 2)
                  << " | " << fixed(row.rho, 4) << " | " << fixed(row.median_diff, 4) << " | " << fixed(row.max_diff, 4)
                  << " | " << row.unstable << " | " << row.flown_off << " |"
                  << (with_pass ? (row.pass ? " yes |" : " no |") : "") << "\n";
      }
    };
    printTable(rows, true);

    // For information: armature changes the model, so compare its settings with the reference
    // at the same armature as well (no noise floor is measured for that model).
    for (std::size_t a = 0; a < n_settings; ++a) {
      const Setting& base = settings[a];
      if (base.armature <= 0.0 || base.timestep != reference.timestep || base.integrator != reference.integrator) {
        continue;
      }
      std::vector<Row> armature_rows;
      for (std::size_t s = 0; s < n_settings; ++s) {
        if (settings[s].armature == base.armature) {
          Row row = compare(settings[s], outcome[s], outcome[a]);
          row.speedup = rows.front().cost / row.cost;
          armature_rows.push_back(row);
        }
      }
      std::cout << "\nFor information, the armature settings against " << base.label()
                << " as their reference (speed-up still against " << reference.label() << "):\n\n";
      printTable(armature_rows, false);
    }

    const Row* choice = nullptr;
    for (const Row& row : rows) {
      if (row.pass && (choice == nullptr || row.cost < choice->cost)) {
        choice = &row;
      }
    }
    std::cout << "\n";
    if (choice == nullptr) {
      std::cout << "choice: none (not even the reference passed)\n";
    } else {
      std::cout << "choice: timestep " << choice->setting.timestep << " integrator "
                << lamarck::enumName(choice->setting.integrator) << " armature " << choice->setting.armature << "\n";
    }

    if (!details_path.empty()) {
      std::ofstream csv(details_path);
      csv << "robot,origin,modules,hinges,timestep,integrator,armature,fitness,distance,stable,seconds,problem\n";
      csv << std::setprecision(10);
      for (std::size_t s = 0; s < n_settings; ++s) {
        for (std::size_t r = 0; r < n_robots; ++r) {
          const Outcome& o = outcome[s][r];
          std::string problem = o.problem;
          std::replace(problem.begin(), problem.end(), ',', ';');
          csv << robots[r].name << "," << robots[r].origin << "," << robots[r].body.size() << ","
              << robots[r].body.hinges().size() << "," << settings[s].timestep << ","
              << lamarck::enumName(settings[s].integrator) << "," << settings[s].armature << "," << o.fitness << ","
              << o.distance << "," << (o.stable ? 1 : 0) << "," << o.seconds << "," << problem << "\n";
        }
      }
      if (!csv) {
        throw std::runtime_error("cannot write " + details_path);
      }
    }
    return choice == nullptr ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "timestep_study: " << e.what() << std::endl;
    return 2;
  }
}

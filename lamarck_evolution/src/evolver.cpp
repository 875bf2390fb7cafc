#include "lamarck_evolution/evolver.hpp"

#include <lamarck_msgs/Learn.h>
#include <lamarck_msgs/Progress.h>
#include <ros/master.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_conversions/default_config.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_conversions/run_messages.hpp"
#include "lamarck_core/progress.hpp"
#include "lamarck_core/request_cost.hpp"
#include "lamarck_evolution/bag_repair.hpp"

namespace lamarck_evolution {

namespace {

std::string isoNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

/// The simulation threads of every sim server the master knows: the ~simulation_threads of each
/// node that offers a ServerInfo service. Only the master is asked (a frozen server would never
/// answer a call); a server that died without unregistering is still counted.
std::uint32_t simServerThreads() {
  XmlRpc::XmlRpcValue args;
  XmlRpc::XmlRpcValue result;
  XmlRpc::XmlRpcValue payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, false) || payload.size() < 3) {
    return 0;
  }
  const std::string suffix = "/server_info";
  std::uint32_t threads = 0;
  XmlRpc::XmlRpcValue& services = payload[2];
  for (int k = 0; k < services.size(); ++k) {
    const std::string name = services[k][0];
    if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    XmlRpc::XmlRpcValue& nodes = services[k][1];
    for (int n = 0; n < nodes.size(); ++n) {
      int node_threads = 0;
      if (ros::param::get(static_cast<std::string>(nodes[n]) + "/simulation_threads", node_threads) &&
          node_threads > 0) {
        threads += static_cast<std::uint32_t>(node_threads);
      }
    }
  }
  return threads;
}

/// Warns when one evaluation costs more than 10 times one of paper.yaml's: a timestep or duration
/// off by a factor in an experiment file makes a run that much slower without any other sign.
void warnAboutCost(const lamarck::Config& config) {
  constexpr double kWarnRatio = 10.0;
  lamarck::Config paper;
  try {
    paper = lamarck::loadConfig(lamarck_conversions::defaultConfigPath());
  } catch (const std::exception& e) {
    ROS_WARN("evolver: cannot compare the experiment's cost with paper.yaml's: %s", e.what());
    return;
  }
  const double steps = lamarck::stepsPerEvaluation(config.task.duration, config.physics.timestep);
  const double paper_steps = lamarck::stepsPerEvaluation(paper.task.duration, paper.physics.timestep);
  if (steps > kWarnRatio * paper_steps) {
    ROS_WARN(
        "evolver: one evaluation takes %.3g physics steps (task.duration %g s / physics.timestep %g s), %.0f times "
        "paper.yaml's %.3g: the run is that much slower; check the experiment file",
        steps, config.task.duration, config.physics.timestep, steps / paper_steps, paper_steps);
  }
}

}  // namespace

Evolver::Evolver(ros::NodeHandle& nh, ros::NodeHandle& private_nh) : started_(ros::WallTime::now()) {
  using lamarck_conversions::above;
  using lamarck_conversions::atLeast;
  // Every parameter is read and checked before the experiment file or the bag is.
  const std::string config_path =
      lamarck_conversions::readString(private_nh, "config", lamarck_conversions::defaultConfigPath());
  const std::string mode = lamarck_conversions::readString(private_nh, "mode", "lamarckian");
  const int seed = lamarck_conversions::readInt(private_nh, "seed", 1, 0);
  const std::string bag = lamarck_conversions::readString(private_nh, "bag", "");
  learners_ = lamarck_conversions::readNameList(private_nh, "learners", {"learn"});
  max_in_flight_ = lamarck_conversions::readInt(private_nh, "max_in_flight", 0, 0);
  // A Learn request's deadline: the measured time of one learning times a factor, so that a
  // frozen learner is noticed; a dead one fails at once.
  dispatch_.first_deadline = 3600.0;
  dispatch_.deadline_floor = 60.0;
  dispatch_ = lamarck_conversions::readDeadlines(private_nh, "learn_", dispatch_);
  progress_min_interval_ =
      lamarck_conversions::readDouble(private_nh, "progress_min_interval", kDefaultProgressMinInterval, atLeast(0.0));
  progress_max_interval_ =
      lamarck_conversions::readDouble(private_nh, "progress_max_interval", kDefaultProgressMaxInterval, above(0.0));
  lamarck::ProgressClock(progress_min_interval_, progress_max_interval_, 0.0);  // throws on min > max
  if (bag.empty()) {
    throw std::runtime_error("~bag (the run's bag file) must be given");
  }
  if (learners_.empty()) {
    throw std::runtime_error("~learners lists no Learn service");
  }
  try {
    mode_ = lamarck::parseEvolutionMode(mode);
  } catch (const std::invalid_argument& e) {
    throw lamarck_conversions::ParameterError(std::string("~mode: ") + e.what());
  }
  config_ = lamarck::loadConfig(config_path);
  if (max_in_flight_ == 0) {
    max_in_flight_ = config_.evolution.offspring;  // a whole generation
  }
  dispatch_.max_in_flight = max_in_flight_;
  seed_ = static_cast<std::uint64_t>(seed);
  config_yaml_ = lamarck::configToYaml(config_);
  evolution_ = std::make_unique<lamarck::Evolution>(config_, mode_, seed_);
  warnAboutCost(config_);
  progress_ = nh.advertise<lamarck_msgs::Progress>("progress", 10, true);
  for (const std::string& learner : learners_) {
    const std::string topic = lamarck_conversions::siblingName(learner, "evaluations_done");
    count_subscribers_.push_back(nh.subscribe<lamarck_msgs::EvaluationCount>(
        topic, 10,
        [this, learner](const lamarck_msgs::EvaluationCount::ConstPtr& msg) { countEvaluations(learner, *msg); }));
  }

  if (std::ifstream(bag).good()) {
    try {
      previous_ = readRun(bag);
    } catch (const std::runtime_error& e) {
      // Killed during a write (or a power loss): keep the torn file, continue from what it holds.
      ROS_WARN("evolver: %s; recovering it", e.what());
      const BagRepair repair = repairTornBag(bag);
      ROS_WARN(
          "evolver: recovered %zu messages of the run into %s (%zu others dropped%s%s); the torn file is kept as %s",
          repair.messages, bag.c_str(), repair.dropped, repair.stopped.empty() ? "" : "; the scan stopped at ",
          repair.stopped.c_str(), repair.kept.c_str());
      previous_ = readRun(bag);
    }
    if (!previous_.info) {
      throw std::runtime_error("the bag " + bag + " holds no run information; not a run of this suite");
    }
    const lamarck_msgs::RunInfo& info = *previous_.info;
    std::string recorded_experiment;
    try {
      recorded_experiment = lamarck::configToYaml(lamarck::parseRecordedConfig(info.config_yaml));
    } catch (const std::exception& e) {
      recorded_experiment = "unreadable: " + std::string(e.what());
    }
    if (info.mode != mode || info.seed != seed_ || recorded_experiment != config_yaml_) {
      throw std::runtime_error("the bag " + bag + " holds a different run (mode " + info.mode + ", seed " +
                               std::to_string(info.seed) + ", or another configuration); give a new bag path");
    }
    if (!previous_.generations.empty()) {
      previous_wall_seconds_ = previous_.generations.rbegin()->second.wall_seconds;
    }
    recorder_ = std::make_unique<RunRecorder>(bag, true);
    ROS_INFO("evolver: resuming %s: %zu individuals and %zu generations recorded", bag.c_str(),
             previous_.individuals.size(), previous_.generations.size());
  } else {
    const std::filesystem::path parent = std::filesystem::path(bag).parent_path();
    if (!parent.empty()) {
      std::filesystem::create_directories(parent);
    }
    recorder_ = std::make_unique<RunRecorder>(bag, false);
    lamarck_msgs::RunInfo info;
    info.mode = mode;
    info.seed = seed_;
    info.config_yaml = config_yaml_;
    info.started = isoNow();
    recorder_->write(kRunInfoTopic, info);
  }
  ROS_INFO("evolver: %s run, seed %d, %d generations of %d offspring (population %d), %d in flight over %zu learner(s)",
           mode.c_str(), seed, config_.evolution.generations, config_.evolution.offspring, config_.evolution.population,
           max_in_flight_, learners_.size());
}

void Evolver::setGenerationSettings(std::uint32_t generation) {
  // The generation's environment is part of the settings, and so of their digest: every sim
  // server of a generation runs the same world.
  settings_ = lamarck::simulationSettingsYaml(lamarck::generationConfig(config_, seed_, generation));
  settings_digest_ = lamarck::settingsDigest(settings_);
}

LearnDispatcher& Evolver::learners() {
  if (learners_dispatcher_) {
    return *learners_dispatcher_;
  }
  std::vector<LearnDispatcher::Server> servers;
  for (const std::string& name : learners_) {
    LearnDispatcher::Server server;
    server.name = name;
    server.concurrent_calls = max_in_flight_;
    server.call = [name](const std::vector<LearnJob>& jobs) {
      std::vector<lamarck_msgs::Learn::Response> responses;
      for (const LearnJob& job : jobs) {
        lamarck_msgs::Learn srv;
        srv.request = *job;
        if (!ros::service::call(name, srv)) {
          throw std::runtime_error("the call to " + name + " failed");
        }
        const std::string& digest = job->settings_digest;
        if (!srv.response.settings_digest.empty() && srv.response.settings_digest != digest) {
          throw lamarck::IncompatibleServer("it learned with settings " + srv.response.settings_digest +
                                            ", not this run's " + digest);
        }
        if (!srv.response.success) {
          switch (srv.response.failure) {
            case lamarck_msgs::Learn::Response::INCOMPATIBLE:
              throw lamarck::IncompatibleServer(srv.response.message);
            case lamarck_msgs::Learn::Response::FAULT:
              throw std::runtime_error(srv.response.message);  // another learner may manage
            default:
              throw lamarck::RejectedWork(srv.response.message);
          }
        }
        responses.push_back(srv.response);
      }
      return responses;
    };
    // A frozen learner still accepts connections (the kernel does): one that has a heartbeat
    // answers again only once it beats again.
    const std::shared_ptr<const LearnerReports> reports = learner_reports_;
    const double silence = dispatch_.silence_limit;
    server.probe = [name, reports, silence]() {
      const std::optional<LearnerReports::TimePoint> heard = reports->lastHeard(name);
      const bool beats =
          !heard || std::chrono::duration<double>(lamarck::DispatchClock::now() - *heard).count() < silence;
      return beats && ros::service::exists(name, false);
    };
    server.started = [name, reports](const std::vector<LearnJob>& jobs) {
      return reports->started(name, jobs.front()->request_key);
    };
    server.last_heard = [name, reports]() { return reports->lastHeard(name); };
    servers.push_back(std::move(server));
  }
  learners_dispatcher_ = std::make_unique<LearnDispatcher>(
      std::move(servers), dispatch_, [](const std::string& line) { ROS_WARN("evolver: %s", line.c_str()); });
  return *learners_dispatcher_;
}

bool Evolver::waitForOpenCalls(double timeout) const {
  return !learners_dispatcher_ || learners_dispatcher_->waitForCalls(timeout);
}

void Evolver::countEvaluations(const std::string& learner, const lamarck_msgs::EvaluationCount& msg) {
  const std::lock_guard<std::mutex> lock(counts_mutex_);
  // The learner's heartbeat, and the requests it has started (a Learn call's deadline runs from
  // then: a wait in the learner's queue is not a fault).
  learner_reports_->heard(learner, msg.started, lamarck::DispatchClock::now());
  const auto [last, first] = last_counts_.try_emplace(learner, msg.evaluations);
  if (first) {
    return;
  }
  // A count below the last one is a learner started again, counting from 0.
  evaluations_simulated_ += msg.evaluations >= last->second ? msg.evaluations - last->second : msg.evaluations;
  last->second = msg.evaluations;
}

double Evolver::elapsedSeconds() const { return (ros::WallTime::now() - started_).toSec(); }

lamarck_msgs::Progress Evolver::publishProgress(std::uint32_t generation, std::size_t done, std::size_t total,
                                                bool finished) {
  lamarck_msgs::Progress msg;
  msg.mode = lamarck::evolutionModeName(mode_);
  msg.generation = generation;
  msg.generations = static_cast<std::uint32_t>(config_.evolution.generations);
  msg.individuals_done = static_cast<std::uint32_t>(done);
  msg.individuals_total = static_cast<std::uint32_t>(total);
  msg.best_fitness = best_so_far_;
  msg.mean_fitness = mean_so_far_;
  lamarck::ProgressCounts counts;
  counts.generation_done = done;
  counts.generation_total = total;
  counts.later_individuals = lamarck::laterIndividuals(config_.evolution.generations, config_.evolution.offspring,
                                                       static_cast<int>(generation));
  counts.learned_here = learned_here_;
  counts.evaluations_here = evaluations_simulated_;
  // Bodies without hinges are not learned: they cost nothing, now or in later generations.
  std::size_t bred = 0;
  std::size_t without_hinges = 0;
  for (const auto& [id, individual] : evolution_->individuals()) {
    const bool still = individual.body.hinges().empty();
    ++bred;
    without_hinges += still ? 1 : 0;
    if (still && !individual.has_result && individual.generation == generation) {
      ++counts.generation_left_without_hinges;
    }
  }
  counts.share_without_hinges = bred == 0 ? 0.0 : static_cast<double>(without_hinges) / static_cast<double>(bred);
  counts.elapsed_seconds = std::max(0.0, elapsedSeconds());  // the wall clock may step back
  const lamarck::ProgressEstimate estimate = lamarck::estimateProgress(counts);
  msg.evaluations_per_second = estimate.evaluations_per_second;
  msg.eta_seconds = estimate.eta_run_seconds;
  msg.eta_generation_seconds = estimate.eta_generation_seconds;
  msg.finished = finished;
  progress_.publish(msg);
  return msg;
}

void Evolver::logWallTimeEstimate(const std::vector<std::uint32_t>& newborns) {
  const std::uint32_t threads = simServerThreads();
  for (std::uint32_t id : newborns) {
    const lamarck::Individual& born = evolution_->individual(id);
    if (born.body.hinges().empty()) {
      continue;
    }
    // One of the run's own bodies, for a few simulated seconds: evolved bodies differ, so this
    // is an estimate, and it assumes the servers' cores are as fast as this host's.
    constexpr double kMeasuredSeconds = 2.0;
    const double rate = lamarck::measureStepsPerSecond(born.body, born.inherited, config_, kMeasuredSeconds);
    const double steps =
        lamarck::runEvaluations(config_) * lamarck::stepsPerEvaluation(config_.task.duration, config_.physics.timestep);
    if (threads == 0 || !(rate > 0.0)) {
      ROS_INFO("evolver: the run takes at most %.3g physics steps (%.0f steps/s on one thread here)", steps, rate);
      return;
    }
    ROS_INFO(
        "evolver: the run takes at most %.3g physics steps: about %s on the %u sim threads found (%.0f steps/s "
        "measured on one thread here; bodies without hinges are not learned)",
        steps, lamarck::formatDuration(steps / (rate * threads)).c_str(), threads, rate);
    return;
  }
}

bool Evolver::run() {
  bool estimated = false;
  while (!evolution_->done() && ros::ok()) {
    setGenerationSettings(static_cast<std::uint32_t>(evolution_->completedGenerations()));
    if (!evolution_->survivorsToReevaluate().empty() && !reevaluateSurvivors()) {
      return false;
    }
    const std::vector<std::uint32_t> newborns = evolution_->breed();
    if (!estimated) {
      logWallTimeEstimate(newborns);
      estimated = true;
    }
    if (!learnNewborns(newborns)) {
      return false;
    }
    const lamarck::GenerationSummary summary = evolution_->select();
    best_so_far_ = summary.best_fitness;
    mean_so_far_ = summary.mean_fitness;
    const double wall = previous_wall_seconds_ + (ros::WallTime::now() - started_).toSec();
    if (previous_.generations.count(summary.index) == 0) {
      recorder_->write(kGenerationsTopic, lamarck_conversions::generationToMsg(summary, evaluations_total_, wall));
    }
    // After the last generation the message is marked as the run's end (a progress display ends
    // with it). No message follows it: one published just before ros::shutdown() can race
    // roscpp's teardown of the subscriber connections.
    const lamarck_msgs::Progress progress =
        publishProgress(summary.index, newborns.size(), newborns.size(), evolution_->done());
    ROS_INFO(
        "evolver: %s: best %.4f mean %.4f (newborns before learning %.4f), %.1f evaluations/s, %s "
        "left in the run",
        lamarck::generationLabel(summary.index, progress.generations).c_str(), summary.best_fitness,
        summary.mean_fitness, summary.mean_fitness_before, progress.evaluations_per_second,
        lamarck::formatDuration(progress.eta_seconds).c_str());
  }
  if (evolution_->done()) {
    // roslaunch announces the end of a required node in red; the line before it says it is none.
    ROS_INFO(
        "evolver: run complete: %s; the evolver ends here, and a launch ends with it (roslaunch's "
        "\"REQUIRED process has died ... finished cleanly\" is this normal end)",
        recorder_->path().c_str());
  }
  return evolution_->done();
}

}  // namespace lamarck_evolution

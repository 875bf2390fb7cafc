#include "lamarck_evolution/evolver.hpp"

#include <lamarck_msgs/Learn.h>
#include <lamarck_msgs/Progress.h>

#include <atomic>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "lamarck_sim/conversions.hpp"
#include "lamarck_sim/default_config.hpp"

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

}  // namespace

Evolver::Evolver(ros::NodeHandle& nh, ros::NodeHandle& private_nh) : started_(ros::WallTime::now()) {
  std::string config_path;
  std::string mode;
  std::string bag;
  int seed = 1;
  if (!private_nh.getParam("config", config_path)) config_path = lamarck_sim::defaultConfigPath();
  private_nh.param<std::string>("mode", mode, "lamarckian");
  private_nh.param("seed", seed, 1);
  private_nh.param<std::string>("bag", bag, "");
  learners_ = lamarck_sim::readNameList(private_nh, "learners", {"learn"});
  config_ = lamarck::loadConfig(config_path);
  private_nh.param("max_in_flight", max_in_flight_, config_.evolution.max_in_flight);
  if (bag.empty()) {
    throw std::runtime_error("~bag (the run's bag file) must be given");
  }
  if (learners_.empty()) {
    throw std::runtime_error("~learners lists no Learn service");
  }
  if (seed < 0) {
    throw std::runtime_error("~seed must be non-negative");
  }
  max_in_flight_ = std::max(1, max_in_flight_);
  mode_ = lamarck::parseEvolutionMode(mode);
  seed_ = static_cast<std::uint64_t>(seed);
  config_yaml_ = lamarck::configToYaml(config_);
  evolution_ = std::make_unique<lamarck::Evolution>(config_, mode_, seed_);
  progress_ = nh.advertise<lamarck_msgs::Progress>("progress", 10, true);

  if (std::ifstream(bag).good()) {
    previous_ = readRun(bag);
    if (!previous_.info) {
      throw std::runtime_error("the bag " + bag + " holds no run information; not a run of this suite");
    }
    const lamarck_msgs::RunInfo& info = *previous_.info;
    if (info.mode != mode || info.seed != seed_ || info.config_yaml != config_yaml_) {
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

bool Evolver::learnNewborns(const std::vector<std::uint32_t>& ids) {
  std::vector<std::uint32_t> todo;
  for (std::uint32_t id : ids) {
    const auto recorded = previous_.individuals.find(id);
    if (recorded == previous_.individuals.end()) {
      todo.push_back(id);
      continue;
    }
    // Learned before the crash: take the recorded result, after checking it is this newborn.
    const lamarck::Individual& born = evolution_->individual(id);
    if (recorded->second.inherited.weights != born.inherited ||
        !(genomeFromMsg(recorded->second.body_genome) == born.body_genome)) {
      ROS_ERROR("evolver: individual %u in the bag differs from the one this run breeds", id);
      return false;
    }
    evolution_->setLearned(id, learningFromMsg(recorded->second));
    evaluations_total_ += recorded->second.evaluations;
  }
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::size_t done = ids.size() - todo.size();
  publishProgress(done, ids.size());
  auto worker = [&](std::size_t w) {
    // Each worker keeps to one learner, spreading the load; on failure it tries the others.
    for (std::size_t k = next++; k < todo.size() && !failed && ros::ok(); k = next++) {
      const std::uint32_t id = todo[k];
      lamarck_msgs::Learn srv;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        const lamarck::Individual& born = evolution_->individual(id);
        srv.request.body = lamarck_sim::bodyToMsg(born.body);
        srv.request.inherited = lamarck_sim::weightsToMsg(born.inherited);
        srv.request.seed = evolution_->learningSeed(id);
        srv.request.task = lamarck_sim::taskToMsg(config_.task);
      }
      bool answered = false;
      for (std::size_t attempt = 0; attempt < 3 * learners_.size() && !answered && ros::ok(); ++attempt) {
        const std::string& name = learners_[(w + attempt) % learners_.size()];
        if (ros::service::waitForService(name, ros::Duration(30.0)) && ros::service::call(name, srv)) {
          answered = true;
        } else {
          ROS_WARN("evolver: %s did not answer for individual %u; trying again", name.c_str(), id);
          ros::WallDuration(1.0).sleep();
        }
      }
      if (!answered || !srv.response.success) {
        ROS_ERROR("evolver: individual %u could not be learned: %s", id,
                  answered ? srv.response.message.c_str() : "no learner answered");
        failed = true;
        return;
      }
      lamarck::LearningResult result;
      result.learned = srv.response.learned;
      result.weights = srv.response.weights.weights;
      result.fitness_before = srv.response.fitness_before;
      result.fitness_after = srv.response.fitness_after;
      result.evaluations = static_cast<int>(srv.response.evaluations);
      result.learning_curve = srv.response.best_fitness_history;
      const std::lock_guard<std::mutex> lock(mutex);
      try {
        evolution_->setLearned(id, result);
        recorder_->write(kIndividualsTopic, individualToMsg(evolution_->individual(id), srv.response.trajectory));
      } catch (const std::exception& e) {
        ROS_ERROR("evolver: individual %u: %s", id, e.what());
        failed = true;
        return;
      }
      evaluations_total_ += result.evaluations;
      evaluations_here_ += result.evaluations;
      ++learned_here_;
      best_so_far_ = std::max(best_so_far_, result.fitness_after);
      const lamarck_msgs::Progress progress = publishProgress(++done, ids.size());
      // A line per learned newborn, so that a run at the paper's scale is not silent for hours.
      ROS_INFO("evolver: generation %u: %zu/%zu learned (individual %u: fitness %.4f -> %.4f), %.1f evaluations/s",
               progress.generation, done, ids.size(), id, result.fitness_before, result.fitness_after,
               progress.evaluations_per_second);
    }
  };
  std::vector<std::thread> pool;
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(max_in_flight_), todo.size());
  for (std::size_t w = 0; w < workers; ++w) {
    pool.emplace_back(worker, w);
  }
  for (auto& t : pool) {
    t.join();
  }
  return !failed && ros::ok();
}

lamarck_msgs::Progress Evolver::publishProgress(std::size_t done, std::size_t total) {
  lamarck_msgs::Progress msg;
  msg.mode = lamarck::evolutionModeName(mode_);
  msg.generation = static_cast<std::uint32_t>(evolution_->completedGenerations());
  msg.generations = static_cast<std::uint32_t>(config_.evolution.generations);
  msg.individuals_done = static_cast<std::uint32_t>(done);
  msg.individuals_total = static_cast<std::uint32_t>(total);
  msg.best_fitness = best_so_far_;
  msg.mean_fitness = mean_so_far_;
  const double elapsed = (ros::WallTime::now() - started_).toSec();
  msg.evaluations_per_second = elapsed > 0.0 ? static_cast<double>(evaluations_here_) / elapsed : 0.0;
  // Individuals still to learn in the whole run, at this process's pace.
  const int g = evolution_->completedGenerations();
  const long remaining_generations = std::max(0, config_.evolution.generations - g - 1);
  const double remaining =
      static_cast<double>(total - done) + static_cast<double>(remaining_generations) * config_.evolution.offspring;
  msg.eta_seconds = learned_here_ > 0 ? remaining * elapsed / static_cast<double>(learned_here_) : -1.0;
  progress_.publish(msg);
  return msg;
}

bool Evolver::run() {
  while (!evolution_->done() && ros::ok()) {
    const std::vector<std::uint32_t> newborns = evolution_->breed();
    if (!learnNewborns(newborns)) {
      return false;
    }
    const lamarck::GenerationSummary summary = evolution_->select();
    best_so_far_ = summary.best_fitness;
    mean_so_far_ = summary.mean_fitness;
    const double wall = previous_wall_seconds_ + (ros::WallTime::now() - started_).toSec();
    if (previous_.generations.count(summary.index) == 0) {
      recorder_->write(kGenerationsTopic, generationToMsg(summary, evaluations_total_, wall));
    }
    const lamarck_msgs::Progress progress = publishProgress(newborns.size(), newborns.size());
    const std::string time_left = progress.eta_seconds < 0.0
                                      ? std::string("time left unknown")
                                      : "about " + std::to_string(std::lround(progress.eta_seconds)) + " s left";
    ROS_INFO("evolver: generation %u/%d: best %.4f mean %.4f (newborns before learning %.4f), %.1f evaluations/s, %s",
             summary.index, config_.evolution.generations - 1, summary.best_fitness, summary.mean_fitness,
             summary.mean_fitness_before, progress.evaluations_per_second, time_left.c_str());
  }
  if (evolution_->done()) {
    ROS_INFO("evolver: run complete: %s", recorder_->path().c_str());
  }
  return evolution_->done();
}

}  // namespace lamarck_evolution

// The learning of a generation: its newborns' Learn requests (each with its inheritance twin's
// evaluation), the survivors evaluated again in a new environment, and what comes back, recorded
// newborn by newborn.
#include <lamarck_msgs/Learn.h>

#include <map>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_conversions/run_messages.hpp"
#include "lamarck_core/progress.hpp"
#include "lamarck_evolution/evolver.hpp"

namespace lamarck_evolution {

std::string Evolver::generationName(std::uint32_t generation) const {
  return lamarck::generationLabel(generation, static_cast<std::uint32_t>(config_.evolution.generations));
}

LearnJob Evolver::learnRequest(std::uint32_t id, const std::vector<double>& weights, double motion_rate,
                               bool evaluate_only, const std::string& purpose) const {
  auto job = std::make_shared<lamarck_msgs::Learn::Request>();
  job->settings = settings_;
  job->settings_digest = settings_digest_;
  job->body = lamarck_conversions::bodyToMsg(evolution_->individual(id).body);
  job->inherited = lamarck_conversions::weightsToMsg(weights);
  job->seed = evolution_->learningSeed(id);
  job->task = lamarck_conversions::taskToMsg(config_.task);
  job->motion_rate = motion_rate;
  job->evaluate_only = evaluate_only;
  // Unique among this evolver's open requests: the learner names it while it serves it.
  job->request_key = ros::this_node::getName() + "/" + std::to_string(id) + "/" + purpose;
  return job;
}

bool Evolver::reevaluateSurvivors() {
  const auto generation = static_cast<std::uint32_t>(evolution_->completedGenerations());
  const auto recorded = previous_.generations.find(generation);
  if (recorded != previous_.generations.end() && recorded->second.survivors_reevaluated) {
    // Re-evaluated before the crash: the bag has what that gave (simulation is deterministic, so
    // evaluating again would give the same).
    const lamarck_msgs::Generation& g = recorded->second;
    for (std::size_t k = 0; k < g.reevaluated.size() && k < g.reevaluated_fitness.size(); ++k) {
      evolution_->setReevaluated(g.reevaluated[k], g.reevaluated_fitness[k]);
      // One evaluation each, as the learner counts it (none for a body without hinges).
      evaluations_total_ += evolution_->individual(g.reevaluated[k]).body.hinges().empty() ? 0 : 1;
    }
    if (evolution_->survivorsToReevaluate().empty()) {
      return true;
    }
    ROS_WARN("evolver: %s: the bag's re-evaluations do not cover the survivors; evaluating the rest",
             generationName(generation).c_str());
  }
  const std::vector<std::uint32_t> todo = evolution_->survivorsToReevaluate();
  ROS_INFO("evolver: %s: a new environment (%u of the schedule): evaluating the %zu survivors again",
           generationName(generation).c_str(), lamarck::environmentIndex(config_.evolution, seed_, generation),
           todo.size());
  std::vector<LearnJob> jobs;
  for (std::uint32_t id : todo) {
    // The brain it lives with: the learned one (the inherited one when it was not learned).
    jobs.push_back(learnRequest(id, evolution_->individual(id).result.weights, 0.0, true,
                                "reevaluated_in_generation_" + std::to_string(generation)));
  }
  bool failed = false;
  LearnDispatcher::Hooks hooks;
  hooks.keep_going = [&failed]() { return ros::ok() && !failed; };
  hooks.on_done = [&](std::size_t k, const lamarck_msgs::Learn::Response& response) {
    try {
      evolution_->setReevaluated(todo[k], response.fitness_after);
    } catch (const std::exception& e) {
      ROS_ERROR("evolver: survivor %u: %s", todo[k], e.what());
      failed = true;
      return;
    }
    evaluations_total_ += response.evaluations;
  };
  return runJobs(jobs, hooks, failed,
                 "the survivors of " + generationName(generation) + " could not be evaluated again");
}

bool Evolver::learnNewborns(const std::vector<std::uint32_t>& ids) {
  std::vector<std::uint32_t> todo;  // newborns to learn (with their twins)
  for (std::uint32_t id : ids) {
    const auto recorded = previous_.individuals.find(id);
    if (recorded == previous_.individuals.end()) {
      todo.push_back(id);
      continue;
    }
    // Learned before the crash: take the recorded result, after checking it is this newborn.
    const lamarck::Individual& born = evolution_->individual(id);
    if (recorded->second.inherited.weights != born.inherited ||
        !(lamarck_conversions::genomeFromMsg(recorded->second.body_genome) == born.body_genome) ||
        (recorded->second.has_twin && recorded->second.twin.weights != born.twin)) {
      ROS_ERROR("evolver: individual %u in the bag differs from the one this run breeds", id);
      return false;
    }
    evolution_->setLearned(id, lamarck_conversions::learningFromMsg(recorded->second));
    evaluations_total_ += recorded->second.evaluations;
    if (born.hasTwin()) {
      if (!recorded->second.has_twin) {
        ROS_ERROR("evolver: individual %u in the bag has no inheritance twin, which this run evaluates", id);
        return false;
      }
      evolution_->setTwinFitness(id, recorded->second.fitness_twin);
      ++evaluations_total_;  // the twin's one evaluation
    }
  }
  const auto generation = static_cast<std::uint32_t>(evolution_->completedGenerations());
  std::size_t done = ids.size() - todo.size();
  lamarck::ProgressClock clock(progress_min_interval_, progress_max_interval_, elapsedSeconds());
  publishProgress(generation, done, ids.size());
  // Each newborn's learning, followed by its twin's evaluation when it has one; it is recorded
  // when both are in, in whichever order they come.
  struct Job {
    std::uint32_t id;
    bool twin;
  };
  std::vector<Job> what;
  std::vector<LearnJob> jobs;
  jobs.reserve(2 * todo.size());
  for (std::uint32_t id : todo) {
    const lamarck::Individual& born = evolution_->individual(id);
    jobs.push_back(learnRequest(id, born.inherited, config_.recording.motion_rate, false, "learning"));
    what.push_back({id, false});
    if (born.hasTwin()) {
      jobs.push_back(learnRequest(id, born.twin, 0.0, true, "twin"));
      what.push_back({id, true});
    }
  }
  std::map<std::uint32_t, lamarck_msgs::Trajectory> awaiting_twin;  // learned, trajectory kept
  bool failed = false;
  LearnDispatcher::Hooks hooks;
  hooks.keep_going = [&failed]() { return ros::ok() && !failed; };
  const auto record = [&](std::uint32_t id, const lamarck_msgs::Trajectory& trajectory) {
    recorder_->write(kIndividualsTopic, lamarck_conversions::individualToMsg(evolution_->individual(id), trajectory));
    const lamarck::LearningResult& result = evolution_->individual(id).result;
    learned_here_ += result.learned ? 1 : 0;  // one without hinges took no time
    best_so_far_ = std::max(best_so_far_, result.fitness_after);
    const lamarck_msgs::Progress progress = publishProgress(generation, ++done, ids.size());
    // The bag records every newborn; the log only has the throttled progress lines below.
    ROS_DEBUG("evolver: %s: %zu/%zu learned (individual %u: fitness %.4f -> %.4f), %.1f evaluations/s",
              generationName(generation).c_str(), done, ids.size(), id, result.fitness_before, result.fitness_after,
              progress.evaluations_per_second);
    clock.changed();
  };
  // Results come in this thread, one at a time: record each at once (the bag is always whole).
  hooks.on_done = [&](std::size_t k, const lamarck_msgs::Learn::Response& response) {
    const std::uint32_t id = what[k].id;
    try {
      const lamarck::Individual& born = evolution_->individual(id);
      if (what[k].twin) {
        evolution_->setTwinFitness(id, response.fitness_after);
        evaluations_total_ += response.evaluations;
        const auto learned = awaiting_twin.find(id);
        if (learned != awaiting_twin.end()) {
          record(id, learned->second);
          awaiting_twin.erase(learned);
        }
        return;
      }
      const lamarck::LearningResult result = lamarck_conversions::learningFromResponse(response);
      evolution_->setLearned(id, result);
      evaluations_total_ += result.evaluations;
      // The motion first: a crash between the two leaves a motion whose individual is learned
      // again on resume (and recorded again, the same), never an individual without its motion.
      if (!response.motion.time.empty()) {
        lamarck_msgs::RecordedMotion motion;
        motion.id = id;
        motion.motion = response.motion;
        recorder_->write(kMotionsTopic, motion);
      }
      if (born.hasTwin() && !born.twin_fitness) {
        awaiting_twin.emplace(id, response.trajectory);
      } else {
        record(id, response.trajectory);
      }
    } catch (const std::exception& e) {
      ROS_ERROR("evolver: individual %u: %s", id, e.what());
      failed = true;
    }
  };
  // The progress lines: after news once the minimum interval has passed, and after the maximum
  // interval even when no newborn finished.
  hooks.on_tick = [&]() {
    const double now = elapsedSeconds();
    if (done < ids.size() && clock.due(now)) {
      const lamarck_msgs::Progress progress = publishProgress(generation, done, ids.size());
      ROS_INFO(
          "evolver: %s: %u/%u newborns learned, %.1f evaluations/s, %s left in the generation, %s "
          "left in the run",
          lamarck::generationLabel(generation, progress.generations).c_str(), progress.individuals_done,
          progress.individuals_total, progress.evaluations_per_second,
          lamarck::formatDuration(progress.eta_generation_seconds).c_str(),
          lamarck::formatDuration(progress.eta_seconds).c_str());
      clock.logged(now);
    }
  };
  return runJobs(jobs, hooks, failed, generationName(generation) + " could not be learned");
}

bool Evolver::runJobs(const std::vector<LearnJob>& jobs, const LearnDispatcher::Hooks& hooks, const bool& failed,
                      const std::string& what) {
  try {
    learners().run(jobs, hooks);
  } catch (const std::exception& e) {
    if (ros::ok() && !failed) {
      ROS_ERROR("evolver: %s: %s", what.c_str(), e.what());
    }
    return false;
  }
  return !failed && ros::ok();
}

}  // namespace lamarck_evolution

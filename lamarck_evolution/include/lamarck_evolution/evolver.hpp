// The evolver node: runs the evolution + learning loop of the paper, learning each newborn
// through the Learn service (many requests in flight, over one or many learners), records the
// run to a rosbag, publishes progress, and resumes from its bag after a crash.
#pragma once

#include <lamarck_msgs/EvaluationCount.h>
#include <lamarck_msgs/Learn.h>
#include <lamarck_msgs/Progress.h>
#include <lamarck_msgs/Trajectory.h>
#include <ros/ros.h>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/evolution.hpp"
#include "lamarck_core/work_dispatcher.hpp"
#include "lamarck_evolution/learner_reports.hpp"
#include "lamarck_evolution/run_record.hpp"

namespace lamarck_evolution {

/// Default seconds between two progress lines while a generation is learned: at most one line per
/// kDefaultProgressMinInterval, and at least one per kDefaultProgressMaxInterval.
inline constexpr double kDefaultProgressMinInterval = 30.0;
inline constexpr double kDefaultProgressMaxInterval = 60.0;

/// A newborn's Learn request; the evolver's dispatcher hands them to free learners.
using LearnJob = std::shared_ptr<const lamarck_msgs::Learn::Request>;
using LearnDispatcher = lamarck::WorkDispatcher<LearnJob, lamarck_msgs::Learn::Response>;

class Evolver {
 public:
  /// ~learn_deadline_factor (4), ~learn_deadline_floor (s, 60), ~learn_first_deadline (s, before any learning
  /// was timed, 3600), ~learn_silence_limit (s, 60) and ~probe_period (s, 1) set how a frozen or dead learner is
  /// noticed and probed. A Learn call's deadline runs from when its learner names it started on its
  /// evaluations_done topic (a wait in the learner's queue is no fault); a learner whose heartbeat there stops
  /// for ~learn_silence_limit misses the deadlines of all its calls.
  /// Reads ~config, ~mode (lamarckian | darwinian | fixed_body_lamarckian | fixed_body_darwinian), ~seed, ~bag,
  /// ~learners (Learn service names, default ["learn"]) and ~max_in_flight (Learn requests in flight at once; 0, the
  /// default: evolution.offspring, a generation). An existing bag is resumed: it must hold a run of the same mode, seed
  /// and configuration. ~progress_min_interval and ~progress_max_interval (seconds, defaults above) space the progress
  /// lines; like ~max_in_flight they are deployment settings, not part of the experiment.
  Evolver(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

  /// Runs to the end (or until ROS shuts down); returns false when the run could not finish.
  bool run();

  /// Waits, at most `timeout` seconds, for the Learn calls and probes still open after run()
  /// (a call past its deadline whose newborn another learner learned goes on), so that none is
  /// inside roscpp when the node shuts it down. False when some are still open.
  bool waitForOpenCalls(double timeout) const;

 private:
  /// "generation 4 of 30" for the generation of index 3, as the log names it.
  std::string generationName(std::uint32_t generation) const;
  /// The Learn request of individual `id` in this generation's settings: its body and `weights`,
  /// learned from (or, with `evaluate_only`, evaluated once as they are). `purpose` tells it from
  /// the individual's other requests in its request_key.
  LearnJob learnRequest(std::uint32_t id, const std::vector<double>& weights, double motion_rate, bool evaluate_only,
                        const std::string& purpose) const;
  /// Runs Learn jobs over the learners with `hooks`; false (logging "evolver: `what`: why" unless
  /// a hook already `failed` or ROS is shutting down) when they could not all be done.
  bool runJobs(const std::vector<LearnJob>& jobs, const LearnDispatcher::Hooks& hooks, const bool& failed,
               const std::string& what);
  /// Learns the newborns that the bag does not hold yet, writing each to the bag when done.
  bool learnNewborns(const std::vector<std::uint32_t>& ids);
  /// The settings (and digest) of generation `generation`'s requests: its environment's.
  void setGenerationSettings(std::uint32_t generation);
  /// Evaluates the survivors' learned brains once in the next generation's environment (Learn
  /// requests with evaluate_only), or takes what the bag recorded of that.
  bool reevaluateSurvivors();
  /// The learners as the dispatcher sees them (made at first use): a learner that fails or
  /// misses its deadline is set aside and probed, and its newborns go to the others.
  LearnDispatcher& learners();
  /// Logs the run's cost in physics steps and its wall time on the sim servers the master knows,
  /// from a short simulation of one of `newborns` here.
  void logWallTimeEstimate(const std::vector<std::uint32_t>& newborns);
  /// Publishes the run's progress in generation `generation` and returns what it published.
  lamarck_msgs::Progress publishProgress(std::uint32_t generation, std::size_t done, std::size_t total,
                                         bool finished = false);
  /// Seconds since this process started.
  double elapsedSeconds() const;
  /// Adds what `learner` reports its sim servers did since its last message (its first message
  /// only sets where its count starts: work done before is not this process's).
  void countEvaluations(const std::string& learner, const lamarck_msgs::EvaluationCount& msg);

  lamarck::Config config_;
  std::string config_yaml_;
  std::string settings_;         // sent with every Learn request of the current generation
  std::string settings_digest_;  // what every response to one must state it ran
  lamarck::DispatchSettings dispatch_;
  std::unique_ptr<LearnDispatcher> learners_dispatcher_;
  lamarck::EvolutionMode mode_;
  std::uint64_t seed_ = 0;
  std::vector<std::string> learners_;
  int max_in_flight_ = 1;
  double progress_min_interval_ = kDefaultProgressMinInterval;
  double progress_max_interval_ = kDefaultProgressMaxInterval;
  std::unique_ptr<lamarck::Evolution> evolution_;
  std::unique_ptr<RunRecorder> recorder_;
  RunContents previous_;  // what the bag held when this process started
  ros::Publisher progress_;
  ros::WallTime started_;
  double previous_wall_seconds_ = 0.0;
  std::uint64_t evaluations_total_ = 0;  // all individuals so far, including the bag's
  // Vectors the sim servers evaluated for the learners since this process started, from the
  // learners' evaluations_done topics.
  std::atomic<std::uint64_t> evaluations_simulated_{0};
  std::mutex counts_mutex_;
  std::map<std::string, std::uint64_t> last_counts_;  // by learner
  // What the learners' evaluations_done say of them (shared with the dispatcher's hooks).
  std::shared_ptr<LearnerReports> learner_reports_ = std::make_shared<LearnerReports>();
  std::vector<ros::Subscriber> count_subscribers_;
  std::size_t learned_here_ = 0;
  double best_so_far_ = 0.0;
  double mean_so_far_ = 0.0;
};

}  // namespace lamarck_evolution

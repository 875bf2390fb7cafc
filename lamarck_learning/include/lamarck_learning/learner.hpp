// The learning service: Learn(settings, body, inherited weights, seed) runs RevDE, and each of
// its batches is pulled in pieces by whichever sim server is free (lamarck::WorkDispatcher): a
// piece as large as the server's threads, a deadline from the measured time per evaluation, a
// failed or late piece sent to another server at once, failed servers probed until they answer.
// The learner keeps only deployment parameters; the settings come with each request.
#pragma once

#include <lamarck_msgs/Evaluate.h>
#include <lamarck_msgs/EvaluationCount.h>
#include <lamarck_msgs/Learn.h>
#include <ros/ros.h>

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "lamarck_core/learning.hpp"
#include "lamarck_core/settings_cache.hpp"
#include "lamarck_core/work_dispatcher.hpp"

namespace lamarck_learning {

/// What the vectors of one Evaluate request share.
struct EvaluationContext {
  lamarck_msgs::RobotBody body;
  lamarck_msgs::TaskSettings task;
  std::string settings;
  std::string settings_digest;
  double motion_rate = 0.0;
  double steps_per_evaluation = 0.0;  ///< the task's duration over the settings' timestep
};

/// One vector to evaluate, and what it is evaluated with.
struct EvaluationJob {
  std::shared_ptr<const EvaluationContext> context;
  std::vector<double> weights;
};

using EvaluationDispatcher = lamarck::WorkDispatcher<EvaluationJob, lamarck::EvaluationResult>;

/// A sim server as the dispatcher sees it: Evaluate calls (a refusal of the request itself is
/// RejectedWork; other settings than asked are IncompatibleServer) and ServerInfo probes, with
/// up to `calls` calls open at once.
EvaluationDispatcher::Server simServer(const std::string& evaluate_service, int jobs_per_call, int calls);

/// The ServerInfo service beside an Evaluate service ("/a/evaluate" -> "/a/server_info").
std::string infoServiceOf(const std::string& evaluate_service);

class Learner {
 public:
  /// Deployment parameters: ~sim_servers (Evaluate service names, default ["evaluate"]),
  /// ~startup_timeout (s to wait for a server's ServerInfo at the first request, default 30),
  /// ~calls_per_server (pieces a server holds at once, default 2: the next one is already there
  /// when it finishes one, so it never waits for the learner),
  /// ~deadline_factor (4), ~deadline_floor (s, 10), ~first_deadline (s, before any piece was
  /// timed, 600), ~probe_period (s, 1), ~wait_log_period (s, 30), ~max_learning_steps (the
  /// physics steps one Learn request may cost: RevDE's evaluations times the task's steps;
  /// default 1e8, about 4 times paper.yaml's 2.25e7), ~count_period (s between two messages
  /// of its evaluations_done topic, its heartbeat, default 1).
  Learner(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  ~Learner();
  Learner(const Learner&) = delete;
  Learner& operator=(const Learner&) = delete;
  /// The resolved name of its Learn service.
  std::string serviceName() const { return service_.getService(); }

 private:
  bool learn(lamarck_msgs::Learn::Request& req, lamarck_msgs::Learn::Response& res);
  /// A request with evaluate_only: the inherited vector simulated once (fitness 0 without hinges).
  void evaluateOnly(const lamarck_msgs::Learn::Request& req, const lamarck::Body& body,
                    const std::shared_ptr<EvaluationContext>& context, std::vector<long>& counts,
                    lamarck_msgs::Learn::Response& res);
  /// Serves one Learn request; a failure is stated in `res`.
  void learnRequest(lamarck_msgs::Learn::Request& req, lamarck_msgs::Learn::Response& res);
  /// Publishes the evaluations done so far: at once when `now`, else when ~count_period has
  /// passed since the last message.
  void publishCount(bool now);
  /// The dispatcher over the sim servers, made at the first request (pieces are sized by each
  /// server's threads and limits, asked then, for evaluations of `steps_per_evaluation` steps
  /// lasting `task_duration` simulated seconds).
  EvaluationDispatcher& dispatcher(double task_duration, double steps_per_evaluation);
  /// Evaluates vectors in one context through the dispatcher; adds to counts[s] the vectors
  /// server s evaluated.
  std::vector<lamarck::EvaluationResult> evaluate(const std::shared_ptr<const EvaluationContext>& context,
                                                  const std::vector<std::vector<double>>& batch,
                                                  std::vector<long>& counts);
  /// The motion of the learned vector, from one more evaluation of it; throws when that
  /// evaluation's fitness differs from the one learning found.
  lamarck_msgs::Motion recordMotion(EvaluationContext context, const lamarck::LearningOutcome& outcome,
                                    double motion_rate, std::vector<long>& counts);

  std::vector<std::string> servers_;
  double startup_timeout_ = 30.0;
  int calls_per_server_ = 2;
  double max_learning_steps_ = 1e8;
  lamarck::DispatchSettings dispatch_;
  lamarck::SettingsCache settings_;
  std::mutex dispatcher_mutex_;
  std::unique_ptr<EvaluationDispatcher> dispatcher_;
  ros::ServiceServer service_;
  double count_period_ = 1.0;
  ros::Publisher counts_;
  std::atomic<std::uint64_t> evaluations_done_{0};
  std::atomic<std::uint32_t> open_requests_{0};
  std::mutex count_mutex_;
  ros::WallTime last_count_;
  std::multiset<std::string> started_;  // request_key of the requests being served (count_mutex_)
  // The heartbeat: a thread of its own, so that it beats while every spinner thread learns.
  std::mutex heartbeat_mutex_;
  std::condition_variable heartbeat_stop_;
  bool stopping_ = false;
  std::thread heartbeat_;
};

}  // namespace lamarck_learning

// The learning service: Learn(body, inherited weights, seed) runs RevDE and evaluates each of
// its batches through Evaluate, split over every configured sim server.
#pragma once

#include <lamarck_msgs/Evaluate.h>
#include <lamarck_msgs/Learn.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "lamarck_core/config.hpp"
#include "lamarck_core/learning.hpp"

namespace lamarck_learning {

class Learner {
 public:
  /// Reads ~config (YAML path), ~sim_servers (list of Evaluate service names, default
  /// ["evaluate"]) and ~call_timeout (s to wait for a server, default 60).
  Learner(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

 private:
  bool learn(lamarck_msgs::Learn::Request& req, lamarck_msgs::Learn::Response& res);
  /// Evaluates a batch by splitting it into one contiguous share per server, in parallel; a
  /// share whose server fails goes to the next server. Adds to counts[s] the vectors server s
  /// evaluated. With a positive motion_rate the results carry their motions.
  std::vector<lamarck::EvaluationResult> evaluateBatch(const lamarck_msgs::RobotBody& body,
                                                       const lamarck_msgs::TaskSettings& task,
                                                       const std::vector<std::vector<double>>& batch,
                                                       std::vector<long>& counts, double motion_rate);
  /// The motion of the learned vector, from one more evaluation of it; throws when that
  /// evaluation's fitness differs from the one learning found.
  lamarck_msgs::Motion recordMotion(const lamarck_msgs::RobotBody& body, const lamarck_msgs::TaskSettings& task,
                                    const lamarck::LearningOutcome& outcome, double motion_rate,
                                    std::vector<long>& counts);

  lamarck::Config config_;
  std::vector<std::string> servers_;
  double call_timeout_ = 60.0;
  ros::ServiceServer service_;
};

/// The result of one server's Evaluate response as core results (fitness and path).
std::vector<lamarck::EvaluationResult> resultsFromResponse(const lamarck_msgs::Evaluate::Response& res);

}  // namespace lamarck_learning

// The simulation service: Evaluate (a batch of brains on one body) and Watch (one brain,
// published live for rviz). A bad request is answered with success = false and a message.
#pragma once

#include <lamarck_msgs/Evaluate.h>
#include <lamarck_msgs/Watch.h>
#include <ros/ros.h>

#include <memory>

#include "lamarck_core/config.hpp"
#include "lamarck_sim/scene_publisher.hpp"

namespace lamarck_sim {

/// Evaluates a request without ROS communication (also used by tests and the learner's
/// in-process mode). Never throws: problems end up in res.success / res.message.
void evaluateRequest(const lamarck::Config& config, int threads, const lamarck_msgs::Evaluate::Request& req,
                     lamarck_msgs::Evaluate::Response& res);

class SimServer {
 public:
  /// Reads ~config (YAML path), ~threads (default: the config's, 0 = all cores),
  /// ~frame_rate (Hz of live frames, default 30), ~fixed_frame (default "world") and
  /// ~frame_prefix (before every frame name of a watch; default: the namespace, e.g. "a/").
  SimServer(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

 private:
  bool evaluate(lamarck_msgs::Evaluate::Request& req, lamarck_msgs::Evaluate::Response& res);
  bool watch(lamarck_msgs::Watch::Request& req, lamarck_msgs::Watch::Response& res);

  lamarck::Config config_;
  int threads_ = 0;
  double frame_rate_ = 30.0;
  std::unique_ptr<ScenePublisher> scene_;
  ros::ServiceServer evaluate_service_;
  ros::ServiceServer watch_service_;
};

}  // namespace lamarck_sim

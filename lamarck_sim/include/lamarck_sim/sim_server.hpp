// The simulation service: Evaluate (a batch of brains on one body), Watch (one brain, published
// live for rviz and robot_state_publisher: robot_description, joint_states, the base on tf) and
// ServerInfo (threads and limits, for learners). The settings that decide a result come with each
// request; the server keeps only deployment parameters. A bad request is answered with
// success = false and a message.
#pragma once

#include <lamarck_msgs/Evaluate.h>
#include <lamarck_msgs/ServerInfo.h>
#include <lamarck_msgs/Watch.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <condition_variable>
#include <memory>
#include <mutex>

#include "lamarck_conversions/scene_publisher.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/evaluation_queue.hpp"
#include "lamarck_core/settings_cache.hpp"
#include "lamarck_core/simulator_cache.hpp"

namespace lamarck_sim {

/// What one Evaluate request may ask for: a request beyond them is refused with a message.
struct RequestLimits {
  int max_vectors = 1000;                ///< brains per request
  double max_simulated_seconds = 40000;  ///< brains times the task's duration
  /// Brains times the task's duration over the timestep: the most max_simulated_seconds allows at
  /// paper.yaml's timestep (40000 / 0.0005 = 8e7), with a quarter more as margin.
  double max_steps = 1e8;
};

/// Evaluates a request with the given settings (whose digest keys the body's compiled model in
/// `models`) on `queue`'s threads, within `limits`. Never throws: problems end up in
/// res.success / res.message.
void evaluateRequest(const lamarck::Config& config, const std::string& settings_digest,
                     const lamarck_msgs::Evaluate::Request& req, lamarck_msgs::Evaluate::Response& res,
                     const RequestLimits& limits, lamarck::SimulatorCache& models, lamarck::EvaluationQueue& queue);

class SimServer {
 public:
  /// Deployment parameters: ~threads (0 = all cores), ~max_vectors, ~max_simulated_seconds and
  /// ~max_steps (RequestLimits), ~frame_rate (Hz of live frames, default 30),
  /// ~fixed_frame (default "world"), ~frame_prefix (before every frame name of a watch;
  /// default: the namespace, e.g. "a/"). ~config (a YAML file, optional) pins the server to
  /// that file's settings: it then refuses requests for other ones, and serves requests that
  /// carry none (by hand, e.g. rosservice call). Sets ~simulation_threads to the threads it runs.
  SimServer(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  /// The resolved names of the services it offers.
  std::vector<std::string> serviceNames() const {
    return {evaluate_service_.getService(), watch_service_.getService(), info_service_.getService()};
  }

 private:
  /// The settings a request asks for (or the pinned ones for a request without any); throws
  /// std::runtime_error with the reason when they cannot be served. `digest` gets the digest
  /// of the settings the server runs, or is pinned to.
  std::shared_ptr<const lamarck::Config> settingsFor(const std::string& settings, const std::string& claimed_digest,
                                                     std::string& digest);
  bool evaluate(lamarck_msgs::Evaluate::Request& req, lamarck_msgs::Evaluate::Response& res);
  bool watch(lamarck_msgs::Watch::Request& req, lamarck_msgs::Watch::Response& res);
  bool info(lamarck_msgs::ServerInfo::Request& req, lamarck_msgs::ServerInfo::Response& res);

  std::shared_ptr<const lamarck::Config> pinned_;
  std::string pinned_digest_;
  std::string pinned_path_;
  lamarck::SettingsCache settings_;
  lamarck::SimulatorCache models_;
  RequestLimits limits_;
  double frame_rate_ = 30.0;
  std::unique_ptr<lamarck_conversions::ScenePublisher> scene_;
  ros::ServiceServer evaluate_service_;
  ros::ServiceServer watch_service_;
  std::unique_ptr<lamarck::EvaluationQueue> queue_;  // the simulation threads, shared by all requests
  ros::CallbackQueue info_queue_;
  ros::ServiceServer info_service_;
  std::unique_ptr<ros::AsyncSpinner> info_spinner_;
};

}  // namespace lamarck_sim

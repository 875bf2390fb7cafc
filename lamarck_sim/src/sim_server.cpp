#include "lamarck_sim/sim_server.hpp"

#include <cmath>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_core/point_navigation.hpp"
#include "lamarck_core/request_cost.hpp"
#include "lamarck_core/simulator.hpp"
#include "lamarck_core/urdf_builder.hpp"

namespace lamarck_sim {

void evaluateRequest(const lamarck::Config& config, const std::string& settings_digest,
                     const lamarck_msgs::Evaluate::Request& req, lamarck_msgs::Evaluate::Response& res,
                     const RequestLimits& limits, lamarck::SimulatorCache& models, lamarck::EvaluationQueue& queue) {
  res = lamarck_msgs::Evaluate::Response();
  try {
    if (req.brains.size() > static_cast<std::size_t>(limits.max_vectors)) {
      throw std::invalid_argument("the request holds " + std::to_string(req.brains.size()) +
                                  " brains; this sim server takes at most " + std::to_string(limits.max_vectors) +
                                  " per request (~max_vectors)");
    }
    const double simulated = static_cast<double>(req.brains.size()) * req.task.duration;
    if (!(simulated <= limits.max_simulated_seconds)) {
      throw std::invalid_argument(
          "the request asks for " + std::to_string(simulated) + " simulated seconds; this sim server takes at most " +
          std::to_string(limits.max_simulated_seconds) + " per request (~max_simulated_seconds)");
    }
    const std::string too_long =
        lamarck::checkStepLimit(static_cast<double>(req.brains.size()) *
                                    lamarck::stepsPerEvaluation(req.task.duration, config.physics.timestep),
                                limits.max_steps, "the request", "~max_steps");
    if (!too_long.empty()) {
      throw std::invalid_argument(too_long);
    }
    const lamarck::Body body = lamarck_conversions::bodyFromMsg(req.body, config.robot.max_modules);
    const std::shared_ptr<const lamarck::Simulator> simulator = models.get(body, config, settings_digest);
    std::vector<std::vector<double>> batch;
    batch.reserve(req.brains.size());
    for (const auto& brain : req.brains) {
      batch.push_back(brain.weights);
    }
    const lamarck::TaskConfig task = lamarck_conversions::taskFromMsg(req.task);
    const std::vector<lamarck::EvaluationResult> results = queue.evaluate(simulator, batch, task, req.motion_rate);
    std::string unstable;
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      res.fitness.push_back(r.fitness);
      res.targets_reached.push_back(static_cast<std::uint32_t>(r.targets_reached));
      res.stable.push_back(r.stable);
      res.trajectories.push_back(lamarck_conversions::trajectoryToMsg(r));
      if (req.motion_rate > 0.0) {
        res.motions.push_back(lamarck_conversions::motionToMsg(r.motion));
      }
      if (!r.stable) {
        unstable += (unstable.empty() ? "" : "; ") + ("vector " + std::to_string(k) + ": " + r.problem);
      }
    }
    res.success = true;
    res.message = unstable.empty() ? "evaluated " + std::to_string(results.size()) + " brains"
                                   : "unstable simulation (fitness NaN): " + unstable;
  } catch (const std::exception& e) {
    res = lamarck_msgs::Evaluate::Response();
    res.success = false;
    res.message = e.what();
  }
}

SimServer::SimServer(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
  using lamarck_conversions::above;
  pinned_path_ = lamarck_conversions::readString(private_nh, "config", "");
  const int threads = lamarck_conversions::readInt(private_nh, "threads", 0, 0);
  frame_rate_ = lamarck_conversions::readDouble(private_nh, "frame_rate", 30.0, above(0.0));
  limits_.max_vectors = lamarck_conversions::readInt(private_nh, "max_vectors", limits_.max_vectors, 1);
  limits_.max_simulated_seconds =
      lamarck_conversions::readDouble(private_nh, "max_simulated_seconds", limits_.max_simulated_seconds, above(0.0));
  limits_.max_steps = lamarck_conversions::readDouble(private_nh, "max_steps", limits_.max_steps, above(0.0));
  lamarck_conversions::SceneFrames frames;
  frames.fixed_frame = lamarck_conversions::readString(private_nh, "fixed_frame", frames.fixed_frame);
  frames.prefix = lamarck_conversions::readString(private_nh, "frame_prefix",
                                                  lamarck_conversions::framePrefixOf(nh.getNamespace()));
  if (!pinned_path_.empty()) {
    pinned_ = std::make_shared<const lamarck::Config>(lamarck::loadConfig(pinned_path_));
    pinned_digest_ = lamarck::settingsDigest(lamarck::simulationSettingsYaml(*pinned_));
  }
  queue_ = std::make_unique<lamarck::EvaluationQueue>(threads);  // 0: every core
  // For an evolver's estimate of a run's wall time: read from the master, it never waits on a
  // server that is frozen.
  private_nh.setParam("simulation_threads", queue_->threads());
  // Frame names carry a prefix (by default the namespace), so that the watch sessions of several
  // sim servers can share one ROS graph.
  scene_ = std::make_unique<lamarck_conversions::ScenePublisher>(nh, frames);
  evaluate_service_ = nh.advertiseService("evaluate", &SimServer::evaluate, this);
  watch_service_ = nh.advertiseService("watch", &SimServer::watch, this);
  // ServerInfo on a queue and thread of its own: a learner's probe is answered at once even
  // while every spinner thread simulates.
  ros::NodeHandle info_nh(nh);
  info_nh.setCallbackQueue(&info_queue_);
  info_service_ = info_nh.advertiseService("server_info", &SimServer::info, this);
  info_spinner_ = std::make_unique<ros::AsyncSpinner>(1, &info_queue_);
  info_spinner_->start();
  if (pinned_) {
    ROS_INFO("sim_server: %d threads, pinned to the settings of %s (timestep %g s, %s; digest %s)", queue_->threads(),
             pinned_path_.c_str(), pinned_->physics.timestep, lamarck::enumName(pinned_->physics.integrator).c_str(),
             pinned_digest_.c_str());
  } else {
    ROS_INFO("sim_server: %d threads, settings from each request", queue_->threads());
  }
}

std::shared_ptr<const lamarck::Config> SimServer::settingsFor(const std::string& settings,
                                                              const std::string& claimed_digest, std::string& digest) {
  if (settings.empty()) {
    if (!pinned_) {
      throw std::runtime_error("the request carries no settings, and this sim server has none of its own (~config)");
    }
    digest = pinned_digest_;
    return pinned_;
  }
  const lamarck::SettingsCache::Entry entry = settings_.get(settings, claimed_digest);
  if (pinned_ && entry.digest != pinned_digest_) {
    digest = pinned_digest_;
    throw std::runtime_error("this sim server is pinned to the settings of " + pinned_path_ + " (digest " +
                             pinned_digest_ + "), the request asks for others (digest " + entry.digest + ")");
  }
  digest = entry.digest;
  return entry.config;
}

bool SimServer::evaluate(lamarck_msgs::Evaluate::Request& req, lamarck_msgs::Evaluate::Response& res) {
  std::string digest;
  try {
    const std::shared_ptr<const lamarck::Config> config = settingsFor(req.settings, req.settings_digest, digest);
    evaluateRequest(*config, digest, req, res, limits_, models_, *queue_);
  } catch (const std::exception& e) {
    res = lamarck_msgs::Evaluate::Response();
    res.success = false;
    res.message = e.what();
  }
  res.settings_digest = digest;
  if (!res.success) {
    ROS_WARN("sim_server: rejected an Evaluate request: %s", res.message.c_str());
  }
  return true;
}

bool SimServer::info(lamarck_msgs::ServerInfo::Request& /*req*/, lamarck_msgs::ServerInfo::Response& res) {
  res.threads = static_cast<std::uint32_t>(queue_->threads());
  res.max_vectors = static_cast<std::uint32_t>(limits_.max_vectors);
  res.max_simulated_seconds = limits_.max_simulated_seconds;
  res.max_steps = limits_.max_steps;
  res.pinned_digest = pinned_digest_;
  return true;
}

bool SimServer::watch(lamarck_msgs::Watch::Request& req, lamarck_msgs::Watch::Response& res) {
  try {
    std::string digest;
    const std::shared_ptr<const lamarck::Config> config = settingsFor(req.settings, "", digest);
    const lamarck::Body body = lamarck_conversions::bodyFromMsg(req.body, config->robot.max_modules);
    const lamarck::Simulator simulator(body, *config);
    const lamarck::TaskConfig task = lamarck_conversions::taskFromMsg(req.task);
    const std::string too_long =
        lamarck::checkStepLimit(lamarck::stepsPerEvaluation(task.duration, config->physics.timestep), limits_.max_steps,
                                "the walk", "~max_steps");
    if (!too_long.empty()) {
      throw std::invalid_argument(too_long);
    }
    if (!std::isfinite(req.speed) || req.speed < 0.0) {
      throw std::invalid_argument("speed must be a non-negative number");
    }
    // The URDF first, so that a robot_state_publisher or rviz started now shows this body.
    scene_->describe(lamarck::buildUrdf(simulator.model(), config->robot, scene_->frames().prefix));
    scene_->publishEnvironment(lamarck_conversions::environmentMarkers(config->environment, config->physics.ground_size,
                                                                       scene_->frames(), ros::Time::now()));
    lamarck_conversions::SceneStream stream(simulator.model(), task.targets, task.target_tolerance, scene_->frames());
    const ros::WallTime start = ros::WallTime::now();
    const auto on_frame = [&](const mjModel_* /*model*/, const mjData_* d) {
      const double t = lamarck::simulationTime(d);
      scene_->publish(stream.next(d, ros::Time::now()));
      if (req.speed > 0.0) {
        const ros::WallTime due = start + ros::WallDuration(t / req.speed);
        const ros::WallDuration wait = due - ros::WallTime::now();
        if (wait > ros::WallDuration(0)) {
          wait.sleep();
        }
      }
    };
    const lamarck::EvaluationResult r = simulator.evaluateOne(req.brain.weights, task, on_frame, 1.0 / frame_rate_);
    res.success = r.stable;
    res.fitness = r.fitness;
    res.targets_reached = static_cast<std::uint32_t>(r.targets_reached);
    res.message = r.stable ? "watched one evaluation" : r.problem;
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    ROS_WARN("sim_server: rejected a Watch request: %s", res.message.c_str());
  }
  return true;
}

}  // namespace lamarck_sim

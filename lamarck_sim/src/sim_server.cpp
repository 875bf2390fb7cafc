#include "lamarck_sim/sim_server.hpp"

#include <cmath>
#include <thread>

#include "lamarck_core/point_navigation.hpp"
#include "lamarck_core/simulator.hpp"
#include "lamarck_sim/conversions.hpp"
#include "lamarck_sim/default_config.hpp"

namespace lamarck_sim {

void evaluateRequest(const lamarck::Config& config, int threads, const lamarck_msgs::Evaluate::Request& req,
                     lamarck_msgs::Evaluate::Response& res) {
  res = lamarck_msgs::Evaluate::Response();
  try {
    const lamarck::Body body = bodyFromMsg(req.body, config.robot.max_modules);
    const lamarck::Simulator simulator(body, config);
    std::vector<std::vector<double>> batch;
    batch.reserve(req.brains.size());
    for (const auto& brain : req.brains) {
      batch.push_back(brain.weights);
    }
    const lamarck::TaskConfig task = taskFromMsg(req.task);
    const std::vector<lamarck::EvaluationResult> results = simulator.evaluate(batch, task, threads);
    std::string unstable;
    for (std::size_t k = 0; k < results.size(); ++k) {
      const auto& r = results[k];
      res.fitness.push_back(r.fitness);
      res.targets_reached.push_back(static_cast<std::uint32_t>(r.targets_reached));
      res.stable.push_back(r.stable);
      res.trajectories.push_back(trajectoryToMsg(r));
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
  std::string config_path;
  if (!private_nh.getParam("config", config_path)) config_path = lamarck_sim::defaultConfigPath();
  config_ = lamarck::loadConfig(config_path);
  private_nh.param("threads", threads_, config_.threads);
  private_nh.param("frame_rate", frame_rate_, 30.0);
  if (threads_ <= 0) {
    threads_ = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  }
  scene_ = std::make_unique<ScenePublisher>(nh, "world", "");
  evaluate_service_ = nh.advertiseService("evaluate", &SimServer::evaluate, this);
  watch_service_ = nh.advertiseService("watch", &SimServer::watch, this);
  ROS_INFO("sim_server: %d threads, timestep %g s (%s), config %s", threads_, config_.physics.timestep,
           config_.physics.integrator.c_str(), config_path.c_str());
}

bool SimServer::evaluate(lamarck_msgs::Evaluate::Request& req, lamarck_msgs::Evaluate::Response& res) {
  evaluateRequest(config_, threads_, req, res);
  if (!res.success) {
    ROS_WARN("sim_server: rejected an Evaluate request: %s", res.message.c_str());
  }
  return true;
}

bool SimServer::watch(lamarck_msgs::Watch::Request& req, lamarck_msgs::Watch::Response& res) {
  try {
    const lamarck::Body body = bodyFromMsg(req.body, config_.robot.max_modules);
    const lamarck::Simulator simulator(body, config_);
    const lamarck::TaskConfig task = taskFromMsg(req.task);
    if (!std::isfinite(req.speed) || req.speed < 0.0) {
      throw std::invalid_argument("speed must be a non-negative number");
    }
    std::vector<lamarck::Vec2> path;
    const ros::WallTime start = ros::WallTime::now();
    const auto on_frame = [&](const mjModel_* m, const mjData_* d) {
      const double t = lamarck::simulationTime(d);
      path.push_back(lamarck::corePosition(d));
      scene_->publish(m, d, path, task.targets, task.target_tolerance);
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

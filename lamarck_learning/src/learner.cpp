#include "lamarck_learning/learner.hpp"

#include <thread>

#include "lamarck_sim/conversions.hpp"
#include "lamarck_sim/default_config.hpp"

namespace lamarck_learning {

std::vector<lamarck::EvaluationResult> resultsFromResponse(const lamarck_msgs::Evaluate::Response& res) {
  std::vector<lamarck::EvaluationResult> results(res.fitness.size());
  for (std::size_t k = 0; k < results.size(); ++k) {
    lamarck::EvaluationResult& r = results[k];
    r.fitness = res.fitness[k];
    r.targets_reached = k < res.targets_reached.size() ? static_cast<int>(res.targets_reached[k]) : 0;
    r.stable = k < res.stable.size() ? static_cast<bool>(res.stable[k]) : true;
    if (k < res.trajectories.size()) {
      const lamarck_msgs::Trajectory& t = res.trajectories[k];
      r.times = t.time;
      for (const auto& p : t.core) {
        r.core_positions.push_back({p.x, p.y, p.z});
      }
      r.qpos_width = static_cast<int>(t.qpos_width);
      r.qpos = t.qpos;
      if (!r.core_positions.empty()) {
        r.final_position = r.core_positions.back();
      }
    }
  }
  return results;
}

Learner::Learner(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
  std::string config_path;
  if (!private_nh.getParam("config", config_path)) config_path = lamarck_sim::defaultConfigPath();
  config_ = lamarck::loadConfig(config_path);
  servers_ = lamarck_sim::readNameList(private_nh, "sim_servers", {"evaluate"});
  private_nh.param("call_timeout", call_timeout_, 60.0);
  if (servers_.empty()) {
    throw std::runtime_error("~sim_servers lists no server");
  }
  service_ = nh.advertiseService("learn", &Learner::learn, this);
  std::string list;
  for (const auto& s : servers_) {
    list += (list.empty() ? "" : ", ") + s;
  }
  ROS_INFO("learner: RevDE %d x %d, sim servers: %s", config_.revde.population, config_.revde.iterations, list.c_str());
}

std::vector<lamarck::EvaluationResult> Learner::evaluateBatch(const lamarck_msgs::RobotBody& body,
                                                              const lamarck_msgs::TaskSettings& task,
                                                              const std::vector<std::vector<double>>& batch,
                                                              std::vector<long>& counts) {
  const std::size_t n = std::min(servers_.size(), batch.size());
  std::vector<std::vector<lamarck::EvaluationResult>> shares(n);
  std::vector<std::string> errors(n);
  std::vector<std::size_t> served_by(n, 0);
  std::vector<std::thread> calls;
  std::size_t begin = 0;
  for (std::size_t s = 0; s < n; ++s) {
    const std::size_t size = batch.size() / n + (s < batch.size() % n ? 1 : 0);
    const std::size_t end = begin + size;
    calls.emplace_back([&, s, begin, end]() {
      lamarck_msgs::Evaluate srv;
      srv.request.body = body;
      srv.request.task = task;
      for (std::size_t k = begin; k < end; ++k) {
        srv.request.brains.push_back(lamarck_sim::weightsToMsg(batch[k]));
      }
      // Try this share's server first, then the others.
      for (std::size_t attempt = 0; attempt < servers_.size(); ++attempt) {
        const std::size_t server = (s + attempt) % servers_.size();
        const std::string& name = servers_[server];
        if (!ros::service::waitForService(name, ros::Duration(call_timeout_))) {
          errors[s] += name + " is not available; ";
          continue;
        }
        if (!ros::service::call(name, srv)) {
          errors[s] += "the call to " + name + " failed; ";
          continue;
        }
        if (!srv.response.success) {
          errors[s] = name + " rejected the batch: " + srv.response.message;
          return;  // a bad request stays bad on every server
        }
        shares[s] = resultsFromResponse(srv.response);
        errors[s].clear();
        served_by[s] = server;
        return;
      }
    });
    begin = end;
  }
  for (auto& c : calls) {
    c.join();
  }
  std::vector<lamarck::EvaluationResult> results;
  results.reserve(batch.size());
  for (std::size_t s = 0; s < n; ++s) {
    if (!errors[s].empty()) {
      throw std::runtime_error(errors[s]);
    }
    counts[served_by[s]] += static_cast<long>(shares[s].size());
    for (auto& r : shares[s]) {
      results.push_back(std::move(r));
    }
  }
  return results;
}

bool Learner::learn(lamarck_msgs::Learn::Request& req, lamarck_msgs::Learn::Response& res) {
  try {
    const lamarck::Body body = lamarck_sim::bodyFromMsg(req.body, config_.robot.max_modules);
    const lamarck::TaskConfig task = lamarck_sim::taskFromMsg(req.task);
    lamarck::validateTask(task);
    const lamarck_msgs::RobotBody body_msg = lamarck_sim::bodyToMsg(body);
    std::vector<long> counts(servers_.size(), 0);
    const lamarck::LearningOutcome outcome = lamarck::learnBrain(
        body, req.inherited.weights, req.seed, config_, [&](const std::vector<std::vector<double>>& batch) {
          return evaluateBatch(body_msg, req.task, batch, counts);
        });
    res.success = true;
    res.learned = outcome.learned;
    res.weights = lamarck_sim::weightsToMsg(outcome.weights);
    res.fitness_before = outcome.fitness_before;
    res.fitness_after = outcome.fitness_after;
    res.evaluations = static_cast<std::uint32_t>(outcome.evaluations);
    res.best_fitness_history = outcome.best_fitness_history;
    res.trajectory = lamarck_sim::trajectoryToMsg(outcome.best);
    for (long c : counts) {
      res.evaluations_per_server.push_back(static_cast<std::uint32_t>(c));
    }
    res.message = outcome.learned ? "learned with " + std::to_string(outcome.evaluations) + " evaluations"
                                  : "a body without hinges cannot move: fitness 0, not learned";
  } catch (const std::exception& e) {
    res = lamarck_msgs::Learn::Response();
    res.success = false;
    res.message = e.what();
    ROS_WARN("learner: rejected a Learn request: %s", res.message.c_str());
  }
  return true;
}

}  // namespace lamarck_learning

#include "lamarck_learning/learner.hpp"

#include <lamarck_msgs/ServerInfo.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_conversions/run_messages.hpp"
#include "lamarck_core/request_cost.hpp"

namespace lamarck_learning {

std::string infoServiceOf(const std::string& evaluate_service) {
  return lamarck_conversions::siblingName(evaluate_service, "server_info");
}

EvaluationDispatcher::Server simServer(const std::string& evaluate_service, int jobs_per_call, int calls) {
  EvaluationDispatcher::Server server;
  server.name = evaluate_service;
  server.jobs_per_call = jobs_per_call;
  server.concurrent_calls = calls;
  server.call = [evaluate_service](const std::vector<EvaluationJob>& jobs) {
    const EvaluationContext& context = *jobs.front().context;
    lamarck_msgs::Evaluate srv;
    srv.request.settings = context.settings;
    srv.request.settings_digest = context.settings_digest;
    srv.request.body = context.body;
    srv.request.task = context.task;
    srv.request.motion_rate = context.motion_rate;
    for (const EvaluationJob& job : jobs) {
      srv.request.brains.push_back(lamarck_conversions::weightsToMsg(job.weights));
    }
    if (!ros::service::call(evaluate_service, srv)) {
      throw std::runtime_error("the call to " + evaluate_service + " failed");
    }
    const std::string& ran = srv.response.settings_digest;
    if (!ran.empty() && ran != context.settings_digest) {
      throw lamarck::IncompatibleServer(srv.response.success ? "it ran settings " + ran + ", not the " +
                                                                   context.settings_digest + " asked for"
                                                             : srv.response.message);
    }
    if (!srv.response.success) {
      throw lamarck::RejectedWork(srv.response.message);
    }
    return lamarck_conversions::resultsFromResponse(srv.response);
  };
  const std::string info = infoServiceOf(evaluate_service);
  server.probe = [info]() {
    lamarck_msgs::ServerInfo srv;
    return ros::service::call(info, srv);
  };
  return server;
}

Learner::Learner(ros::NodeHandle& nh, ros::NodeHandle& private_nh) {
  servers_ = lamarck_conversions::readNameList(private_nh, "sim_servers", {"evaluate"});
  if (servers_.empty()) {
    throw std::runtime_error("~sim_servers lists no server");
  }
  using lamarck_conversions::above;
  using lamarck_conversions::atLeast;
  startup_timeout_ = lamarck_conversions::readDouble(private_nh, "startup_timeout", startup_timeout_, atLeast(0.0));
  calls_per_server_ = lamarck_conversions::readInt(private_nh, "calls_per_server", calls_per_server_, 1);
  dispatch_ = lamarck_conversions::readDeadlines(private_nh, "", dispatch_);
  dispatch_.log_period =
      lamarck_conversions::readDouble(private_nh, "wait_log_period", dispatch_.log_period, above(0.0));
  max_learning_steps_ =
      lamarck_conversions::readDouble(private_nh, "max_learning_steps", max_learning_steps_, above(0.0));
  count_period_ = lamarck_conversions::readDouble(private_nh, "count_period", count_period_, above(0.0));
  counts_ = nh.advertise<lamarck_msgs::EvaluationCount>("evaluations_done", 1, true);
  publishCount(true);
  heartbeat_ = std::thread([this]() {
    std::unique_lock<std::mutex> lock(heartbeat_mutex_);
    while (
        !heartbeat_stop_.wait_for(lock, std::chrono::duration<double>(count_period_), [this]() { return stopping_; })) {
      if (ros::ok()) {
        publishCount(false);
      }
    }
  });
  service_ = nh.advertiseService("learn", &Learner::learn, this);
  std::string list;
  for (const auto& s : servers_) {
    list += (list.empty() ? "" : ", ") + s;
  }
  ROS_INFO("learner: sim servers %s; deadlines %g x the measured time, at least %g s", list.c_str(),
           dispatch_.deadline_factor, dispatch_.deadline_floor);
}

EvaluationDispatcher& Learner::dispatcher(double task_duration, double steps_per_evaluation) {
  const std::lock_guard<std::mutex> lock(dispatcher_mutex_);
  if (dispatcher_) {
    return *dispatcher_;
  }
  std::vector<EvaluationDispatcher::Server> servers;
  for (const std::string& name : servers_) {
    // A piece keeps all of a server's threads busy, within the limits it accepts.
    int piece = 1;
    lamarck_msgs::ServerInfo info;
    const std::string info_name = infoServiceOf(name);
    if (ros::service::waitForService(info_name, ros::Duration(startup_timeout_)) &&
        ros::service::call(info_name, info)) {
      piece = static_cast<int>(std::max<std::uint32_t>(1, std::min(info.response.threads, info.response.max_vectors)));
      if (task_duration > 0.0) {
        piece = std::max(1, std::min(piece, static_cast<int>(info.response.max_simulated_seconds / task_duration)));
      }
      if (steps_per_evaluation > 0.0 && info.response.max_steps > 0.0) {
        piece = std::max(1, static_cast<int>(std::min<double>(piece, info.response.max_steps / steps_per_evaluation)));
      }
      ROS_INFO("learner: %s: pieces of %d vectors (%u threads)", name.c_str(), piece, info.response.threads);
    } else {
      ROS_WARN("learner: %s does not answer %s: pieces of 1 vector for it", name.c_str(), info_name.c_str());
    }
    servers.push_back(simServer(name, piece, calls_per_server_));
  }
  dispatcher_ = std::make_unique<EvaluationDispatcher>(
      std::move(servers), dispatch_, [](const std::string& line) { ROS_WARN("learner: %s", line.c_str()); });
  return *dispatcher_;
}

std::vector<lamarck::EvaluationResult> Learner::evaluate(const std::shared_ptr<const EvaluationContext>& context,
                                                         const std::vector<std::vector<double>>& batch,
                                                         std::vector<long>& counts) {
  std::vector<EvaluationJob> jobs;
  jobs.reserve(batch.size());
  for (const auto& weights : batch) {
    jobs.push_back(EvaluationJob{context, weights});
  }
  EvaluationDispatcher::Hooks hooks;
  hooks.keep_going = []() { return ros::ok(); };
  // Counted as the pieces return, so that an evolver's rate shows the sim servers at work.
  hooks.on_done = [this](std::size_t /*job*/, const lamarck::EvaluationResult& /*result*/) {
    ++evaluations_done_;
    publishCount(false);
  };
  auto done = dispatcher(context->task.duration, context->steps_per_evaluation).run(jobs, hooks);
  for (std::size_t s = 0; s < done.jobs_by_server.size() && s < counts.size(); ++s) {
    counts[s] += done.jobs_by_server[s];
  }
  return std::move(done.results);
}

lamarck_msgs::Motion Learner::recordMotion(EvaluationContext context, const lamarck::LearningOutcome& outcome,
                                           double motion_rate, std::vector<long>& counts) {
  // Learning evaluates its batches without recording the whole state (it would multiply the
  // responses' size for vectors that are thrown away); the best vector is simulated once more
  // with it. Simulation is deterministic, so this is the evaluation learning scored.
  context.motion_rate = motion_rate;
  const std::vector<lamarck::EvaluationResult> again =
      evaluate(std::make_shared<const EvaluationContext>(std::move(context)), {outcome.weights}, counts);
  const double fitness = again.front().fitness;
  if (!(fitness == outcome.fitness_after) && !(std::isnan(fitness) && std::isnan(outcome.fitness_after))) {
    throw std::runtime_error("recording the best brain's motion gave fitness " + std::to_string(fitness) +
                             ", learning found " + std::to_string(outcome.fitness_after) +
                             ": the sim servers do not simulate alike");
  }
  return lamarck_conversions::motionToMsg(again.front().motion);
}

void Learner::evaluateOnly(const lamarck_msgs::Learn::Request& req, const lamarck::Body& body,
                           const std::shared_ptr<EvaluationContext>& context, std::vector<long>& counts,
                           lamarck_msgs::Learn::Response& res) {
  res.success = true;
  res.learned = false;
  res.weights = req.inherited;
  if (body.hinges().empty()) {
    // As learning has it: a body without hinges cannot move, fitness 0.
    res.message = "a body without hinges cannot move: fitness 0, not evaluated";
  } else {
    context->motion_rate = req.motion_rate;
    const std::vector<lamarck::EvaluationResult> results = evaluate(context, {req.inherited.weights}, counts);
    const lamarck::EvaluationResult& r = results.front();
    res.fitness_before = r.fitness;
    res.fitness_after = r.fitness;
    res.evaluations = 1;
    res.trajectory = lamarck_conversions::trajectoryToMsg(r);
    if (req.motion_rate > 0.0) {
      res.motion = lamarck_conversions::motionToMsg(r.motion);
    }
    res.message = "evaluated once, not learned";
  }
  for (long c : counts) {
    res.evaluations_per_server.push_back(static_cast<std::uint32_t>(c));
  }
}

namespace {

void fail(lamarck_msgs::Learn::Response& res, std::uint8_t failure, const std::string& message) {
  res = lamarck_msgs::Learn::Response();
  res.success = false;
  res.failure = failure;
  res.message = message;
  ROS_WARN("learner: could not learn a newborn: %s", message.c_str());
}

}  // namespace

Learner::~Learner() {
  {
    const std::lock_guard<std::mutex> lock(heartbeat_mutex_);
    stopping_ = true;
  }
  heartbeat_stop_.notify_all();
  heartbeat_.join();
}

void Learner::publishCount(bool now) {
  const std::lock_guard<std::mutex> lock(count_mutex_);
  const ros::WallTime time = ros::WallTime::now();
  if (!now && (time - last_count_).toSec() < count_period_) {
    return;
  }
  last_count_ = time;
  lamarck_msgs::EvaluationCount msg;
  msg.evaluations = evaluations_done_;
  msg.open_requests = open_requests_;
  msg.started.assign(started_.begin(), started_.end());
  counts_.publish(msg);
}

bool Learner::learn(lamarck_msgs::Learn::Request& req, lamarck_msgs::Learn::Response& res) {
  ++open_requests_;
  if (!req.request_key.empty()) {
    {
      const std::lock_guard<std::mutex> lock(count_mutex_);
      started_.insert(req.request_key);
    }
    publishCount(true);  // its caller's deadline runs from now
  }
  learnRequest(req, res);
  --open_requests_;
  if (!req.request_key.empty()) {
    const std::lock_guard<std::mutex> lock(count_mutex_);
    started_.erase(started_.find(req.request_key));
  }
  publishCount(true);  // the request's last pieces, and one request fewer
  return true;
}

void Learner::learnRequest(lamarck_msgs::Learn::Request& req, lamarck_msgs::Learn::Response& res) {
  try {
    if (req.settings.empty()) {
      throw std::invalid_argument("the request carries no settings");
    }
    lamarck::SettingsCache::Entry settings;
    try {
      settings = settings_.get(req.settings, req.settings_digest);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());  // settings that do not parse are the request's fault
    }
    const lamarck::Config& config = *settings.config;
    const lamarck::Body body = lamarck_conversions::bodyFromMsg(req.body, config.robot.max_modules);
    lamarck::TaskConfig task;
    try {
      task = lamarck_conversions::taskFromMsg(req.task);
      lamarck::validateTask(task);
    } catch (const std::runtime_error& e) {
      throw std::invalid_argument(e.what());  // a task that is not one is the request's fault
    }
    if (!std::isfinite(req.motion_rate) || req.motion_rate < 0.0) {
      throw std::invalid_argument("motion_rate must be 0 (none) or positive");
    }
    // Refused before anything runs: RevDE's budget times the task's steps (revde.population,
    // revde.iterations, physics.timestep and task.duration of the request).
    const std::string too_long = lamarck::checkStepLimit(
        lamarck::learningSteps(config, task.duration, req.motion_rate > 0.0), max_learning_steps_,
        "the learning (RevDE's evaluations times the task's steps)", "~max_learning_steps");
    if (!too_long.empty()) {
      throw std::invalid_argument(too_long);
    }
    auto context = std::make_shared<EvaluationContext>();
    context->body = lamarck_conversions::bodyToMsg(body);
    context->task = req.task;
    // The servers get the settings as this learner reads them, and must run exactly those.
    context->settings = lamarck::simulationSettingsYaml(config);
    context->settings_digest = settings.digest;
    context->steps_per_evaluation = lamarck::stepsPerEvaluation(task.duration, config.physics.timestep);
    std::vector<long> counts(servers_.size(), 0);
    if (req.evaluate_only) {
      evaluateOnly(req, body, context, counts, res);
      res.settings_digest = settings.digest;
      return;
    }
    const lamarck::LearningOutcome outcome = lamarck::learnBrain(
        body, req.inherited.weights, req.seed, config,
        [&](const std::vector<std::vector<double>>& batch) { return evaluate(context, batch, counts); });
    res.success = true;
    res.settings_digest = settings.digest;
    res.learned = outcome.learned;
    res.weights = lamarck_conversions::weightsToMsg(outcome.weights);
    res.fitness_before = outcome.fitness_before;
    res.fitness_after = outcome.fitness_after;
    res.evaluations = static_cast<std::uint32_t>(outcome.evaluations);
    res.best_fitness_history = outcome.best_fitness_history;
    res.trajectory = lamarck_conversions::trajectoryToMsg(outcome.best);
    if (outcome.learned && req.motion_rate > 0.0) {
      res.motion = recordMotion(*context, outcome, req.motion_rate, counts);
    }
    for (long c : counts) {
      res.evaluations_per_server.push_back(static_cast<std::uint32_t>(c));
    }
    res.message = outcome.learned ? "learned with " + std::to_string(outcome.evaluations) + " evaluations"
                                  : "a body without hinges cannot move: fitness 0, not learned";
  } catch (const lamarck::RejectedWork& e) {
    fail(res, lamarck_msgs::Learn::Response::BAD_REQUEST, e.what());
  } catch (const std::invalid_argument& e) {
    fail(res, lamarck_msgs::Learn::Response::BAD_REQUEST, e.what());
  } catch (const lamarck::IncompatibleServer& e) {
    fail(res, lamarck_msgs::Learn::Response::INCOMPATIBLE, e.what());
  } catch (const std::exception& e) {
    fail(res, lamarck_msgs::Learn::Response::FAULT, e.what());
  }
}

}  // namespace lamarck_learning

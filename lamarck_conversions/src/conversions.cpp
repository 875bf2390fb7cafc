#include "lamarck_conversions/conversions.hpp"

#include <stdexcept>

namespace lamarck_conversions {

lamarck::Body bodyFromMsg(const lamarck_msgs::RobotBody& msg, int max_modules) {
  std::vector<lamarck::ModuleSpec> specs;
  specs.reserve(msg.modules.size());
  for (const auto& m : msg.modules) {
    specs.push_back(lamarck::ModuleSpec{m.type, m.rotation, m.parent, m.slot});
  }
  return lamarck::Body::fromSpecs(specs, max_modules);
}

lamarck_msgs::RobotBody bodyToMsg(const lamarck::Body& body) {
  lamarck_msgs::RobotBody msg;
  for (const lamarck::Module& m : body.modules()) {
    lamarck_msgs::Module out;
    out.type = static_cast<std::uint8_t>(m.type);
    out.rotation = static_cast<std::uint8_t>(m.rotation);
    out.parent = m.parent;
    out.slot = static_cast<std::uint8_t>(m.slot);
    for (std::size_t k = 0; k < 3; ++k) {
      out.grid[k] = m.grid[k];
    }
    msg.modules.push_back(out);
  }
  return msg;
}

lamarck::TaskConfig taskFromMsg(const lamarck_msgs::TaskSettings& msg) {
  lamarck::TaskConfig task;
  if (!lamarck::enumFromName(msg.kind, task.kind)) {
    throw std::runtime_error("TaskSettings: kind is '" + msg.kind + "'; it must be " +
                             lamarck::enumChoices<lamarck::TaskKind>());
  }
  task.duration = msg.duration;
  task.control_rate = msg.control_rate;
  task.sample_rate = msg.sample_rate;
  task.targets.clear();
  for (const auto& p : msg.targets) {
    task.targets.push_back(lamarck::Vec2{p.x, p.y});
  }
  task.target_tolerance = msg.target_tolerance;
  task.path_penalty = msg.path_penalty;
  task.steering_exponent = msg.steering_exponent;
  task.steering = msg.steering;
  // The message carries the configuration's word; one the option lacks fails as validateTask does.
  if (!lamarck::enumFromName(msg.control_timing, task.control_timing)) {
    throw std::runtime_error("TaskSettings: control_timing is '" + msg.control_timing + "'; it must be " +
                             lamarck::enumChoices<lamarck::ControlTiming>());
  }
  task.heading = msg.heading;
  task.lateral_penalty = msg.lateral_penalty;
  return task;
}

lamarck_msgs::TaskSettings taskToMsg(const lamarck::TaskConfig& task) {
  lamarck_msgs::TaskSettings msg;
  msg.kind = lamarck::enumName(task.kind);
  msg.duration = task.duration;
  msg.control_rate = task.control_rate;
  msg.sample_rate = task.sample_rate;
  for (const auto& p : task.targets) {
    geometry_msgs::Point point;
    point.x = p.x;
    point.y = p.y;
    msg.targets.push_back(point);
  }
  msg.target_tolerance = task.target_tolerance;
  msg.path_penalty = task.path_penalty;
  msg.steering_exponent = task.steering_exponent;
  msg.steering = task.steering;
  msg.control_timing = lamarck::enumName(task.control_timing);
  msg.heading = task.heading;
  msg.lateral_penalty = task.lateral_penalty;
  return msg;
}

lamarck_msgs::CpgWeights weightsToMsg(const std::vector<double>& weights) {
  lamarck_msgs::CpgWeights msg;
  msg.weights = weights;
  return msg;
}

lamarck_msgs::Trajectory trajectoryToMsg(const lamarck::EvaluationResult& result) {
  lamarck_msgs::Trajectory msg;
  msg.time = result.times;
  msg.core.reserve(result.core_positions.size());
  for (const auto& p : result.core_positions) {
    geometry_msgs::Point point;
    point.x = p[0];
    point.y = p[1];
    point.z = p[2];
    msg.core.push_back(point);
  }
  return msg;
}

lamarck_msgs::Motion motionToMsg(const lamarck::Motion& motion) {
  lamarck_msgs::Motion msg;
  msg.rate = motion.rate;
  msg.time = motion.times;
  msg.qpos_width = static_cast<std::uint32_t>(motion.qpos_width);
  msg.qpos = motion.qpos;
  return msg;
}

lamarck::Motion motionFromMsg(const lamarck_msgs::Motion& msg) {
  lamarck::Motion motion;
  motion.rate = msg.rate;
  motion.times = msg.time;
  motion.qpos_width = static_cast<int>(msg.qpos_width);
  motion.qpos = msg.qpos;
  return motion;
}

}  // namespace lamarck_conversions

// Conversions between lamarck_msgs and the core's types (ROS parameters: parameters.hpp).
#pragma once

#include <lamarck_msgs/CpgWeights.h>
#include <lamarck_msgs/Motion.h>
#include <lamarck_msgs/RobotBody.h>
#include <lamarck_msgs/TaskSettings.h>
#include <lamarck_msgs/Trajectory.h>

#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/motion.hpp"
#include "lamarck_core/simulator.hpp"

namespace lamarck_conversions {

/// Throws std::invalid_argument (from Body::fromSpecs) for a body that is not valid.
lamarck::Body bodyFromMsg(const lamarck_msgs::RobotBody& msg, int max_modules);
lamarck_msgs::RobotBody bodyToMsg(const lamarck::Body& body);

/// Throws std::invalid_argument for a kind that is not a task.kind.
lamarck::TaskConfig taskFromMsg(const lamarck_msgs::TaskSettings& msg);
lamarck_msgs::TaskSettings taskToMsg(const lamarck::TaskConfig& task);

lamarck_msgs::CpgWeights weightsToMsg(const std::vector<double>& weights);

lamarck_msgs::Trajectory trajectoryToMsg(const lamarck::EvaluationResult& result);

lamarck_msgs::Motion motionToMsg(const lamarck::Motion& motion);
lamarck::Motion motionFromMsg(const lamarck_msgs::Motion& msg);

}  // namespace lamarck_conversions

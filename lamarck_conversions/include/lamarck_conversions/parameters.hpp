// ROS parameters the nodes share: lists of service names, and the deadlines of the work a node
// hands to its servers (the learner's Evaluate calls, the evolver's Learn calls).
#pragma once

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "lamarck_core/work_dispatcher.hpp"

namespace lamarck_conversions {

/// Reads a list of names from a parameter given either as a list (launch files, rosparam) or
/// as one string "a,b" / "[a, b]" (the _param:=value form of the command line).
std::vector<std::string> readNameList(const ros::NodeHandle& nh, const std::string& key,
                                      const std::vector<std::string>& fallback);

/// The names of one string "a,b" / "[a, b]" (readNameList's string form): split at commas, with
/// brackets, spaces and quotes dropped and empty names left out.
std::vector<std::string> splitNameList(const std::string& text);

/// A name in the namespace of another: siblingName("/a/evaluate", "server_info") is
/// "/a/server_info", siblingName("evaluate", "server_info") "server_info". The services and
/// topics a node offers beside its main service are found this way.
std::string siblingName(const std::string& name, const std::string& sibling);

/// The deadlines of a dispatcher: parameters <prefix>deadline_factor, <prefix>deadline_floor,
/// <prefix>first_deadline, <prefix>silence_limit and probe_period, each keeping its value in
/// `defaults` when not set.
/// Throws std::runtime_error naming them when the factor is below 1 or a period not positive.
lamarck::DispatchSettings readDeadlines(const ros::NodeHandle& nh, const std::string& prefix,
                                        lamarck::DispatchSettings defaults);

}  // namespace lamarck_conversions

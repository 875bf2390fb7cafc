// ROS parameters the nodes share: strict readers of single values, lists of service names, and
// the deadlines of the work a node hands to its servers (the learner's Evaluate calls, the
// evolver's Learn calls).
#pragma once

#include <ros/node_handle.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "lamarck_core/work_dispatcher.hpp"

namespace lamarck_conversions {

/// A parameter that is set but of the wrong type or out of range. Its message names the
/// parameter, the value given and what was expected, e.g.
/// `~seed is "abc" (text); expected an integer >= 0`.
class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The lowest value a number parameter may take: atLeast(1) admits 1, above(0) does not admit 0.
struct Bound {
  double value = -std::numeric_limits<double>::infinity();
  bool inclusive = true;
};
inline Bound atLeast(double value) { return {value, true}; }
inline Bound above(double value) { return {value, false}; }

/// The reader every node uses for its parameters: a parameter that is not set keeps `fallback`;
/// one that is set must be of the type asked for (a number for a double, an integer for an int,
/// text for a string) and within its bound, or ParameterError is thrown. Nothing falls back
/// silently on a value of the wrong type, as NodeHandle::param does.
int readInt(const ros::NodeHandle& nh, const std::string& key, int fallback, int minimum);
double readDouble(const ros::NodeHandle& nh, const std::string& key, double fallback, Bound bound);
std::string readString(const ros::NodeHandle& nh, const std::string& key, const std::string& fallback);

/// Reads a list of names from a parameter given either as a list (launch files, rosparam) or
/// as one string "a,b" / "[a, b]" (the _param:=value form of the command line). Throws
/// ParameterError when it is set to anything else (a number, a list holding a number).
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
/// `defaults` when not set. Throws ParameterError naming the first that is not a number, or below 1
/// (the factor) or not positive (the others).
lamarck::DispatchSettings readDeadlines(const ros::NodeHandle& nh, const std::string& prefix,
                                        lamarck::DispatchSettings defaults);

}  // namespace lamarck_conversions

// A simulated robot's state as the messages rviz shows: a tf frame per module (from the
// "module_<i>" sites) and a MarkerArray that clears what an earlier robot left, then draws a box
// per collision geom (coloured by module type), the path so far and the targets. Published live
// (ScenePublisher) or written to a bag (export_replay).
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "lamarck_core/config.hpp"

struct mjModel_;
struct mjData_;

namespace lamarck_conversions {

struct SceneMessages {
  std::vector<geometry_msgs::TransformStamped> frames;
  visualization_msgs::MarkerArray markers;
};

/// Where the scene goes: the fixed frame every pose is given in, and a prefix put before every
/// module frame's name and every marker namespace (so that several sessions share one graph).
struct SceneFrames {
  std::string fixed_frame = "world";
  std::string prefix;
};

/// The scene of the state in `data` (its kinematics must be current), stamped `stamp`.
SceneMessages sceneMessages(const mjModel_* model, const mjData_* data, const std::vector<lamarck::Vec2>& path,
                            const std::vector<lamarck::Vec2>& targets, double target_tolerance, const ros::Time& stamp,
                            const SceneFrames& frames);

/// The frame prefix of a node in `ns`: "" in the root namespace, else the namespace without
/// its leading slash and with a trailing one ("/lamarckian_1" gives "lamarckian_1/").
std::string framePrefixOf(const std::string& ns);

}  // namespace lamarck_conversions

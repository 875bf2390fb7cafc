// A simulated robot's state as ROS shows it: the floating base as the transform
// fixed_frame -> <prefix>core, the hinge angles as a sensor_msgs/JointState (from which
// robot_state_publisher, given the body's URDF, computes every other link), and markers for
// what the URDF does not hold: the path the core has walked and the targets. Published live
// (ScenePublisher) or written to a bag (export_replay).
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <ros/time.h>
#include <sensor_msgs/JointState.h>
#include <visualization_msgs/MarkerArray.h>

#include <optional>
#include <string>
#include <vector>

#include "lamarck_core/config.hpp"

struct mjModel_;
struct mjData_;

namespace lamarck_conversions {

struct SceneMessages {
  geometry_msgs::TransformStamped base;     ///< fixed_frame -> <prefix>core
  sensor_msgs::JointState joints;           ///< every hinge's angle, in the model's joint order
  visualization_msgs::MarkerArray markers;  ///< only what changed since the last frame (may be empty)
};

/// Where the scene goes: the fixed frame the base is given in, and a prefix put before the
/// core's frame name (as before every link of the body's URDF) and every marker namespace, so
/// that several robots share one graph.
struct SceneFrames {
  std::string fixed_frame = "world";
  std::string prefix;
};

/// The messages of the successive frames of one body's walks. The markers are sent
/// incrementally: the first frame of a walk clears what an earlier walk left and draws the
/// targets, every later one adds the path's newest segment; the targets are drawn again once a
/// second (of stamps), for viewers that join late.
class SceneStream {
 public:
  SceneStream(const mjModel_* model, std::vector<lamarck::Vec2> targets, double target_tolerance, SceneFrames frames);

  /// The next frame begins a new walk.
  void restart();
  /// The messages of the state in `data` (its kinematics must be current), stamped `stamp`.
  SceneMessages next(const mjData_* data, const ros::Time& stamp);

  const SceneFrames& frames() const { return frames_; }

 private:
  void addTargets(const ros::Time& stamp, visualization_msgs::MarkerArray& markers) const;

  const mjModel_* model_;
  std::vector<lamarck::Vec2> targets_;
  double target_tolerance_;
  SceneFrames frames_;
  std::vector<int> hinge_joints_;
  std::vector<std::string> hinge_names_;
  std::optional<lamarck::Vec2> last_point_;
  int segments_ = 0;
  ros::Time targets_drawn_;
};

/// Markers of an environment's ground (namespace <prefix>environment): none for flat ground
/// (rviz's grid shows it), a thin box in the slope's plane for a slope (`ground_size` its side),
/// and the height field as a triangle list for rough ground, at most `max_cells` cells a side
/// (the field's samples thinned out evenly). They never change during a walk: publish them once,
/// latched (ScenePublisher::publishEnvironment).
visualization_msgs::MarkerArray environmentMarkers(const lamarck::EnvironmentConfig& environment, double ground_size,
                                                   const SceneFrames& frames, const ros::Time& stamp,
                                                   int max_cells = 100);

/// The frame prefix of a node in `ns`: "" in the root namespace, else the namespace without
/// its leading slash and with a trailing one ("/lamarckian_1" gives "lamarckian_1/").
std::string framePrefixOf(const std::string& ns);

}  // namespace lamarck_conversions

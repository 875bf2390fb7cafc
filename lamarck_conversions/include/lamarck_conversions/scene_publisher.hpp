// Publishes a simulated robot for rviz: the scene's tf frames and its MarkerArray (topic
// "robot_markers" in the node handle's namespace).
#pragma once

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <vector>

#include "lamarck_conversions/scene_messages.hpp"
#include "lamarck_core/config.hpp"

namespace lamarck_conversions {

class ScenePublisher {
 public:
  ScenePublisher(ros::NodeHandle& nh, SceneFrames frames);

  /// Publishes the state in `data` (its kinematics must be current), the path so far and the
  /// targets, stamped `stamp` (now when not given).
  void publish(const mjModel_* model, const mjData_* data, const std::vector<lamarck::Vec2>& path,
               const std::vector<lamarck::Vec2>& targets, double target_tolerance, ros::Time stamp = ros::Time());

  /// Publishes a scene made elsewhere (e.g. from a recorded motion).
  void publish(const SceneMessages& scene);

  const SceneFrames& frames() const { return frames_; }

 private:
  tf2_ros::TransformBroadcaster broadcaster_;
  ros::Publisher markers_;
  SceneFrames frames_;
};

}  // namespace lamarck_conversions

// Publishes a simulated robot for rviz: a tf frame per module (from the "module_<i>" sites)
// and a MarkerArray with a box per collision geom, the path so far and the targets.
#pragma once

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <string>
#include <vector>

#include "lamarck_core/config.hpp"

struct mjModel_;
struct mjData_;

namespace lamarck_sim {

class ScenePublisher {
 public:
  /// frame: the fixed frame (e.g. "world"); prefix goes before every module frame name.
  ScenePublisher(ros::NodeHandle& nh, std::string frame, std::string prefix);

  /// Publishes the state in `data` (its kinematics must be current), the path so far and targets.
  void publish(const mjModel_* model, const mjData_* data, const std::vector<lamarck::Vec2>& path,
               const std::vector<lamarck::Vec2>& targets, double target_tolerance);

 private:
  tf2_ros::TransformBroadcaster broadcaster_;
  ros::Publisher markers_;
  std::string frame_;
  std::string prefix_;
};

}  // namespace lamarck_sim

// Publishes a simulated robot for ROS tools, in the node handle's namespace: the parameter
// "robot_description" (the body's URDF), "joint_states" (sensor_msgs/JointState) for
// robot_state_publisher, the floating base on tf, "robot_markers" (the path and targets) and,
// latched, "environment_markers" (the ground of the environment, environmentMarkers).
#pragma once

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <string>

#include "lamarck_conversions/scene_messages.hpp"

namespace lamarck_conversions {

class ScenePublisher {
 public:
  explicit ScenePublisher(ros::NodeHandle& nh, SceneFrames frames);

  /// Sets the parameter robot_description (read by robot_state_publisher and rviz when they start).
  void describe(const std::string& urdf);
  /// Publishes a frame's messages.
  void publish(const SceneMessages& scene);
  /// Publishes the environment's markers, latched: what was drawn before is deleted first (an
  /// empty array draws nothing, as for flat ground).
  void publishEnvironment(const visualization_msgs::MarkerArray& markers);

  const SceneFrames& frames() const { return frames_; }

 private:
  ros::NodeHandle nh_;
  tf2_ros::TransformBroadcaster broadcaster_;
  ros::Publisher joints_;
  ros::Publisher markers_;
  ros::Publisher environment_;
  SceneFrames frames_;
};

}  // namespace lamarck_conversions

// Publishes a simulated robot for ROS tools, in the node handle's namespace: the parameter
// "robot_description" (the body's URDF), "joint_states" (sensor_msgs/JointState) for
// robot_state_publisher, the floating base on tf and "robot_markers" (the path and targets).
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

  const SceneFrames& frames() const { return frames_; }

 private:
  ros::NodeHandle nh_;
  tf2_ros::TransformBroadcaster broadcaster_;
  ros::Publisher joints_;
  ros::Publisher markers_;
  SceneFrames frames_;
};

}  // namespace lamarck_conversions

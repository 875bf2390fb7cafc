#include "lamarck_conversions/scene_publisher.hpp"

#include <utility>

namespace lamarck_conversions {

ScenePublisher::ScenePublisher(ros::NodeHandle& nh, SceneFrames frames)
    : markers_(nh.advertise<visualization_msgs::MarkerArray>("robot_markers", 10, true)), frames_(std::move(frames)) {}

void ScenePublisher::publish(const mjModel_* model, const mjData_* data, const std::vector<lamarck::Vec2>& path,
                             const std::vector<lamarck::Vec2>& targets, double target_tolerance, ros::Time stamp) {
  if (stamp.isZero()) {
    stamp = ros::Time::now();
  }
  publish(sceneMessages(model, data, path, targets, target_tolerance, stamp, frames_));
}

void ScenePublisher::publish(const SceneMessages& scene) {
  broadcaster_.sendTransform(scene.frames);
  markers_.publish(scene.markers);
}

}  // namespace lamarck_conversions

#include "lamarck_conversions/scene_publisher.hpp"

#include <utility>

namespace lamarck_conversions {

namespace {
// Frames of a whole second at the highest frame rate, so that no subscriber misses one.
constexpr std::uint32_t kQueue = 100;
}  // namespace

ScenePublisher::ScenePublisher(ros::NodeHandle& nh, SceneFrames frames)
    : nh_(nh),
      joints_(nh.advertise<sensor_msgs::JointState>("joint_states", kQueue)),
      markers_(nh.advertise<visualization_msgs::MarkerArray>("robot_markers", kQueue)),
      frames_(std::move(frames)) {}

void ScenePublisher::describe(const std::string& urdf) { nh_.setParam("robot_description", urdf); }

void ScenePublisher::publish(const SceneMessages& scene) {
  broadcaster_.sendTransform(scene.base);
  joints_.publish(scene.joints);
  if (!scene.markers.markers.empty()) {
    markers_.publish(scene.markers);
  }
}

}  // namespace lamarck_conversions

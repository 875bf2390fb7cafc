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
      environment_(nh.advertise<visualization_msgs::MarkerArray>("environment_markers", 1, true)),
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

namespace lamarck_conversions {

void ScenePublisher::publishEnvironment(const visualization_msgs::MarkerArray& markers) {
  visualization_msgs::MarkerArray latched;
  visualization_msgs::Marker clear;
  clear.header.frame_id = frames_.fixed_frame;
  clear.ns = frames_.prefix + "environment";
  clear.action = visualization_msgs::Marker::DELETEALL;
  latched.markers.push_back(clear);
  latched.markers.insert(latched.markers.end(), markers.markers.begin(), markers.markers.end());
  environment_.publish(latched);
}

}  // namespace lamarck_conversions

#include "lamarck_conversions/scene_messages.hpp"

#include <mujoco/mujoco.h>

#include <utility>

namespace lamarck_conversions {

namespace {

constexpr double kPathWidth = 0.01;         // m
constexpr double kTargetThickness = 0.005;  // m
constexpr float kTargetAlpha = 0.8F;
constexpr double kTargetsPeriod = 1.0;  // s between two drawings of the targets

visualization_msgs::Marker marker(const ros::Time& stamp, const SceneFrames& frames, const std::string& ns, int id,
                                  int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frames.fixed_frame;
  m.header.stamp = stamp;
  m.ns = frames.prefix + ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  return m;
}

geometry_msgs::Point groundPoint(const lamarck::Vec2& p) {
  geometry_msgs::Point point;
  point.x = p.x;
  point.y = p.y;
  return point;
}

}  // namespace

std::string framePrefixOf(const std::string& ns) {
  std::string prefix = ns;
  while (!prefix.empty() && prefix.front() == '/') {
    prefix.erase(prefix.begin());
  }
  if (!prefix.empty() && prefix.back() != '/') {
    prefix += '/';
  }
  return prefix;
}

SceneStream::SceneStream(const mjModel_* model, std::vector<lamarck::Vec2> targets, double target_tolerance,
                         SceneFrames frames)
    : model_(model), targets_(std::move(targets)), target_tolerance_(target_tolerance), frames_(std::move(frames)) {
  for (int j = 0; j < model_->njnt; ++j) {
    if (model_->jnt_type[j] == mjJNT_HINGE) {
      hinge_joints_.push_back(j);
      const char* name = mj_id2name(model_, mjOBJ_JOINT, j);
      hinge_names_.emplace_back(name != nullptr ? name : "joint_" + std::to_string(j));
    }
  }
}

void SceneStream::restart() {
  last_point_.reset();
  segments_ = 0;
}

void SceneStream::addTargets(const ros::Time& stamp, visualization_msgs::MarkerArray& markers) const {
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    visualization_msgs::Marker target =
        marker(stamp, frames_, "targets", static_cast<int>(k), visualization_msgs::Marker::CYLINDER);
    target.pose.position = groundPoint(targets_[k]);
    target.scale.x = 2.0 * target_tolerance_;
    target.scale.y = 2.0 * target_tolerance_;
    target.scale.z = kTargetThickness;
    // Violet: apart from every module colour, so that a picture tells them apart.
    target.color.r = 0.6F;
    target.color.g = 0.4F;
    target.color.b = 1.0F;
    target.color.a = kTargetAlpha;
    markers.markers.push_back(target);
  }
}

SceneMessages SceneStream::next(const mjData_* data, const ros::Time& stamp) {
  const mjModel* m = model_;
  const mjData* d = data;
  SceneMessages scene;
  // Body 1 is the core's rigid body, whose frame is the free joint's.
  scene.base.header.stamp = stamp;
  scene.base.header.frame_id = frames_.fixed_frame;
  scene.base.child_frame_id = frames_.prefix + "core";
  scene.base.transform.translation.x = d->xpos[3];
  scene.base.transform.translation.y = d->xpos[4];
  scene.base.transform.translation.z = d->xpos[5];
  scene.base.transform.rotation.w = d->xquat[4];
  scene.base.transform.rotation.x = d->xquat[5];
  scene.base.transform.rotation.y = d->xquat[6];
  scene.base.transform.rotation.z = d->xquat[7];

  scene.joints.header.stamp = stamp;
  scene.joints.name = hinge_names_;
  for (int j : hinge_joints_) {
    scene.joints.position.push_back(d->qpos[m->jnt_qposadr[j]]);
  }

  auto& markers = scene.markers.markers;
  const lamarck::Vec2 point{d->qpos[0], d->qpos[1]};
  if (!last_point_) {
    // A new walk: clear the path (and whatever else) an earlier walk left.
    visualization_msgs::Marker clear = marker(stamp, frames_, "", 0, visualization_msgs::Marker::CUBE);
    clear.action = visualization_msgs::Marker::DELETEALL;
    markers.push_back(clear);
  } else {
    visualization_msgs::Marker segment =
        marker(stamp, frames_, "path", segments_++, visualization_msgs::Marker::LINE_STRIP);
    segment.scale.x = kPathWidth;
    segment.color.b = 1.0F;
    segment.color.a = 1.0F;
    segment.points = {groundPoint(*last_point_), groundPoint(point)};
    markers.push_back(segment);
  }
  if (!last_point_ || stamp < targets_drawn_ || (stamp - targets_drawn_).toSec() >= kTargetsPeriod) {
    addTargets(stamp, scene.markers);
    targets_drawn_ = stamp;
  }
  last_point_ = point;
  return scene;
}

}  // namespace lamarck_conversions

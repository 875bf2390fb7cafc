#include "lamarck_conversions/scene_messages.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "lamarck_core/environment.hpp"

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

constexpr double kSlopeThickness = 0.002;  // m

void groundColour(visualization_msgs::Marker& m) {
  // The MuJoCo ground's colour (mjcf_builder.cpp).
  m.color.r = 0.8F;
  m.color.g = 0.9F;
  m.color.b = 0.8F;
  m.color.a = 1.0F;
}

}  // namespace

visualization_msgs::MarkerArray environmentMarkers(const lamarck::EnvironmentConfig& environment, double ground_size,
                                                   const SceneFrames& frames, const ros::Time& stamp, int max_cells) {
  visualization_msgs::MarkerArray markers;
  switch (environment.kind) {
    case lamarck::EnvironmentKind::kFlat:
      break;
    case lamarck::EnvironmentKind::kSlope: {
      visualization_msgs::Marker plane = marker(stamp, frames, "environment", 0, visualization_msgs::Marker::CUBE);
      // The rotation taking z to the slope's normal: about the horizontal axis across the
      // direction, by the angle.
      const double half = environment.angle / 2.0;
      plane.pose.orientation.w = std::cos(half);
      plane.pose.orientation.x = std::sin(environment.direction) * std::sin(half);
      plane.pose.orientation.y = -std::cos(environment.direction) * std::sin(half);
      plane.pose.orientation.z = 0.0;
      // Its top face in the plane.
      const std::array<double, 3> n = lamarck::slopeNormal(environment);
      plane.pose.position.x = -n[0] * kSlopeThickness / 2.0;
      plane.pose.position.y = -n[1] * kSlopeThickness / 2.0;
      plane.pose.position.z = -n[2] * kSlopeThickness / 2.0;
      plane.scale.x = ground_size;
      plane.scale.y = ground_size;
      plane.scale.z = kSlopeThickness;
      groundColour(plane);
      markers.markers.push_back(plane);
      break;
    }
    case lamarck::EnvironmentKind::kRough: {
      const lamarck::HeightField field = lamarck::roughTerrain(environment);
      const int cells = field.samples - 1;
      const int stride = std::max(1, (cells + max_cells - 1) / std::max(1, max_cells));
      std::vector<int> lines;  // the samples kept along a side
      for (int k = 0; k < cells; k += stride) {
        lines.push_back(k);
      }
      lines.push_back(cells);
      visualization_msgs::Marker mesh =
          marker(stamp, frames, "environment", 0, visualization_msgs::Marker::TRIANGLE_LIST);
      mesh.scale.x = 1.0;
      mesh.scale.y = 1.0;
      mesh.scale.z = 1.0;
      groundColour(mesh);
      const double step = field.step();
      const auto point = [&](int row, int column) {
        geometry_msgs::Point p;
        p.x = -field.size / 2.0 + column * step;
        p.y = -field.size / 2.0 + row * step;
        p.z = field.at(row, column);
        return p;
      };
      // Shade by height, so that the bumps show without lighting.
      const auto colour = [&](int row, int column) {
        std_msgs::ColorRGBA c;
        const double t = 0.5 + 0.5 * field.at(row, column) / field.amplitude;
        c.r = static_cast<float>(0.45 + 0.4 * t);
        c.g = static_cast<float>(0.55 + 0.4 * t);
        c.b = static_cast<float>(0.45 + 0.4 * t);
        c.a = 1.0F;
        return c;
      };
      for (std::size_t j = 0; j + 1 < lines.size(); ++j) {
        for (std::size_t i = 0; i + 1 < lines.size(); ++i) {
          const int r0 = lines[j];
          const int r1 = lines[j + 1];
          const int c0 = lines[i];
          const int c1 = lines[i + 1];
          for (const auto& [r, c] : {std::pair<int, int>{r0, c0}, {r0, c1}, {r1, c1}, {r0, c0}, {r1, c1}, {r1, c0}}) {
            mesh.points.push_back(point(r, c));
            mesh.colors.push_back(colour(r, c));
          }
        }
      }
      markers.markers.push_back(mesh);
      break;
    }
  }
  return markers;
}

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

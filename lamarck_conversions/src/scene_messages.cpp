#include "lamarck_conversions/scene_messages.hpp"

#include <mujoco/mujoco.h>

#include <cstring>

namespace lamarck_conversions {

namespace {

constexpr const char* kModuleSitePrefix = "module_";
constexpr double kPathWidth = 0.01;         // m
constexpr double kTargetThickness = 0.005;  // m
constexpr float kTargetAlpha = 0.8F;

geometry_msgs::Quaternion quaternionOf(const mjtNum* xmat) {
  mjtNum q[4];
  mju_mat2Quat(q, xmat);
  geometry_msgs::Quaternion out;
  out.w = q[0];
  out.x = q[1];
  out.y = q[2];
  out.z = q[3];
  return out;
}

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

SceneMessages sceneMessages(const mjModel* m, const mjData* d, const std::vector<lamarck::Vec2>& path,
                            const std::vector<lamarck::Vec2>& targets, double target_tolerance, const ros::Time& stamp,
                            const SceneFrames& frames) {
  SceneMessages scene;
  const std::size_t prefix_length = std::strlen(kModuleSitePrefix);
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (name == nullptr || std::strncmp(name, kModuleSitePrefix, prefix_length) != 0) {
      continue;
    }
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = frames.fixed_frame;
    t.child_frame_id = frames.prefix + name;
    t.transform.translation.x = d->site_xpos[3 * s];
    t.transform.translation.y = d->site_xpos[3 * s + 1];
    t.transform.translation.z = d->site_xpos[3 * s + 2];
    t.transform.rotation = quaternionOf(d->site_xmat + 9 * s);
    scene.frames.push_back(t);
  }

  auto& markers = scene.markers.markers;
  // Each array is the whole scene: first clear what an earlier (perhaps larger) robot left.
  visualization_msgs::Marker clear = marker(stamp, frames, "", 0, visualization_msgs::Marker::CUBE);
  clear.action = visualization_msgs::Marker::DELETEALL;
  markers.push_back(clear);
  int id = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 || m->geom_type[g] != mjGEOM_BOX) {
      continue;
    }
    visualization_msgs::Marker box = marker(stamp, frames, "modules", id++, visualization_msgs::Marker::CUBE);
    box.pose.position.x = d->geom_xpos[3 * g];
    box.pose.position.y = d->geom_xpos[3 * g + 1];
    box.pose.position.z = d->geom_xpos[3 * g + 2];
    box.pose.orientation = quaternionOf(d->geom_xmat + 9 * g);
    box.scale.x = 2.0 * m->geom_size[3 * g];
    box.scale.y = 2.0 * m->geom_size[3 * g + 1];
    box.scale.z = 2.0 * m->geom_size[3 * g + 2];
    // The model's colours tell the module types apart.
    box.color.r = m->geom_rgba[4 * g];
    box.color.g = m->geom_rgba[4 * g + 1];
    box.color.b = m->geom_rgba[4 * g + 2];
    box.color.a = 1.0F;
    markers.push_back(box);
  }
  visualization_msgs::Marker line = marker(stamp, frames, "path", 0, visualization_msgs::Marker::LINE_STRIP);
  line.scale.x = kPathWidth;
  line.color.b = 1.0F;
  line.color.a = 1.0F;
  for (const auto& p : path) {
    geometry_msgs::Point point;
    point.x = p.x;
    point.y = p.y;
    line.points.push_back(point);
  }
  if (line.points.size() >= 2) {
    markers.push_back(line);
  }
  for (std::size_t k = 0; k < targets.size(); ++k) {
    visualization_msgs::Marker target =
        marker(stamp, frames, "targets", static_cast<int>(k), visualization_msgs::Marker::CYLINDER);
    target.pose.position.x = targets[k].x;
    target.pose.position.y = targets[k].y;
    target.scale.x = 2.0 * target_tolerance;
    target.scale.y = 2.0 * target_tolerance;
    target.scale.z = kTargetThickness;
    // Violet: apart from every module colour, so that a picture tells them apart.
    target.color.r = 0.6F;
    target.color.g = 0.4F;
    target.color.b = 1.0F;
    target.color.a = kTargetAlpha;
    markers.push_back(target);
  }
  return scene;
}

}  // namespace lamarck_conversions

#include "lamarck_sim/scene_publisher.hpp"

#include <geometry_msgs/TransformStamped.h>
#include <mujoco/mujoco.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstring>

namespace lamarck_sim {

namespace {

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

}  // namespace

ScenePublisher::ScenePublisher(ros::NodeHandle& nh, std::string frame, std::string prefix)
    : markers_(nh.advertise<visualization_msgs::MarkerArray>("robot_markers", 10, true)),
      frame_(std::move(frame)),
      prefix_(std::move(prefix)) {}

void ScenePublisher::publish(const mjModel* m, const mjData* d, const std::vector<lamarck::Vec2>& path,
                             const std::vector<lamarck::Vec2>& targets, double target_tolerance) {
  const ros::Time stamp = ros::Time::now();
  std::vector<geometry_msgs::TransformStamped> frames;
  for (int s = 0; s < m->nsite; ++s) {
    const char* name = mj_id2name(m, mjOBJ_SITE, s);
    if (name == nullptr || std::strncmp(name, "module_", 7) != 0) {
      continue;
    }
    geometry_msgs::TransformStamped t;
    t.header.stamp = stamp;
    t.header.frame_id = frame_;
    t.child_frame_id = prefix_ + name;
    t.transform.translation.x = d->site_xpos[3 * s];
    t.transform.translation.y = d->site_xpos[3 * s + 1];
    t.transform.translation.z = d->site_xpos[3 * s + 2];
    t.transform.rotation = quaternionOf(d->site_xmat + 9 * s);
    frames.push_back(t);
  }
  broadcaster_.sendTransform(frames);

  visualization_msgs::MarkerArray array;
  // Each array is the whole scene: clear what an earlier (perhaps larger) robot left first.
  visualization_msgs::Marker clear;
  clear.header.frame_id = frame_;
  clear.header.stamp = stamp;
  clear.action = visualization_msgs::Marker::DELETEALL;
  array.markers.push_back(clear);
  int id = 0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == 0 || m->geom_type[g] != mjGEOM_BOX) {
      continue;
    }
    visualization_msgs::Marker box;
    box.header.frame_id = frame_;
    box.header.stamp = stamp;
    box.ns = prefix_ + "modules";
    box.id = id++;
    box.type = visualization_msgs::Marker::CUBE;
    box.action = visualization_msgs::Marker::ADD;
    box.pose.position.x = d->geom_xpos[3 * g];
    box.pose.position.y = d->geom_xpos[3 * g + 1];
    box.pose.position.z = d->geom_xpos[3 * g + 2];
    box.pose.orientation = quaternionOf(d->geom_xmat + 9 * g);
    box.scale.x = 2.0 * m->geom_size[3 * g];
    box.scale.y = 2.0 * m->geom_size[3 * g + 1];
    box.scale.z = 2.0 * m->geom_size[3 * g + 2];
    box.color.r = m->geom_rgba[4 * g];
    box.color.g = m->geom_rgba[4 * g + 1];
    box.color.b = m->geom_rgba[4 * g + 2];
    box.color.a = 1.0F;
    array.markers.push_back(box);
  }
  visualization_msgs::Marker line;
  line.header.frame_id = frame_;
  line.header.stamp = stamp;
  line.ns = prefix_ + "path";
  line.id = 0;
  line.type = visualization_msgs::Marker::LINE_STRIP;
  line.action = visualization_msgs::Marker::ADD;
  line.pose.orientation.w = 1.0;
  line.scale.x = 0.01;
  line.color.b = 1.0F;
  line.color.a = 1.0F;
  for (const auto& p : path) {
    geometry_msgs::Point point;
    point.x = p.x;
    point.y = p.y;
    line.points.push_back(point);
  }
  if (line.points.size() >= 2) {
    array.markers.push_back(line);
  }
  for (std::size_t k = 0; k < targets.size(); ++k) {
    visualization_msgs::Marker target;
    target.header.frame_id = frame_;
    target.header.stamp = stamp;
    target.ns = prefix_ + "targets";
    target.id = static_cast<int>(k);
    target.type = visualization_msgs::Marker::CYLINDER;
    target.action = visualization_msgs::Marker::ADD;
    target.pose.position.x = targets[k].x;
    target.pose.position.y = targets[k].y;
    target.pose.orientation.w = 1.0;
    target.scale.x = 2.0 * target_tolerance;
    target.scale.y = 2.0 * target_tolerance;
    target.scale.z = 0.005;
    target.color.r = 1.0F;
    target.color.g = 0.85F;
    target.color.a = 0.8F;
    array.markers.push_back(target);
  }
  markers_.publish(array);
}

}  // namespace lamarck_sim

#include "lamarck_core/urdf_builder.hpp"

#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "lamarck_core/mjcf_builder.hpp"

namespace lamarck {

namespace {

using Vec3 = std::array<double, 3>;

std::string numbers(const Vec3& v) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << v[0] << ' ' << v[1] << ' ' << v[2];
  return out.str();
}

std::string number(double v) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << v;
  return out.str();
}

/// Fixed-axis roll, pitch and yaw (R = Rz(yaw) Ry(pitch) Rx(roll), URDF's convention) of a unit
/// quaternion (w, x, y, z). At pitch +-90 degrees (frequent: module rotations are quarter turns)
/// roll and yaw turn about the same axis; the roll is then taken as 0.
Vec3 rpyOf(const mjtNum* quaternion) {
  mjtNum r[9];
  mju_quat2Mat(r, quaternion);
  const double sin_pitch = -r[6];
  if (std::abs(sin_pitch) > 1.0 - 1e-12) {
    return {0.0, std::copysign(M_PI / 2.0, sin_pitch), std::atan2(-r[1], r[4])};
  }
  return {std::atan2(r[7], r[8]), std::asin(sin_pitch), std::atan2(r[3], r[0])};
}

Vec3 subtract(const mjtNum* a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }

std::string origin(const Vec3& xyz, const Vec3& rpy) {
  return "<origin xyz=\"" + numbers(xyz) + "\" rpy=\"" + numbers(rpy) + "\"/>";
}

/// The material of a geom, by the module part its name ends in ("m<i>_core", "m<i>_brick",
/// "m<i>_frame", "m<i>_servo1", ...).
std::string materialOf(const char* geom_name) {
  const std::string name = geom_name == nullptr ? "" : geom_name;
  const auto ends_with = [&](const std::string& tail) {
    return name.size() >= tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends_with("_core")) {
    return "core";
  }
  if (ends_with("_brick")) {
    return "brick";
  }
  return "hinge";
}

class UrdfWriter {
 public:
  UrdfWriter(const mjModel* model, const RobotConfig& robot, std::string prefix)
      : m_(model), robot_(robot), prefix_(std::move(prefix)), anchor_(static_cast<std::size_t>(model->nbody)) {
    for (int b = 1; b < m_->nbody; ++b) {
      if (m_->body_jntnum[b] == 1 && m_->jnt_type[m_->body_jntadr[b]] == mjJNT_HINGE) {
        const mjtNum* p = m_->jnt_pos + 3 * m_->body_jntadr[b];
        anchor_[static_cast<std::size_t>(b)] = {p[0], p[1], p[2]};
      }
    }
  }

  std::string write() const {
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\"?>\n<robot name=\"lamarck_robot\">\n";
    writeMaterials(xml);
    // The root link has no inertia (KDL, and so robot_state_publisher, ignores a root's and warns
    // about it): it is the core's frame, and the core's rigid body hangs from it on a fixed joint.
    xml << "  <link name=\"" << prefix_ << bodyName(1) << "\"/>\n";
    xml << "  <joint name=\"" << linkName(1) << "\" type=\"fixed\"><parent link=\"" << prefix_ << bodyName(1)
        << "\"/><child link=\"" << prefix_ << linkName(1) << "\"/>" << origin({0, 0, 0}, {0, 0, 0}) << "</joint>\n";
    for (int b = 1; b < m_->nbody; ++b) {
      writeLink(xml, b);
      if (b > 1) {
        writeJoint(xml, b);
      }
    }
    for (int s = 0; s < m_->nsite; ++s) {
      writeModuleFrame(xml, s);
    }
    xml << "</robot>\n";
    return xml.str();
  }

 private:
  std::string bodyName(int b) const {
    const char* name = mj_id2name(m_, mjOBJ_BODY, b);
    return name != nullptr ? name : "body_" + std::to_string(b);
  }

  /// The link that carries body b's mass and geoms: the root body's is "<root>_body", below the
  /// massless root link of the body's own name.
  std::string linkName(int b) const { return b == 1 ? bodyName(b) + "_body" : bodyName(b); }

  void writeMaterials(std::ostringstream& xml) const {
    std::map<std::string, int> first_geom;
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] != 0) {
        first_geom.emplace(materialOf(mj_id2name(m_, mjOBJ_GEOM, g)), g);
      }
    }
    for (const auto& [name, g] : first_geom) {
      const float* c = m_->geom_rgba + 4 * g;
      xml << "  <material name=\"" << name << "\"><color rgba=\"" << c[0] << ' ' << c[1] << ' ' << c[2] << ' ' << c[3]
          << "\"/></material>\n";
    }
  }

  void writeLink(std::ostringstream& xml, int b) const {
    const Vec3& anchor = anchor_[static_cast<std::size_t>(b)];
    xml << "  <link name=\"" << prefix_ << linkName(b) << "\">\n";
    const mjtNum* inertia = m_->body_inertia + 3 * b;
    xml << "    <inertial>" << origin(subtract(m_->body_ipos + 3 * b, anchor), rpyOf(m_->body_iquat + 4 * b))
        << "<mass value=\"" << number(m_->body_mass[b]) << "\"/><inertia ixx=\"" << number(inertia[0])
        << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << number(inertia[1]) << "\" iyz=\"0\" izz=\"" << number(inertia[2])
        << "\"/></inertial>\n";
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] != b || m_->geom_type[g] != mjGEOM_BOX) {
        continue;
      }
      const mjtNum* half = m_->geom_size + 3 * g;
      const std::string placed = origin(subtract(m_->geom_pos + 3 * g, anchor), rpyOf(m_->geom_quat + 4 * g)) +
                                 "<geometry><box size=\"" + numbers({2 * half[0], 2 * half[1], 2 * half[2]}) +
                                 "\"/></geometry>";
      const char* name = mj_id2name(m_, mjOBJ_GEOM, g);
      xml << "    <visual name=\"" << (name != nullptr ? name : "") << "\">" << placed << "<material name=\""
          << materialOf(name) << "\"/></visual>\n";
      xml << "    <collision name=\"" << (name != nullptr ? name : "") << "\">" << placed << "</collision>\n";
    }
    xml << "  </link>\n";
  }

  /// The joint of body b to its parent: its origin is the child link's frame (on the axis).
  void writeJoint(std::ostringstream& xml, int b) const {
    const int parent = m_->body_parentid[b];
    const Vec3& anchor = anchor_[static_cast<std::size_t>(b)];
    mjtNum turned[3];
    mju_rotVecQuat(turned, anchor.data(), m_->body_quat + 4 * b);
    const mjtNum* pos = m_->body_pos + 3 * b;
    const Vec3& parent_anchor = anchor_[static_cast<std::size_t>(parent)];
    const Vec3 xyz{pos[0] + turned[0] - parent_anchor[0], pos[1] + turned[1] - parent_anchor[1],
                   pos[2] + turned[2] - parent_anchor[2]};
    const bool hinged = m_->body_jntnum[b] == 1 && m_->jnt_type[m_->body_jntadr[b]] == mjJNT_HINGE;
    const int j = m_->body_jntadr[b];
    const char* joint_name = hinged ? mj_id2name(m_, mjOBJ_JOINT, j) : nullptr;
    const std::string name = joint_name != nullptr ? joint_name : bodyName(b) + "_joint";
    xml << "  <joint name=\"" << name << "\" type=\"" << (hinged ? "revolute" : "fixed") << "\">"
        << "<parent link=\"" << prefix_ << linkName(parent) << "\"/><child link=\"" << prefix_ << linkName(b) << "\"/>"
        << origin(xyz, rpyOf(m_->body_quat + 4 * b));
    if (hinged) {
      xml << "<axis xyz=\"" << numbers({m_->jnt_axis[3 * j], m_->jnt_axis[3 * j + 1], m_->jnt_axis[3 * j + 2]})
          << "\"/><limit lower=\"" << number(m_->jnt_range[2 * j]) << "\" upper=\"" << number(m_->jnt_range[2 * j + 1])
          << "\" effort=\"" << number(robot_.hinge_effort) << "\" velocity=\"" << number(robot_.hinge_velocity)
          << "\"/>";
    }
    xml << "</joint>\n";
  }

  /// A module's frame: a massless link on a fixed joint where the simulation's site is.
  void writeModuleFrame(std::ostringstream& xml, int s) const {
    const char* site = mj_id2name(m_, mjOBJ_SITE, s);
    if (site == nullptr) {
      return;
    }
    const int b = m_->site_bodyid[s];
    xml << "  <link name=\"" << prefix_ << site << "\"/>\n";
    xml << "  <joint name=\"" << site << "_frame\" type=\"fixed\"><parent link=\"" << prefix_ << linkName(b)
        << "\"/><child link=\"" << prefix_ << site << "\"/>"
        << origin(subtract(m_->site_pos + 3 * s, anchor_[static_cast<std::size_t>(b)]), rpyOf(m_->site_quat + 4 * s))
        << "</joint>\n";
  }

  const mjModel* m_;
  const RobotConfig& robot_;
  std::string prefix_;
  std::vector<Vec3> anchor_;  // each body's link frame in its MuJoCo body frame (its joint's position)
};

}  // namespace

std::string buildUrdf(const mjModel_* model, const RobotConfig& robot, const std::string& link_prefix) {
  return UrdfWriter(model, robot, link_prefix).write();
}

std::string buildUrdf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics,
                      const std::string& link_prefix) {
  const ModelPtr model = compileMjcf(buildMjcf(body, robot, physics));
  return buildUrdf(model.get(), robot, link_prefix);
}

}  // namespace lamarck

#include "lamarck_core/mjcf_builder.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "lamarck_core/environment.hpp"

namespace lamarck {

namespace {

/// m: how deep a rough ground's height field reaches below its lowest point.
constexpr double kHeightFieldBase = 0.1;

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

Vec3 turn(const IntRotation& r, const Vec3& v) {
  return {r[0][0] * v.x + r[0][1] * v.y + r[0][2] * v.z, r[1][0] * v.x + r[1][1] * v.y + r[1][2] * v.z,
          r[2][0] * v.x + r[2][1] * v.y + r[2][2] * v.z};
}

/// A pose inside one MuJoCo body.
struct Pose {
  Vec3 position;
  IntRotation rotation = rotationZ(0);
};

std::string numbers(std::initializer_list<double> values) {
  std::ostringstream out;
  out << std::setprecision(12);
  bool first = true;
  for (double v : values) {
    out << (first ? "" : " ") << v;
    first = false;
  }
  return out.str();
}

std::string poseAttributes(const Pose& p) {
  const IntRotation& r = p.rotation;
  return "pos=\"" + numbers({p.position.x, p.position.y, p.position.z}) + "\" xyaxes=\"" +
         numbers({static_cast<double>(r[0][0]), static_cast<double>(r[1][0]), static_cast<double>(r[2][0]),
                  static_cast<double>(r[0][1]), static_cast<double>(r[1][1]), static_cast<double>(r[2][1])}) +
         "\"";
}

/// A box geom of the given mass, or, for a negative `mass`, of density `-mass` (kg/m^3).
std::string boxGeom(const std::string& name, const Pose& pose, const std::array<double, 3>& size, double mass,
                    const char* rgba) {
  const std::string weight = mass >= 0.0 ? "\" mass=\"" + numbers({mass}) : "\" density=\"" + numbers({-mass});
  return "<geom name=\"" + name + "\" type=\"box\" " + poseAttributes(pose) + " size=\"" +
         numbers({size[0] / 2.0, size[1] / 2.0, size[2] / 2.0}) + weight + "\" rgba=\"" + rgba + "\"/>\n";
}

/// One box of a rigid body: its centre and orientation in the body's frame, full size, mass.
struct Box {
  Vec3 centre;
  IntRotation rotation;
  std::array<double, 3> size;
  double mass;
};

/// The unit quaternion (x, y, z, w) of a rotation by multiples of 90 degrees (Shepperd's method:
/// the largest component first, the others from it, so that their relative signs are right).
std::array<double, 4> quaternionOf(const IntRotation& r) {
  const double trace = r[0][0] + r[1][1] + r[2][2];
  std::array<double, 4> q{};  // x, y, z, w
  if (trace >= r[0][0] && trace >= r[1][1] && trace >= r[2][2]) {
    const double w = 0.5 * std::sqrt(1.0 + trace);
    q = {(r[2][1] - r[1][2]) / (4 * w), (r[0][2] - r[2][0]) / (4 * w), (r[1][0] - r[0][1]) / (4 * w), w};
  } else if (r[0][0] >= r[1][1] && r[0][0] >= r[2][2]) {
    const double x = 0.5 * std::sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]);
    q = {x, (r[0][1] + r[1][0]) / (4 * x), (r[0][2] + r[2][0]) / (4 * x), (r[2][1] - r[1][2]) / (4 * x)};
  } else if (r[1][1] >= r[2][2]) {
    const double y = 0.5 * std::sqrt(1.0 - r[0][0] + r[1][1] - r[2][2]);
    q = {(r[0][1] + r[1][0]) / (4 * y), y, (r[1][2] + r[2][1]) / (4 * y), (r[0][2] - r[2][0]) / (4 * y)};
  } else {
    const double z = 0.5 * std::sqrt(1.0 - r[0][0] - r[1][1] + r[2][2]);
    q = {(r[0][2] + r[2][0]) / (4 * z), (r[1][2] + r[2][1]) / (4 * z), z, (r[1][0] - r[0][1]) / (4 * z)};
  }
  return q;
}

}  // namespace

Inertia originalCodeInertia(const std::vector<InertiaBox>& boxes) {
  Inertia result;
  for (const InertiaBox& b : boxes) {
    result.mass += b.mass;
    for (int k = 0; k < 3; ++k) {
      result.com[static_cast<std::size_t>(k)] += b.mass * b.centre[static_cast<std::size_t>(k)];
    }
  }
  for (double& c : result.com) {
    c /= result.mass;
  }
  for (const InertiaBox& b : boxes) {
    const auto& s = b.size;
    const std::array<double, 3> local{b.mass * (s[1] * s[1] + s[2] * s[2]) / 12.0,
                                      b.mass * (s[0] * s[0] + s[2] * s[2]) / 12.0,
                                      b.mass * (s[0] * s[0] + s[1] * s[1]) / 12.0};
    // The original's rotation matrix: the formula for a quaternion (q0 = w, q1, q2, q3) given
    // the components in the order (x, y, z, w).
    const double q0 = b.quaternion[0];
    const double q1 = b.quaternion[1];
    const double q2 = b.quaternion[2];
    const double q3 = b.quaternion[3];
    const std::array<std::array<double, 3>, 3> r{{
        {2 * (q0 * q0 + q1 * q1) - 1, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)},
        {2 * (q1 * q2 + q0 * q3), 2 * (q0 * q0 + q2 * q2) - 1, 2 * (q2 * q3 - q0 * q1)},
        {2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), 2 * (q0 * q0 + q3 * q3) - 1},
    }};
    const double dx = b.centre[0] - result.com[0];
    const double dy = b.centre[1] - result.com[1];
    const double dz = b.centre[2] - result.com[2];
    // Only the diagonal of the parallel-axis term, as the original keeps it.
    const std::array<double, 3> shift{b.mass * (dy * dy + dz * dz), b.mass * (dx * dx + dz * dz),
                                      b.mass * (dx * dx + dy * dy)};
    for (std::size_t i = 0; i < 3; ++i) {
      for (std::size_t j = 0; j < 3; ++j) {
        double v = 0.0;
        for (std::size_t k = 0; k < 3; ++k) {
          v += r[i][k] * local[k] * r[j][k];
        }
        result.tensor[i][j] += v + (i == j ? shift[i] : 0.0);
      }
    }
  }
  return result;
}

namespace {

class Builder {
 public:
  Builder(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics,
          const EnvironmentConfig& environment)
      : body_(body), robot_(robot), physics_(physics), environment_(environment) {
    owner_.assign(body.size(), 0);
    attachment_.assign(body.size(), Pose{});
    place(0, 0, Pose{});
  }

  std::string build() const {
    std::ostringstream xml;
    // The <default> friction applies to the robot's geoms; the ground carries its own. MuJoCo
    // takes the larger of the two geoms' values in each component for a contact.
    xml << "<mujoco model=\"lamarck_robot\">\n"
        << "<compiler angle=\"radian\"/>\n"
        << "<option timestep=\"" << numbers({physics_.timestep}) << "\" integrator=\"" << enumName(physics_.integrator)
        << "\" gravity=\"0 0 " << numbers({physics_.gravity}) << "\"/>\n"
        << "<default><geom friction=\"" << numbers({physics_.friction[0], physics_.friction[1], physics_.friction[2]})
        << "\"/></default>\n";
    emitGround(xml);
    emitBody(xml, 0);
    xml << "</worldbody>\n<actuator>\n";
    for (int h : body_.hinges()) {
      const std::string joint = "hinge_" + std::to_string(h);
      xml << "<position name=\"" << joint << "_position\" joint=\"" << joint << "\" kp=\"" << numbers({physics_.kp})
          << "\" ctrllimited=\"true\" ctrlrange=\"" << numbers({-robot_.hinge_range, robot_.hinge_range}) << "\""
          << forceLimit() << "/>\n";
      xml << "<velocity name=\"" << joint << "_velocity\" joint=\"" << joint << "\" kv=\"" << numbers({physics_.kv})
          << "\" ctrllimited=\"true\" ctrlrange=\"" << numbers({-robot_.hinge_velocity, robot_.hinge_velocity}) << "\""
          << forceLimit() << "/>\n";
    }
    xml << "</actuator>\n</mujoco>\n";
    return xml.str();
  }

 private:
  /// The ground geom "ground" (and a rough ground's height field asset), then <worldbody> open.
  /// Flat ground is the plane of the paper, in the very text it always had.
  void emitGround(std::ostringstream& xml) const {
    const std::array<double, 3>& f = environment_.friction;
    const std::string friction = "friction=\"" + numbers({f[0], f[1], f[2]}) + "\" rgba=\"0.8 0.9 0.8 1\"/>\n";
    const std::string plane = "<geom name=\"ground\" type=\"plane\" size=\"" +
                              numbers({physics_.ground_size / 2.0, physics_.ground_size / 2.0, 0.1}) + "\" ";
    switch (environment_.kind) {
      case EnvironmentKind::kFlat:
        xml << "<worldbody>\n" << plane << friction;
        return;
      case EnvironmentKind::kSlope: {
        const std::array<double, 3> n = slopeNormal(environment_);
        xml << "<worldbody>\n" << plane << "zaxis=\"" << numbers({n[0], n[1], n[2]}) << "\" " << friction;
        return;
      }
      case EnvironmentKind::kRough: {
        // The elevations (in [0, 1], times 2 amplitude above the geom at -amplitude) are set after
        // compiling (compileMjcf with the environment); MuJoCo starts them at 0.
        const int samples = heightFieldSamples(environment_);
        const double a = environment_.amplitude;
        xml << "<asset>\n<hfield name=\"terrain\" nrow=\"" << samples << "\" ncol=\"" << samples << "\" size=\""
            << numbers({environment_.size / 2.0, environment_.size / 2.0, 2.0 * a, kHeightFieldBase})
            << "\"/>\n</asset>\n<worldbody>\n<geom name=\"ground\" type=\"hfield\" hfield=\"terrain\" pos=\""
            << numbers({0.0, 0.0, -a}) << "\" " << friction;
        return;
      }
    }
    throw std::logic_error("buildMjcf: an environment kind without a case");
  }

  /// The actuators' force limit attributes, or nothing when they are not limited.
  std::string forceLimit() const {
    if (!physics_.actuator_force_limited) {
      return " forcelimited=\"false\"";
    }
    return " forcelimited=\"true\" forcerange=\"" + numbers({-robot_.hinge_effort, robot_.hinge_effort}) + "\"";
  }

  /// Records module m as attached at `at` (in the frame of MuJoCo body `owner`), then its children.
  void place(int m, int owner, const Pose& at) {
    owner_[static_cast<std::size_t>(m)] = owner;
    attachment_[static_cast<std::size_t>(m)] = at;
    const Module& module = body_.module(m);
    for (int c : module.children) {
      const Module& child = body_.module(c);
      const IntRotation turned = multiply(multiply(at.rotation, rotationZ(slotQuarterTurns(module.type, child.slot))),
                                          rotationX(child.rotation));
      switch (module.type) {
        case ModuleType::kCore:
          place(c, owner, Pose{at.position + turn(turned, {robot_.core_slot_offset, 0, 0}), turned});
          break;
        case ModuleType::kBrick: {
          const Vec3 centre = brickCentre(at);
          place(c, owner, Pose{centre + turn(turned, {robot_.brick_slot_offset, 0, 0}), turned});
          break;
        }
        case ModuleType::kHinge: {
          // A hinge's child sits on the servo body, in the servo's own frame.
          const IntRotation roll = rotationX(child.rotation);
          const double offset = robot_.hinge_servo1_size[0] / 2.0 + robot_.hinge_servo2_size[0];
          place(c, m, Pose{turn(roll, {offset, 0, 0}), roll});
          break;
        }
      }
    }
  }

  Vec3 brickCentre(const Pose& at) const { return at.position + turn(at.rotation, {robot_.brick_size[0] / 2.0, 0, 0}); }

  /// Pose of a hinge's servo body in the frame of the body the hinge is attached to.
  Pose servoPose(const Pose& at) const {
    const Vec3 frame = at.position + turn(at.rotation, {robot_.hinge_frame_offset / 2.0, 0, 0});
    return Pose{frame + turn(at.rotation, {robot_.hinge_servo_offset, 0, 0}), at.rotation};
  }

  /// Emits MuJoCo body `owner` (0: the core; otherwise the servo of hinge module `owner`).
  void emitBody(std::ostringstream& xml, int owner) const {
    if (owner == 0) {
      xml << "<body name=\"core\" pos=\"0 0 0\">\n<freejoint name=\"root\"/>\n";
    } else {
      const Pose& at = attachment_[static_cast<std::size_t>(owner)];
      xml << "<body name=\"servo_" << owner << "\" " << poseAttributes(servoPose(at)) << ">\n";
      xml << "<joint name=\"hinge_" << owner << "\" type=\"hinge\" axis=\"0 1 0\" pos=\""
          << numbers({robot_.hinge_joint_offset - robot_.hinge_servo_offset, 0, 0}) << "\" limited=\"true\" range=\""
          << numbers({-robot_.hinge_range, robot_.hinge_range}) << "\" armature=\"" << numbers({physics_.armature})
          << "\"/>\n";
      xml << boxGeom("m" + std::to_string(owner) + "_servo1", Pose{}, robot_.hinge_servo1_size,
                     robot_.hinge_servo1_mass, "0.2 0.7 0.2 1");
      xml << boxGeom("m" + std::to_string(owner) + "_servo2",
                     Pose{{robot_.hinge_servo1_size[0] / 2.0 + robot_.hinge_servo2_size[0] / 2.0, 0, 0}},
                     robot_.hinge_servo2_size, robot_.hinge_servo2_mass, "0.2 0.7 0.2 1");
      xml << "<site name=\"module_" << owner << "\" pos=\"0 0 0\" size=\"0.005\"/>\n";
      if (robot_.inertia == BodyInertia::kOriginal) {
        xml << originalInertial(owner);
      }
    }
    // The original code's URDF import dropped the masses of the core's rigid body and gave its
    // geoms MuJoCo's default density instead (robot.root_body_mass "density").
    const bool by_density = owner == 0 && robot_.root_body_mass == RootBodyMass::kDensity;
    const auto mass = [&](double module_mass) { return by_density ? -robot_.root_body_density : module_mass; };
    for (std::size_t m = 0; m < body_.size(); ++m) {
      if (owner_[m] != owner || (static_cast<int>(m) == owner && owner != 0)) {
        continue;
      }
      const Pose& at = attachment_[m];
      const std::string name = "m" + std::to_string(m);
      switch (body_.module(static_cast<int>(m)).type) {
        case ModuleType::kCore:
          xml << boxGeom(name + "_core", at, robot_.core_size, mass(robot_.core_mass), "1 0.85 0.1 1");
          xml << "<site name=\"module_" << m << "\" " << poseAttributes(at) << " size=\"0.005\"/>\n";
          break;
        case ModuleType::kBrick: {
          const Pose centre{brickCentre(at), at.rotation};
          xml << boxGeom(name + "_brick", centre, robot_.brick_size, mass(robot_.brick_mass), "0.85 0.2 0.2 1");
          xml << "<site name=\"module_" << m << "\" " << poseAttributes(centre) << " size=\"0.005\"/>\n";
          break;
        }
        case ModuleType::kHinge: {
          const Pose frame{at.position + turn(at.rotation, {robot_.hinge_frame_size[0] / 2.0, 0, 0}), at.rotation};
          xml << boxGeom(name + "_frame", frame, robot_.hinge_frame_size, mass(robot_.hinge_frame_mass),
                         "0.2 0.7 0.2 1");
          emitBody(xml, static_cast<int>(m));
          break;
        }
      }
    }
    xml << "</body>\n";
  }

  /// The boxes of MuJoCo body `owner` (a hinge's servo and what rides on it).
  std::vector<Box> boxesOf(int owner) const {
    std::vector<Box> boxes{Box{Vec3{}, rotationZ(0), robot_.hinge_servo1_size, robot_.hinge_servo1_mass},
                           Box{Vec3{robot_.hinge_servo1_size[0] / 2.0 + robot_.hinge_servo2_size[0] / 2.0, 0, 0},
                               rotationZ(0), robot_.hinge_servo2_size, robot_.hinge_servo2_mass}};
    for (std::size_t m = 0; m < body_.size(); ++m) {
      if (owner_[m] != owner || static_cast<int>(m) == owner) {
        continue;
      }
      const Pose& at = attachment_[m];
      if (body_.module(static_cast<int>(m)).type == ModuleType::kBrick) {
        boxes.push_back(Box{brickCentre(at), at.rotation, robot_.brick_size, robot_.brick_mass});
      } else if (body_.module(static_cast<int>(m)).type == ModuleType::kHinge) {
        boxes.push_back(Box{at.position + turn(at.rotation, {robot_.hinge_frame_size[0] / 2.0, 0, 0}), at.rotation,
                            robot_.hinge_frame_size, robot_.hinge_frame_mass});
      }
    }
    return boxes;
  }

  /// The <inertial> the original code's URDF gives body `owner` (robot.inertia "original").
  std::string originalInertial(int owner) const {
    std::vector<InertiaBox> boxes;
    for (const Box& b : boxesOf(owner)) {
      boxes.push_back(InertiaBox{{b.centre.x, b.centre.y, b.centre.z}, quaternionOf(b.rotation), b.size, b.mass});
    }
    const Inertia in = originalCodeInertia(boxes);
    const auto& t = in.tensor;
    return "<inertial pos=\"" + numbers({in.com[0], in.com[1], in.com[2]}) + "\" mass=\"" + numbers({in.mass}) +
           "\" fullinertia=\"" + numbers({t[0][0], t[1][1], t[2][2], t[0][1], t[0][2], t[1][2]}) + "\"/>\n";
  }

  const Body& body_;
  const RobotConfig& robot_;
  const PhysicsConfig& physics_;
  const EnvironmentConfig& environment_;
  std::vector<int> owner_;        // MuJoCo body (0 core, else hinge module index) of each module
  std::vector<Pose> attachment_;  // where each module attaches, in its owner's frame
};

}  // namespace

std::string buildMjcf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics) {
  return buildMjcf(body, robot, physics, EnvironmentConfig{});
}

std::string buildMjcf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics,
                      const EnvironmentConfig& environment) {
  return Builder(body, robot, physics, environment).build();
}

void ModelDeleter::operator()(mjModel_* model) const { mj_deleteModel(model); }

ModelPtr compileMjcf(const std::string& xml) {
  // mjVFS holds fixed arrays of a few megabytes: keep it off the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  }
  const int index = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[index], xml.data(), xml.size());
  std::array<char, 1000> error{};
  mjModel* model = mj_loadXML(name, vfs.get(), error.data(), static_cast<int>(error.size()));
  mj_deleteVFS(vfs.get());
  if (model == nullptr) {
    throw std::runtime_error(std::string("MuJoCo could not compile the robot: ") + error.data());
  }
  return ModelPtr(model);
}

ModelPtr compileMjcf(const std::string& xml, const EnvironmentConfig& environment) {
  ModelPtr model = compileMjcf(xml);
  if (environment.kind != EnvironmentKind::kRough) {
    return model;
  }
  const int id = mj_name2id(model.get(), mjOBJ_HFIELD, "terrain");
  const HeightField field = roughTerrain(environment);
  if (id < 0 || model->hfield_nrow[id] != field.samples || model->hfield_ncol[id] != field.samples) {
    throw std::runtime_error("compileMjcf: the model has no height field 'terrain' of " +
                             std::to_string(field.samples) + " x " + std::to_string(field.samples) +
                             " samples: it was not built for this environment");
  }
  float* data = model->hfield_data + model->hfield_adr[id];
  const double span = 2.0 * environment.amplitude;
  for (std::size_t k = 0; k < field.heights.size(); ++k) {
    data[k] = static_cast<float>((field.heights[k] + environment.amplitude) / span);
  }
  return model;
}

}  // namespace lamarck

// MJCF (MuJoCo XML) of a body built from RoboGen "v1" modules, and loading it from memory.
//
// The robot is one free-floating tree: the core (with every brick attached to it without a
// hinge in between, and the frames of the hinges attached to those) is one rigid body, whose
// mass follows robot.root_body_mass; each hinge's servo starts a new rigid body, joined to its
// parent by a hinge joint about the servo's local y axis. Each hinge has a position actuator
// (kp) and a velocity actuator with target 0 (kv), force-limited only with
// physics.actuator_force_limited, in hinge order: actuator 2i is the position actuator of hinge
// i, 2i+1 its velocity actuator. Robot geoms carry physics.friction, the ground
// environment.friction. With robot.inertia "original" the bodies behind a hinge get the
// inertia the original code's URDF gave them (originalCodeInertia); the core's body takes its
// inertia from its geoms either way (the original's URDF import dropped it). Every module has a
// site named
// "module_<index>" that marks its frame, which replay publishes as a tf frame.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"

struct mjModel_;

namespace lamarck {

/// One box of a rigid body for originalCodeInertia: centre (m) and orientation (unit quaternion
/// x, y, z, w) in the body's frame, full size (m), mass (kg).
struct InertiaBox {
  std::array<double, 3> centre{};
  std::array<double, 4> quaternion{0, 0, 0, 1};
  std::array<double, 3> size{};
  double mass = 0.0;
};

struct Inertia {
  double mass = 0.0;
  std::array<double, 3> com{};
  std::array<std::array<double, 3>, 3> tensor{};  ///< about the centre of mass, in the body's frame
};

/// The mass, centre of mass and inertia tensor the original code's URDF gave a rigid body made
/// of boxes (robot.inertia "original"): each box's own inertia turned by the rotation matrix of a
/// quaternion formula for (w, x, y, z) fed (x, y, z, w), plus only the diagonal of the
/// parallel-axis term.
Inertia originalCodeInertia(const std::vector<InertiaBox>& boxes);

/// MJCF text of a body on the ground plane (the default environment: flat).
std::string buildMjcf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics);
/// MJCF text of a body in an environment: the ground geom "ground" is a plane (flat; a slope's
/// tilted by its zaxis) or a height field "terrain" (rough), whose elevations compileMjcf with the
/// environment fills in.
std::string buildMjcf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics,
                      const EnvironmentConfig& environment);

struct ModelDeleter {
  void operator()(mjModel_* model) const;
};
using ModelPtr = std::unique_ptr<mjModel_, ModelDeleter>;

/// Compiles MJCF text through MuJoCo's virtual file system (no temporary files).
/// Throws std::runtime_error with MuJoCo's message when the model does not compile.
ModelPtr compileMjcf(const std::string& xml);
/// Compiles MJCF text built for `environment` and sets a rough ground's elevations from its
/// height field (roughTerrain): MuJoCo 2.2.2 leaves a height field without a file at 0, and
/// simulates and draws whatever m->hfield_data then holds.
ModelPtr compileMjcf(const std::string& xml, const EnvironmentConfig& environment);

}  // namespace lamarck

// MJCF (MuJoCo XML) of a body built from RoboGen "v1" modules, and loading it from memory.
//
// The robot is one free-floating tree: the core (with every brick attached to it without a
// hinge in between, and the frames of the hinges attached to those) is one rigid body, whose
// mass follows robot.root_body_mass; each hinge's servo starts a new rigid body, joined to its
// parent by a hinge joint about the servo's local y axis. Each hinge has a position actuator
// (kp) and a velocity actuator with target 0 (kv), force-limited only with
// physics.actuator_force_limited, in hinge order: actuator 2i is the position actuator of hinge
// i, 2i+1 its velocity actuator. Robot geoms carry physics.friction, the ground
// physics.ground_friction. Every module has a site named
// "module_<index>" that marks its frame, which replay publishes as a tf frame.
#pragma once

#include <memory>
#include <string>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"

struct mjModel_;

namespace lamarck {

/// MJCF text of a body on the ground plane.
std::string buildMjcf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics);

struct ModelDeleter {
  void operator()(mjModel_* model) const;
};
using ModelPtr = std::unique_ptr<mjModel_, ModelDeleter>;

/// Compiles MJCF text through MuJoCo's virtual file system (no temporary files).
/// Throws std::runtime_error with MuJoCo's message when the model does not compile.
ModelPtr compileMjcf(const std::string& xml);

}  // namespace lamarck

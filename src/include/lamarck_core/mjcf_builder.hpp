// MJCF (MuJoCo XML) of a body built from RoboGen "v1" modules, and loading it from memory.
//
// The robot is one free-floating tree: the core (and every brick attached to it without a
// hinge in between) is one rigid body; each hinge starts a new rigid body, its servo, joined to
// its parent by a hinge joint about the servo's local y axis. Each hinge has a position
// actuator (kp) and a velocity actuator with target 0 (kv), in hinge order: actuator 2i is
// the position actuator of hinge i, 2i+1 its velocity actuator. Every module has a site named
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

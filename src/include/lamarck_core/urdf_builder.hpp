// URDF of a body, read from the very model the simulator compiles of it (buildMjcf), so that
// ROS tools (robot_state_publisher, rviz's RobotModel, check_urdf) see the simulated robot.
//
// The root link "core" is massless (KDL, which robot_state_publisher uses, takes no inertia on
// the root): the core's rigid body is the link "core_body" on a fixed joint "core_body" at the
// same frame. Every other MuJoCo body becomes a link "servo_<i>" for the servo of hinge module
// i, joined to its parent by the revolute joint "hinge_<i>" with the simulated axis, range,
// effort (robot.hinge_effort) and velocity (robot.hinge_velocity) limits.
// A servo link's frame sits on its joint's axis (URDF joints turn about the child link's
// origin), so it lies hinge_joint_offset - hinge_servo_offset from MuJoCo's body frame along x.
// Each link carries the compiled mass, centre of mass and principal inertia of its body, and one
// visual and one collision box per geom, coloured as simulated (materials "core", "brick" and
// "hinge"). Every "module_<i>" site becomes a massless link "module_<i>" on a fixed joint, so
// the module frames of the simulation come out of robot_state_publisher. The floating base
// (MuJoCo's free joint) is no URDF joint: whoever plays a motion publishes it as the transform
// of the root link "core".
#pragma once

#include <string>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"

struct mjModel_;

namespace lamarck {

/// URDF text of a compiled body model (as buildMjcf lays it out). `link_prefix` goes before
/// every link's name (e.g. "replay/", so that several robots share one tf tree); joint names
/// carry no prefix, as the JointState messages of each robot's own namespace name them.
std::string buildUrdf(const mjModel_* model, const RobotConfig& robot, const std::string& link_prefix = "");

/// The same for a body, compiled with the given robot and physics settings first. Throws
/// std::runtime_error when MuJoCo rejects the body.
std::string buildUrdf(const Body& body, const RobotConfig& robot, const PhysicsConfig& physics,
                      const std::string& link_prefix = "");

}  // namespace lamarck

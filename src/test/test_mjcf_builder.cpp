// Tests of the MJCF builder (mjcf_builder.hpp) on the compiled model: the tree of rigid bodies,
// joints and actuators per hinge, the options and masses the configuration names, and MuJoCo's
// refusal of bad text.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

#include "lamarck_core/mjcf_builder.hpp"

using lamarck::Body;
using lamarck::Config;
using lamarck::ModuleSpec;

namespace {

constexpr int kCore = static_cast<int>(lamarck::ModuleType::kCore);
constexpr int kBrick = static_cast<int>(lamarck::ModuleType::kBrick);
constexpr int kHinge = static_cast<int>(lamarck::ModuleType::kHinge);

/// A core with a brick at its front and a hinge at its left that carries a brick.
Body brickAndHinge() {
  return Body::fromSpecs({ModuleSpec{kCore, 0, -1, 0}, ModuleSpec{kBrick, 0, 0, 0}, ModuleSpec{kHinge, 0, 0, 1},
                          ModuleSpec{kBrick, 0, 2, 0}},
                         10);
}

lamarck::ModelPtr compile(const Body& body, const Config& config) {
  return lamarck::compileMjcf(lamarck::buildMjcf(body, config.robot, config.physics));
}

/// The summed volume (m^3) of the box geoms of rigid body `body`.
double boxVolume(const mjModel* m, int body) {
  double volume = 0.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] == body && m->geom_type[g] == mjGEOM_BOX) {
      volume += 8.0 * m->geom_size[3 * g] * m->geom_size[3 * g + 1] * m->geom_size[3 * g + 2];
    }
  }
  return volume;
}

}  // namespace

TEST(MjcfBuilder, OneFreeBodyAJointAndTwoActuatorsPerHingeAndASitePerModule) {
  const Config config;
  const Body body = brickAndHinge();
  const lamarck::ModelPtr model = compile(body, config);
  const mjModel* m = model.get();
  ASSERT_EQ(body.hinges().size(), 1U);
  EXPECT_EQ(m->nbody, 3);  // the world, the core's rigid body, the body behind the hinge
  EXPECT_EQ(m->njnt, 2);   // the core's free joint and the hinge
  EXPECT_EQ(m->jnt_type[0], mjJNT_FREE);
  EXPECT_EQ(m->jnt_type[1], mjJNT_HINGE);
  EXPECT_TRUE(m->jnt_limited[1]);
  EXPECT_DOUBLE_EQ(m->jnt_range[2], -config.robot.hinge_range);
  EXPECT_DOUBLE_EQ(m->jnt_range[3], config.robot.hinge_range);
  ASSERT_EQ(m->nu, 2);
  EXPECT_DOUBLE_EQ(m->actuator_gainprm[0], config.physics.kp);        // position actuator
  EXPECT_DOUBLE_EQ(m->actuator_gainprm[mjNGAIN], config.physics.kv);  // velocity actuator
  EXPECT_FALSE(m->actuator_forcelimited[0]);
  for (std::size_t i = 0; i < body.size(); ++i) {
    EXPECT_GE(mj_name2id(m, mjOBJ_SITE, ("module_" + std::to_string(i)).c_str()), 0) << i;
  }
  EXPECT_LT(mj_name2id(m, mjOBJ_SITE, ("module_" + std::to_string(body.size())).c_str()), 0);
}

TEST(MjcfBuilder, TheOptionsAreThoseOfThePhysicsSection) {
  Config config;
  config.physics.timestep = 0.002;
  config.physics.gravity = -3.5;
  config.physics.actuator_force_limited = true;
  const std::pair<lamarck::Integrator, int> integrators[] = {{lamarck::Integrator::kEuler, mjINT_EULER},
                                                             {lamarck::Integrator::kRk4, mjINT_RK4},
                                                             {lamarck::Integrator::kImplicit, mjINT_IMPLICIT}};
  for (const auto& [integrator, mujoco] : integrators) {
    config.physics.integrator = integrator;
    const lamarck::ModelPtr model = compile(brickAndHinge(), config);
    EXPECT_EQ(model->opt.integrator, mujoco) << lamarck::enumName(integrator);
    EXPECT_DOUBLE_EQ(model->opt.timestep, 0.002);
    EXPECT_DOUBLE_EQ(model->opt.gravity[2], -3.5);
    EXPECT_TRUE(model->actuator_forcelimited[0]);
    EXPECT_DOUBLE_EQ(model->actuator_forcerange[1], config.robot.hinge_effort);
  }
}

TEST(MjcfBuilder, TheCoresRigidBodyWeighsByTheRootBodyMassKey) {
  Config config;
  const Body body = brickAndHinge();
  const lamarck::RobotConfig& r = config.robot;
  config.robot.root_body_mass = lamarck::RootBodyMass::kModules;
  const lamarck::ModelPtr by_modules = compile(body, config);
  // The core, the brick at its front and the hinge's frame are one rigid body.
  EXPECT_NEAR(by_modules->body_mass[1], r.core_mass + r.brick_mass + r.hinge_frame_mass, 1e-12);
  const double total = r.core_mass + 2 * r.brick_mass + r.hinge_frame_mass + r.hinge_servo1_mass + r.hinge_servo2_mass;
  EXPECT_NEAR(mj_getTotalmass(by_modules.get()), total, 1e-12);

  config.robot.root_body_mass = lamarck::RootBodyMass::kDensity;
  const lamarck::ModelPtr by_density = compile(body, config);
  EXPECT_NEAR(by_density->body_mass[1], r.root_body_density * boxVolume(by_density.get(), 1), 1e-9);
  EXPECT_GT(by_density->body_mass[1], by_modules->body_mass[1]);  // the boxes are heavier as water
  // The body behind the hinge keeps its modules' masses either way.
  EXPECT_NEAR(by_density->body_mass[2], by_modules->body_mass[2], 1e-12);
}

TEST(MjcfBuilder, MujocosRefusalOfBadTextIsAnErrorWithItsMessage) {
  try {
    lamarck::compileMjcf("<mujoco><worldbody><geom type=\"box\"/></worldbody>");
    FAIL() << "bad MJCF compiled";
  } catch (const std::runtime_error& e) {
    EXPECT_FALSE(std::string(e.what()).empty());
  }
}

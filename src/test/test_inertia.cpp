// robot.inertia "original": the inertia the original code's URDF gave the bodies behind a hinge.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "lamarck_core/mjcf_builder.hpp"

using lamarck::Body;
using lamarck::InertiaBox;
using lamarck::RobotConfig;

namespace {

constexpr int kCore = 0;
constexpr int kBrick = 1;
constexpr int kHinge = 2;
const double kHalf = std::sqrt(0.5);

/// The body's inertia tensor about its centre of mass, in its frame, from MuJoCo's principal
/// moments and their frame.
std::array<std::array<double, 3>, 3> tensorOf(const mjModel* m, int body) {
  mjtNum rot[9];
  mju_quat2Mat(rot, m->body_iquat + 4 * body);
  std::array<std::array<double, 3>, 3> t{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        t[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] +=
            rot[3 * i + k] * m->body_inertia[3 * body + k] * rot[3 * j + k];
      }
    }
  }
  return t;
}

}  // namespace

TEST(OriginalInertia, ARolledBoxIsTurnedAboutTheWrongAxis) {
  // Box 1 x 2 x 3 m of 12 kg: own inertia (13, 10, 5). Rolled 90 degrees about x the true
  // tensor is (13, 5, 10); the original's matrix, reading (x, y, z, w) as (w, x, y, z), turns it
  // about z instead: (10, 13, 5).
  const lamarck::Inertia rolled =
      lamarck::originalCodeInertia({InertiaBox{{0, 0, 0}, {kHalf, 0, 0, kHalf}, {1, 2, 3}, 12}});
  EXPECT_NEAR(rolled.tensor[0][0], 10, 1e-12);
  EXPECT_NEAR(rolled.tensor[1][1], 13, 1e-12);
  EXPECT_NEAR(rolled.tensor[2][2], 5, 1e-12);
  // Turned 90 degrees about z (true: (10, 13, 5)) it swaps y and z: (13, 5, 10).
  const lamarck::Inertia turned =
      lamarck::originalCodeInertia({InertiaBox{{0, 0, 0}, {0, 0, kHalf, kHalf}, {1, 2, 3}, 12}});
  EXPECT_NEAR(turned.tensor[0][0], 13, 1e-12);
  EXPECT_NEAR(turned.tensor[1][1], 5, 1e-12);
  EXPECT_NEAR(turned.tensor[2][2], 10, 1e-12);
  // Unturned it is right (the matrix is a half turn about z, which keeps a diagonal tensor).
  const lamarck::Inertia plain = lamarck::originalCodeInertia({InertiaBox{{0, 0, 0}, {0, 0, 0, 1}, {1, 2, 3}, 12}});
  EXPECT_NEAR(plain.tensor[0][0], 13, 1e-12);
  EXPECT_NEAR(plain.tensor[1][1], 10, 1e-12);
  EXPECT_NEAR(plain.tensor[2][2], 5, 1e-12);
}

TEST(OriginalInertia, TwoBoxesKeepOnlyTheDiagonalParallelAxisTerms) {
  // Two point-like 1 kg boxes at (1, 1, 0) and (-1, -1, 0): centre of mass at the origin, the
  // exact tensor has Ixy = -2; the original's has none.
  const lamarck::Inertia two = lamarck::originalCodeInertia(
      {InertiaBox{{1, 1, 0}, {0, 0, 0, 1}, {0, 0, 0}, 1}, InertiaBox{{-1, -1, 0}, {0, 0, 0, 1}, {0, 0, 0}, 1}});
  EXPECT_EQ(two.mass, 2.0);
  EXPECT_NEAR(two.tensor[0][0], 2.0, 1e-12);
  EXPECT_NEAR(two.tensor[1][1], 2.0, 1e-12);
  EXPECT_NEAR(two.tensor[2][2], 4.0, 1e-12);
  EXPECT_EQ(two.tensor[0][1], 0.0);
}

TEST(OriginalInertia, AnLShapedBodyBehindAHingeGetsTheOriginalsTensor) {
  // Core, a hinge on its front, a brick on the hinge, and a second brick on that brick's left
  // slot (turned 90 degrees about z): behind the hinge, an L of servo, brick and brick.
  const Body body = Body::fromSpecs({{kCore, 0, -1, 0}, {kHinge, 0, 0, 0}, {kBrick, 0, 1, 0}, {kBrick, 0, 2, 1}}, 10);
  RobotConfig robot;
  lamarck::PhysicsConfig physics;
  robot.inertia = lamarck::BodyInertia::kOriginal;
  const lamarck::ModelPtr original = lamarck::compileMjcf(lamarck::buildMjcf(body, robot, physics));
  robot.inertia = lamarck::BodyInertia::kExact;
  const lamarck::ModelPtr exact = lamarck::compileMjcf(lamarck::buildMjcf(body, robot, physics));
  const int servo = mj_name2id(original.get(), mjOBJ_BODY, "servo_1");
  ASSERT_GE(servo, 0);

  // By hand, from the boxes' sizes, masses and centres in the servo's frame as compiled.
  struct Part {
    const char* geom;
    bool turned;  // 90 degrees about z: the original swaps its y and z moments
  };
  const Part parts[] = {{"m1_servo1", false}, {"m1_servo2", false}, {"m2_brick", false}, {"m3_brick", true}};
  double mass = 0.0;
  double com[3] = {0, 0, 0};
  const double masses[] = {robot.hinge_servo1_mass, robot.hinge_servo2_mass, robot.brick_mass, robot.brick_mass};
  const std::array<double, 3> sizes[] = {robot.hinge_servo1_size, robot.hinge_servo2_size, robot.brick_size,
                                         robot.brick_size};
  double centre[4][3];
  for (int k = 0; k < 4; ++k) {
    const int g = mj_name2id(exact.get(), mjOBJ_GEOM, parts[k].geom);
    ASSERT_GE(g, 0) << parts[k].geom;
    ASSERT_EQ(exact->geom_bodyid[g], servo) << parts[k].geom;
    for (int i = 0; i < 3; ++i) {
      centre[k][i] = exact->geom_pos[3 * g + i];
      com[i] += masses[k] * centre[k][i];
    }
    mass += masses[k];
  }
  for (double& c : com) {
    c /= mass;
  }
  double want[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    const auto& s = sizes[k];
    double own[3] = {masses[k] * (s[1] * s[1] + s[2] * s[2]) / 12.0, masses[k] * (s[0] * s[0] + s[2] * s[2]) / 12.0,
                     masses[k] * (s[0] * s[0] + s[1] * s[1]) / 12.0};
    if (parts[k].turned) {
      std::swap(own[1], own[2]);
    }
    const double d[3] = {centre[k][0] - com[0], centre[k][1] - com[1], centre[k][2] - com[2]};
    want[0] += own[0] + masses[k] * (d[1] * d[1] + d[2] * d[2]);
    want[1] += own[1] + masses[k] * (d[0] * d[0] + d[2] * d[2]);
    want[2] += own[2] + masses[k] * (d[0] * d[0] + d[1] * d[1]);
  }

  EXPECT_NEAR(original->body_mass[servo], mass, 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(original->body_ipos[3 * servo + i], com[i], 1e-9);
  }
  const auto t = tensorOf(original.get(), servo);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)], want[i], 1e-9) << "axis " << i;
  }
  EXPECT_NEAR(t[0][1], 0.0, 1e-9);
  // The exact tensor has the L's product of inertia, and other moments.
  const auto e = tensorOf(exact.get(), servo);
  EXPECT_GT(std::abs(e[0][1]), 1e-6);
  EXPECT_GT(std::abs(e[2][2] - t[2][2]) + std::abs(e[1][1] - t[1][1]), 1e-6);
}

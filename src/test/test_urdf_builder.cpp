// The URDF of a body: it loads in urdfdom (check_urdf) and in MuJoCo, and the MuJoCo model of
// it has the simulated masses, centres of mass, inertias and kinematics.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/mjcf_builder.hpp"
#include "lamarck_core/urdf_builder.hpp"

namespace {

using lamarck::Body;

constexpr int kCore = 0;
constexpr int kBrick = 1;
constexpr int kHinge = 2;

/// Hinges in a chain and side by side, turned and not, with bricks on the core, on a hinge and
/// on a brick: every kind of attachment the builder lays out.
Body mixedBody() {
  return Body::fromSpecs({{kCore, 0, -1, 0},
                          {kHinge, 1, 0, 0},
                          {kHinge, 0, 1, 0},
                          {kBrick, 0, 2, 0},
                          {kBrick, 0, 0, 1},
                          {kHinge, 1, 4, 1},
                          {kBrick, 1, 0, 2},
                          {kHinge, 0, 6, 2}},
                         10);
}

struct Models {
  lamarck::ModelPtr simulated;
  lamarck::ModelPtr from_urdf;
  std::string urdf;
};

/// The simulated model and MuJoCo's of its URDF. MuJoCo fuses the links of fixed joints into
/// their parents when it reads a URDF (the core, a fixed root, into the world); for a link by
/// link comparison this one keeps them apart.
Models compileBoth(const Body& body, const lamarck::Config& config) {
  Models models;
  models.simulated = lamarck::compileMjcf(lamarck::buildMjcf(body, config.robot, config.physics));
  models.urdf = lamarck::buildUrdf(models.simulated.get(), config.robot);
  std::string unfused = models.urdf;
  const std::string robot = "<robot name=\"lamarck_robot\">";
  unfused.insert(unfused.find(robot) + robot.size(), "<mujoco><compiler fusestatic=\"false\"/></mujoco>");
  models.from_urdf = lamarck::compileMjcf(unfused);
  return models;
}

std::array<double, 3> turned(const mjtNum* xmat, const mjtNum* v) {
  return {xmat[0] * v[0] + xmat[1] * v[1] + xmat[2] * v[2], xmat[3] * v[0] + xmat[4] * v[1] + xmat[5] * v[2],
          xmat[6] * v[0] + xmat[7] * v[1] + xmat[8] * v[2]};
}

/// The world inertia tensor of body b: its principal inertia turned by ximat.
std::array<double, 9> worldInertia(const mjModel* m, const mjData* d, int b) {
  std::array<double, 9> out{};
  const mjtNum* r = d->ximat + 9 * b;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) {
        out[static_cast<std::size_t>(3 * i + j)] += r[3 * i + k] * m->body_inertia[3 * b + k] * r[3 * j + k];
      }
    }
  }
  return out;
}

/// Poses both models with the same hinge angles (the simulated one's core at the origin, where
/// the URDF's fixed root is) and compares every link: frame, mass, centre of mass, inertia.
void expectSameRobot(const Models& models, std::uint32_t seed) {
  const mjModel* sim = models.simulated.get();
  const mjModel* urdf = models.from_urdf.get();
  // Every simulated body, a massless one per module frame and the massless root.
  ASSERT_EQ(urdf->nbody, sim->nbody + sim->nsite + 1);
  ASSERT_EQ(urdf->njnt, sim->njnt - 1);  // all but the free joint
  mjData* ds = mj_makeData(sim);
  mjData* du = mj_makeData(urdf);
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  for (int j = 1; j < sim->njnt; ++j) {
    const double a = angle(random);
    ds->qpos[sim->jnt_qposadr[j]] = a;
    const int ju = mj_name2id(urdf, mjOBJ_JOINT, mj_id2name(sim, mjOBJ_JOINT, j));
    ASSERT_GE(ju, 0) << mj_id2name(sim, mjOBJ_JOINT, j);
    du->qpos[urdf->jnt_qposadr[ju]] = a;
    EXPECT_NEAR(urdf->jnt_range[2 * ju], sim->jnt_range[2 * j], 1e-12);
    EXPECT_NEAR(urdf->jnt_range[2 * ju + 1], sim->jnt_range[2 * j + 1], 1e-12);
  }
  mj_kinematics(sim, ds);
  mj_kinematics(urdf, du);
  mj_comPos(sim, ds);
  mj_comPos(urdf, du);
  for (int b = 1; b < sim->nbody; ++b) {
    const char* name = mj_id2name(sim, mjOBJ_BODY, b);
    // The core's mass is on the link core_body, fixed to the massless root core at its frame.
    const int bu = mj_name2id(urdf, mjOBJ_BODY, b == 1 ? "core_body" : name);
    ASSERT_GE(bu, 0) << name;
    // A servo link's frame is on its joint's axis.
    mjtNum anchor[3] = {0, 0, 0};
    if (sim->body_jntnum[b] == 1 && sim->jnt_type[sim->body_jntadr[b]] == mjJNT_HINGE) {
      mju_copy3(anchor, sim->jnt_pos + 3 * sim->body_jntadr[b]);
    }
    const std::array<double, 3> offset = turned(ds->xmat + 9 * b, anchor);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(du->xpos[3 * bu + k], ds->xpos[3 * b + k] + offset[static_cast<std::size_t>(k)], 1e-9) << name;
      EXPECT_NEAR(du->xipos[3 * bu + k], ds->xipos[3 * b + k], 1e-9) << name << " centre of mass";
    }
    for (int k = 0; k < 9; ++k) {
      EXPECT_NEAR(du->xmat[9 * bu + k], ds->xmat[9 * b + k], 1e-9) << name;
    }
    EXPECT_NEAR(urdf->body_mass[bu], sim->body_mass[b], 1e-12) << name;
    const std::array<double, 9> is = worldInertia(sim, ds, b);
    const std::array<double, 9> iu = worldInertia(urdf, du, bu);
    for (std::size_t k = 0; k < 9; ++k) {
      EXPECT_NEAR(iu[k], is[k], 1e-12) << name << " inertia";
    }
  }
  mj_deleteData(ds);
  mj_deleteData(du);
}

TEST(UrdfBuilder, MujocoLoadsTheSimulatedRobot) {
  const lamarck::Config config;
  expectSameRobot(compileBoth(mixedBody(), config), 1);
}

TEST(UrdfBuilder, MassesAndInertiasFollowTheSettings) {
  lamarck::Config config;
  config.robot.root_body_mass = lamarck::RootBodyMass::kModules;
  config.robot.inertia = lamarck::BodyInertia::kOriginal;
  const Models models = compileBoth(mixedBody(), config);
  expectSameRobot(models, 2);
}

TEST(UrdfBuilder, MujocoLoadsItAsItIs) {
  const lamarck::Config config;
  const lamarck::ModelPtr simulated =
      lamarck::compileMjcf(lamarck::buildMjcf(mixedBody(), config.robot, config.physics));
  const lamarck::ModelPtr loaded = lamarck::compileMjcf(lamarck::buildUrdf(simulated.get(), config.robot));
  EXPECT_EQ(loaded->njnt, simulated->njnt - 1);
  // The core, a fixed root there, is fused into the world: the moving links keep their masses.
  EXPECT_NEAR(mj_getTotalmass(loaded.get()), mj_getTotalmass(simulated.get()) - simulated->body_mass[1], 1e-12);
}

TEST(UrdfBuilder, EveryLinkCarriesThePrefixAndEveryModuleHasAFrame) {
  const lamarck::Config config;
  const Body body = mixedBody();
  const std::string urdf = lamarck::buildUrdf(body, config.robot, config.physics, "robot_a/");
  for (std::size_t m = 0; m < body.size(); ++m) {
    EXPECT_NE(urdf.find("<link name=\"robot_a/module_" + std::to_string(m) + "\"/>"), std::string::npos) << m;
  }
  EXPECT_NE(urdf.find("<link name=\"robot_a/core\"/>"), std::string::npos);
  EXPECT_NE(urdf.find("<link name=\"robot_a/core_body\">"), std::string::npos);
  EXPECT_EQ(urdf.find("link=\"core\""), std::string::npos);
  EXPECT_EQ(urdf.find("<link name=\"core"), std::string::npos);
}

TEST(UrdfBuilder, CheckUrdfAcceptsIt) {
  const lamarck::Config config;
  const Body body = mixedBody();
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("lamarck_urdf_test_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(path) << lamarck::buildUrdf(body, config.robot, config.physics);
  FILE* pipe = ::popen(("check_urdf " + path.string() + " 2>&1").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 256> chunk{};
  while (std::fgets(chunk.data(), chunk.size(), pipe) != nullptr) {
    output += chunk.data();
  }
  const int status = ::pclose(pipe);
  std::filesystem::remove(path);
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("root Link: core has"), std::string::npos) << output;
  // A link per MuJoCo body (the core and a servo per hinge) and one per module, all but the root
  EXPECT_NE(output.find("robot name is: lamarck_robot"), std::string::npos) << output;
  EXPECT_NE(output.find("Successfully Parsed XML"), std::string::npos) << output;
  std::size_t links = 0;
  for (std::size_t at = output.find("child("); at != std::string::npos; at = output.find("child(", at + 1)) {
    links += std::isdigit(static_cast<unsigned char>(output[at + 6])) != 0 ? 1 : 0;
  }
  EXPECT_EQ(links, 1 + 1 + body.hinges().size() + body.size() - 1) << output;
}

TEST(UrdfBuilder, TheRootLinkIsMasslessAndCarriesTheCoreOnAFixedJoint) {
  // KDL ignores a root link's inertia, and robot_state_publisher warns at every launch.
  const lamarck::Config config;
  const std::string urdf = lamarck::buildUrdf(mixedBody(), config.robot, config.physics, "replay/");
  EXPECT_NE(urdf.find("<link name=\"replay/core\"/>"), std::string::npos) << urdf;
  EXPECT_NE(urdf.find("<joint name=\"core_body\" type=\"fixed\"><parent link=\"replay/core\"/><child "
                      "link=\"replay/core_body\"/><origin xyz=\"0 0 0\" rpy=\"0 0 0\"/></joint>"),
            std::string::npos)
      << urdf;
  // No other joint has the root as its child, so it is the root; it is nobody else's parent.
  EXPECT_EQ(urdf.find("<child link=\"replay/core\"/>"), std::string::npos);
  const std::size_t parent_of_root = urdf.find("<parent link=\"replay/core\"/>");
  EXPECT_EQ(urdf.find("<parent link=\"replay/core\"/>", parent_of_root + 1), std::string::npos) << urdf;
  const std::size_t body = urdf.find("<link name=\"replay/core_body\">");
  ASSERT_NE(body, std::string::npos);
  EXPECT_NE(urdf.find("<inertial>", body), std::string::npos);
}

}  // namespace

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "lamarck_core/motion.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"

using lamarck::Motion;

namespace {

/// A motion of a free joint and one hinge: two samples 0.1 s apart.
Motion twoSamples(const std::array<double, 4>& q0, const std::array<double, 4>& q1) {
  Motion m;
  m.rate = 10.0;
  m.qpos_width = 8;
  m.times = {0.0, 0.1};
  m.qpos = {0.0, 0.0, 0.1, q0[0], q0[1], q0[2], q0[3], -0.5,  //
            1.0, 2.0, 0.3, q1[0], q1[1], q1[2], q1[3], 0.5};
  return m;
}

double norm4(const double* q) { return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]); }

}  // namespace

TEST(Motion, OnASampleTheStateIsTheRecordedOneBitForBit) {
  const Motion m = twoSamples({1, 0, 0, 0}, {std::cos(0.5), 0, 0, std::sin(0.5)});
  ASSERT_EQ(m.problem(), "");
  const std::vector<double> first = m.stateAt(0.0);
  const std::vector<double> last = m.stateAt(0.1);
  EXPECT_EQ(first, std::vector<double>(m.qpos.begin(), m.qpos.begin() + 8));
  EXPECT_EQ(last, std::vector<double>(m.qpos.begin() + 8, m.qpos.end()));
  // Outside the recorded span: the nearest end.
  EXPECT_EQ(m.stateAt(-1.0), first);
  EXPECT_EQ(m.stateAt(5.0), last);
}

TEST(Motion, BetweenSamplesPositionsAndAnglesAreLinearAndTheOrientationTurnsEvenly) {
  // About z from 0 to 1 rad: half way is 0.5 rad, a quarter of the way 0.25 rad.
  const Motion m = twoSamples({1, 0, 0, 0}, {std::cos(0.5), 0, 0, std::sin(0.5)});
  const std::vector<double> half = m.stateAt(0.05);
  EXPECT_NEAR(half[0], 0.5, 1e-12);
  EXPECT_NEAR(half[1], 1.0, 1e-12);
  EXPECT_NEAR(half[2], 0.2, 1e-12);
  EXPECT_NEAR(half[7], 0.0, 1e-12);
  EXPECT_NEAR(half[3], std::cos(0.25), 1e-12);
  EXPECT_NEAR(half[6], std::sin(0.25), 1e-12);
  const std::vector<double> quarter = m.stateAt(0.025);
  EXPECT_NEAR(std::atan2(quarter[6], quarter[3]) * 2.0, 0.25, 1e-12);
  EXPECT_NEAR(norm4(quarter.data() + 3), 1.0, 1e-12);
}

TEST(Motion, SlerpTakesTheShorterWayAndHandlesEqualOrientations) {
  const double a[4] = {1, 0, 0, 0};
  // -q is the same rotation as q: 0.4 rad about x, written with a negative w.
  const double b[4] = {-std::cos(0.2), -std::sin(0.2), 0, 0};
  double out[4];
  lamarck::slerp(a, b, 0.5, out);
  const double angle = 2.0 * std::atan2(std::fabs(out[1]), std::fabs(out[0]));
  EXPECT_NEAR(angle, 0.2, 1e-12);  // half of 0.4 rad, not half of the long way round
  lamarck::slerp(a, a, 0.3, out);
  EXPECT_NEAR(out[0], 1.0, 1e-15);
  EXPECT_NEAR(norm4(out), 1.0, 1e-15);
}

TEST(Motion, ProblemsAreNamed) {
  Motion m = twoSamples({1, 0, 0, 0}, {1, 0, 0, 0});
  m.qpos.pop_back();
  EXPECT_NE(m.problem().find("qpos values for 2 samples"), std::string::npos) << m.problem();
  m = twoSamples({1, 0, 0, 0}, {1, 0, 0, 0});
  m.times = {0.1, 0.1};
  EXPECT_NE(m.problem().find("increasing"), std::string::npos);
  m = twoSamples({1, 0, 0, 0}, {1, 0, 0, 0});
  m.qpos_width = 4;
  m.qpos.resize(8);
  EXPECT_NE(m.problem().find("free joint"), std::string::npos);
  EXPECT_NE(Motion().problem(), "");
}

TEST(Motion, RecordingTheMotionChangesNothingAndMatchesTheTrajectory) {
  lamarck::Config config = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  config.task.duration = 2.0;
  const lamarck::RobotFile robot = lamarck::loadRobotFile(std::string(LAMARCK_CONFIG_DIR) + "/robots/spider.yaml");
  const lamarck::Simulator sim(lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules), config);
  const lamarck::EvaluationResult plain = sim.evaluate({robot.brain}, config.task, 1).front();
  const lamarck::EvaluationResult recorded = sim.evaluate({robot.brain}, config.task, 1, 25.0).front();
  EXPECT_TRUE(plain.motion.empty());
  EXPECT_EQ(recorded.fitness, plain.fitness);
  EXPECT_EQ(recorded.times, plain.times);
  EXPECT_EQ(recorded.core_positions, plain.core_positions);
  const Motion& motion = recorded.motion;
  ASSERT_EQ(motion.problem(), "");
  EXPECT_EQ(motion.rate, 25.0);
  EXPECT_EQ(motion.qpos_width, sim.model()->nq);
  ASSERT_EQ(motion.samples(), 51U);  // 0 to 2 s at 25 Hz
  EXPECT_NEAR(motion.duration(), 2.0, 1e-9);
  // Every trajectory sample (5 Hz) is a motion sample (25 Hz): the same core position, bit for bit.
  for (std::size_t j = 0; j < recorded.times.size(); ++j) {
    const std::vector<double> state = motion.stateAt(recorded.times[j]);
    const std::vector<double> core(state.begin(), state.begin() + 3);
    const std::vector<double> expected(recorded.core_positions[j].begin(), recorded.core_positions[j].end());
    EXPECT_EQ(core, expected) << "sample " << j;
  }
  // A rate whose period is not a whole number of timesteps is refused before simulating.
  EXPECT_THROW(sim.evaluate({robot.brain}, config.task, 1, 30.0), std::invalid_argument);
  EXPECT_THROW(sim.evaluate({robot.brain}, config.task, 1, -1.0), std::invalid_argument);
}

TEST(Motion, TheRecordingRateIsValidatedWithTheTimestep) {
  lamarck::Config config = lamarck::loadConfig(std::string(LAMARCK_CONFIG_DIR) + "/paper.yaml");
  EXPECT_EQ(config.recording.motion_rate, 25.0);
  config.recording.motion_rate = 30.0;  // 1 / 30 s is not a whole number of 0.0005 s steps
  EXPECT_THROW(lamarck::validateConfig(config), std::runtime_error);
  config.recording.motion_rate = 0.0;
  EXPECT_NO_THROW(lamarck::validateConfig(config));
  EXPECT_NE(lamarck::configToYaml(config).find("motion_rate"), std::string::npos);
}

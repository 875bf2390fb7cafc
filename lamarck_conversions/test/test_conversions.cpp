// The conversions to and from lamarck_msgs: what goes into a message comes back out unchanged.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_core/robot_file.hpp"

namespace {

std::vector<std::string> exampleRobotFiles() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(LAMARCK_ROBOT_DIR)) {
    if (entry.path().extension() == ".yaml") {
      paths.push_back(entry.path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

void expectSameSpecs(const std::vector<lamarck::ModuleSpec>& a, const std::vector<lamarck::ModuleSpec>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].type, b[k].type) << "module " << k;
    EXPECT_EQ(a[k].rotation, b[k].rotation) << "module " << k;
    EXPECT_EQ(a[k].parent, b[k].parent) << "module " << k;
    EXPECT_EQ(a[k].slot, b[k].slot) << "module " << k;
  }
}

TEST(Conversions, ExampleRobotBodiesRoundTrip) {
  const std::vector<std::string> paths = exampleRobotFiles();
  ASSERT_FALSE(paths.empty());
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    const lamarck::RobotFile robot = lamarck::loadRobotFile(path);
    const int max_modules = static_cast<int>(robot.modules.size());
    const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, max_modules);

    const lamarck_msgs::RobotBody msg = lamarck_conversions::bodyToMsg(body);
    ASSERT_EQ(msg.modules.size(), body.size());
    for (std::size_t k = 0; k < body.size(); ++k) {
      const lamarck::Module& m = body.modules()[k];
      EXPECT_EQ(msg.modules[k].type, static_cast<int>(m.type));
      EXPECT_EQ(msg.modules[k].rotation, m.rotation);
      EXPECT_EQ(msg.modules[k].parent, m.parent);
      EXPECT_EQ(msg.modules[k].slot, m.slot);
      for (std::size_t axis = 0; axis < 3; ++axis) {
        EXPECT_EQ(msg.modules[k].grid[axis], m.grid[axis]);
      }
    }

    const lamarck::Body back = lamarck_conversions::bodyFromMsg(msg, max_modules);
    expectSameSpecs(back.specs(), body.specs());
    for (std::size_t k = 0; k < body.size(); ++k) {
      EXPECT_EQ(back.modules()[k].grid, body.modules()[k].grid);
    }
  }
}

TEST(Conversions, BodyFromMsgRejectsAnInvalidBody) {
  lamarck_msgs::RobotBody msg;
  EXPECT_THROW(lamarck_conversions::bodyFromMsg(msg, 10), std::invalid_argument);  // no core
  lamarck_msgs::Module core;
  core.type = lamarck_msgs::Module::CORE;
  core.parent = -1;
  msg.modules = {core, core};
  EXPECT_THROW(lamarck_conversions::bodyFromMsg(msg, 10), std::invalid_argument);  // two cores
  msg.modules = {core};
  EXPECT_THROW(lamarck_conversions::bodyFromMsg(msg, 0), std::invalid_argument);  // too many modules
}

TEST(Conversions, TaskRoundTrip) {
  lamarck::TaskConfig task;
  task.duration = 12.5;
  task.control_rate = 8.0;
  task.sample_rate = 4.0;
  task.targets = {{0.5, -0.25}, {-1.5, 2.0}, {3.0, 0.0}};
  task.target_tolerance = 0.2;
  task.path_penalty = 0.05;
  task.steering_exponent = 3.0;
  task.steering = false;
  task.control_timing = lamarck::ControlTiming::kImmediate;

  const lamarck_msgs::TaskSettings msg = lamarck_conversions::taskToMsg(task);
  EXPECT_EQ(msg.duration, task.duration);
  ASSERT_EQ(msg.targets.size(), task.targets.size());
  for (const auto& p : msg.targets) {
    EXPECT_EQ(p.z, 0.0);
  }

  const lamarck::TaskConfig back = lamarck_conversions::taskFromMsg(msg);
  EXPECT_EQ(back.duration, task.duration);
  EXPECT_EQ(back.control_rate, task.control_rate);
  EXPECT_EQ(back.sample_rate, task.sample_rate);
  ASSERT_EQ(back.targets.size(), task.targets.size());
  for (std::size_t k = 0; k < task.targets.size(); ++k) {
    EXPECT_EQ(back.targets[k].x, task.targets[k].x);
    EXPECT_EQ(back.targets[k].y, task.targets[k].y);
  }
  EXPECT_EQ(back.target_tolerance, task.target_tolerance);
  EXPECT_EQ(back.path_penalty, task.path_penalty);
  EXPECT_EQ(back.steering_exponent, task.steering_exponent);
  EXPECT_EQ(back.steering, task.steering);
  EXPECT_EQ(back.control_timing, task.control_timing);
}

TEST(Conversions, TaskFromMsgRefusesAControlTimingWithoutAName) {
  lamarck_msgs::TaskSettings msg = lamarck_conversions::taskToMsg(lamarck::TaskConfig());
  EXPECT_EQ(msg.control_timing, "delayed");  // the message carries the configuration's word
  msg.control_timing = "late";
  try {
    lamarck_conversions::taskFromMsg(msg);
    FAIL() << "a word the option lacks was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("'late'; it must be delayed or immediate"), std::string::npos) << e.what();
  }
}

TEST(Conversions, TaskFromMsgWithoutTargetsHasNone) {
  lamarck_msgs::TaskSettings msg = lamarck_conversions::taskToMsg(lamarck::TaskConfig());
  msg.targets.clear();
  EXPECT_TRUE(lamarck_conversions::taskFromMsg(msg).targets.empty());
}

TEST(Conversions, Weights) {
  const std::vector<double> weights{0.25, -1.0, 3.5, 0.0};
  EXPECT_EQ(lamarck_conversions::weightsToMsg(weights).weights, weights);
  EXPECT_TRUE(lamarck_conversions::weightsToMsg({}).weights.empty());
}

TEST(Conversions, Trajectory) {
  lamarck::EvaluationResult result;
  result.times = {0.0, 0.2, 0.4};
  result.core_positions = {{0.0, 0.0, 0.1}, {0.1, -0.2, 0.11}, {0.3, -0.5, 0.09}};

  const lamarck_msgs::Trajectory msg = lamarck_conversions::trajectoryToMsg(result);
  EXPECT_EQ(msg.time, result.times);
  ASSERT_EQ(msg.core.size(), result.core_positions.size());
  for (std::size_t k = 0; k < msg.core.size(); ++k) {
    EXPECT_EQ(msg.core[k].x, result.core_positions[k][0]);
    EXPECT_EQ(msg.core[k].y, result.core_positions[k][1]);
    EXPECT_EQ(msg.core[k].z, result.core_positions[k][2]);
  }
}

TEST(Conversions, MotionRoundTrip) {
  lamarck::Motion motion;
  motion.rate = 10.0;
  motion.qpos_width = lamarck::kFreeJointWidth + 1;  // the free joint and one hinge
  motion.times = {0.0, 0.1};
  motion.qpos = {0.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.0, 0.5, 0.01, -0.02, 0.1, 0.0, 0.0, 0.0, 1.0, -0.5};

  const lamarck_msgs::Motion msg = lamarck_conversions::motionToMsg(motion);
  EXPECT_EQ(msg.rate, motion.rate);
  EXPECT_EQ(msg.time, motion.times);
  EXPECT_EQ(msg.qpos_width, static_cast<std::uint32_t>(motion.qpos_width));
  EXPECT_EQ(msg.qpos, motion.qpos);

  const lamarck::Motion back = lamarck_conversions::motionFromMsg(msg);
  EXPECT_EQ(back.rate, motion.rate);
  EXPECT_EQ(back.qpos_width, motion.qpos_width);
  EXPECT_EQ(back.times, motion.times);
  EXPECT_EQ(back.qpos, motion.qpos);
  EXPECT_EQ(back.problem(), "");
}

TEST(Conversions, EmptyMotionStaysEmpty) {
  const lamarck::Motion back = lamarck_conversions::motionFromMsg(lamarck_conversions::motionToMsg(lamarck::Motion()));
  EXPECT_EQ(back.rate, 0.0);
  EXPECT_TRUE(back.empty());
}

// readNameList reads ROS parameters (that needs a master); its string form is splitNameList.
TEST(Conversions, SplitNameList) {
  using Names = std::vector<std::string>;
  EXPECT_EQ(lamarck_conversions::splitNameList("a,b"), (Names{"a", "b"}));
  EXPECT_EQ(lamarck_conversions::splitNameList("[a, b]"), (Names{"a", "b"}));
  EXPECT_EQ(lamarck_conversions::splitNameList("['evaluate', \"sim_2\"]"), (Names{"evaluate", "sim_2"}));
  EXPECT_EQ(lamarck_conversions::splitNameList("/ns/learn"), (Names{"/ns/learn"}));
  EXPECT_EQ(lamarck_conversions::splitNameList("a,,b,"), (Names{"a", "b"}));
  EXPECT_TRUE(lamarck_conversions::splitNameList("").empty());
  EXPECT_TRUE(lamarck_conversions::splitNameList("[]").empty());
}

}  // namespace

// rostest: the module frames robot_state_publisher computes from a replay equal the simulated
// ones, sample for sample.
//
// A tiny Lamarckian run through the real nodes gives a bag with motions. replay.launch (the
// replay node and robot_state_publisher, with the URDF export_urdf writes of the body) plays
// the fittest individual at the motion's rate, so that frame k is recorded sample k. For every
// frame, the tf frame of each module (world -> NS/core from the replay, the links below it from
// robot_state_publisher) must be the pose of that module's site in the simulator's own model at
// the recorded state, and one whole pass must show every sample in order.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <signal.h>
#include <sys/wait.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <mutex>
#include <set>
#include <string>

#include "lamarck_conversions/conversions.hpp"
#include "lamarck_core/motion.hpp"
#include "lamarck_core/simulator.hpp"
#include "lamarck_evolution/replay_source.hpp"

namespace {

constexpr const char* kNamespace = "posed";
constexpr double kTolerance = 1e-9;  // m, and for the rotation matrices' entries

/// A tiny run whose fittest individual was learned (has hinges and a recorded motion).
std::string makeRun(const std::filesystem::path& dir, const std::string& config) {
  for (int seed = 2; seed < 12; ++seed) {
    const std::string bag = (dir / ("run_" + std::to_string(seed) + ".bag")).string();
    const std::string command = "rosrun lamarck_evolution evolver __name:=evolver_robot_state_" + std::to_string(seed) +
                                " _config:=" + config + " _mode:=lamarckian _seed:=" + std::to_string(seed) +
                                " _bag:=" + bag + " _learners:=[/a/learn] > /dev/null";
    if (std::system(command.c_str()) != 0) {
      continue;
    }
    const lamarck_evolution::ReplaySource source(bag);
    if (source.motion(source.select(lamarck_evolution::Selection::best()))) {
      return bag;
    }
  }
  return "";
}

class RobotStateTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("lamarck_robot_state_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (launch_ > 0) {
      ::kill(launch_, SIGINT);
      int status = 0;
      ::waitpid(launch_, &status, 0);
    }
    std::filesystem::remove_all(dir_);
  }

  /// Starts replay.launch (without rviz) on the bag, looping at the motion's rate.
  void startReplay(const std::string& bag, double frame_rate) {
    launch_ = ::fork();
    ASSERT_GE(launch_, 0);
    if (launch_ == 0) {
      const std::string bag_arg = "bag:=" + bag;
      const std::string ns_arg = std::string("ns:=") + kNamespace;
      const std::string rate_arg = "frame_rate:=" + std::to_string(frame_rate);
      ::execlp("roslaunch", "roslaunch", "lamarck_evolution", "replay.launch", bag_arg.c_str(), ns_arg.c_str(),
               rate_arg.c_str(), "rviz:=false", "loop:=true", "rate:=1", static_cast<char*>(nullptr));
      std::_Exit(127);
    }
  }

  std::filesystem::path dir_;
  pid_t launch_ = -1;
};

TEST_F(RobotStateTest, ModuleFramesFromRobotStatePublisherAreTheSimulatedOnes) {
  ros::NodeHandle nh;
  ros::NodeHandle private_nh("~");
  std::string config;
  ASSERT_TRUE(private_nh.getParam("config", config));
  ASSERT_TRUE(ros::service::waitForService("/a/learn", ros::Duration(60.0)));
  const std::string bag = makeRun(dir_, config);
  ASSERT_FALSE(bag.empty()) << "no run of seeds 2 to 11 had a learned fittest individual";

  const lamarck_evolution::ReplaySource source(bag);
  const std::uint32_t id = source.select(lamarck_evolution::Selection::best());
  const lamarck::Motion motion = lamarck_conversions::motionFromMsg(*source.motion(id));
  const lamarck::Simulator simulator(
      lamarck_conversions::bodyFromMsg(source.individual(id).body, source.config().robot.max_modules), source.config());
  const mjModel* model = simulator.model();
  mjData* data = mj_makeData(model);
  const auto width = static_cast<std::size_t>(motion.qpos_width);

  tf2_ros::Buffer tf(ros::Duration(600.0));
  tf2_ros::TransformListener listener(tf);
  std::mutex mutex;
  std::deque<sensor_msgs::JointState> received;
  ros::Subscriber joints = nh.subscribe<sensor_msgs::JointState>(std::string("/") + kNamespace + "/joint_states", 10000,
                                                                 [&](const sensor_msgs::JointState::ConstPtr& msg) {
                                                                   const std::lock_guard<std::mutex> lock(mutex);
                                                                   received.push_back(*msg);
                                                                 });
  // The stamps robot_state_publisher published a moving link at (body 2: the first servo).
  const std::string moving_link = std::string(kNamespace) + "/" + mj_id2name(model, mjOBJ_BODY, 2);
  std::set<ros::Time> published;
  ros::Subscriber links =
      nh.subscribe<tf2_msgs::TFMessage>("/tf", 10000, [&](const tf2_msgs::TFMessage::ConstPtr& msg) {
        const std::lock_guard<std::mutex> lock(mutex);
        for (const auto& t : msg->transforms) {
          if (t.child_frame_id == moving_link) {
            published.insert(t.header.stamp);
          }
        }
      });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  startReplay(bag, motion.rate);

  // Frames are matched to samples by their whole state (the base from tf, the hinges from the
  // message).
  std::vector<bool> seen(motion.samples(), false);
  std::size_t unseen = motion.samples();
  std::size_t checked = 0;
  std::size_t skipped = 0;
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(240.0);
  while (unseen > 0 && ros::WallTime::now() < deadline) {
    sensor_msgs::JointState msg;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!received.empty()) {
        msg = received.front();
        received.pop_front();
      }
    }
    if (msg.name.empty() && msg.position.empty()) {
      ros::WallDuration(0.01).sleep();
      continue;
    }
    const std::string core = std::string(kNamespace) + "/core";
    std::string error;
    ASSERT_TRUE(tf.canTransform("world", core, msg.header.stamp, ros::Duration(2.0), &error)) << error;
    bool by_publisher = false;
    for (int wait = 0; wait < 50 && !by_publisher; ++wait) {
      {
        const std::lock_guard<std::mutex> lock(mutex);
        by_publisher = published.count(msg.header.stamp) > 0;
      }
      if (!by_publisher) {
        ros::WallDuration(0.01).sleep();
      }
    }
    if (!by_publisher) {
      ++skipped;  // robot_state_publisher was busy: tf would interpolate between its neighbours
      continue;
    }
    const geometry_msgs::Vector3 base = tf.lookupTransform("world", core, msg.header.stamp).transform.translation;
    std::size_t sample = motion.samples();
    for (std::size_t k = 0; k < motion.samples(); ++k) {
      const double* q = motion.qpos.data() + k * width;
      bool same = std::abs(q[0] - base.x) < kTolerance && std::abs(q[1] - base.y) < kTolerance &&
                  std::abs(q[2] - base.z) < kTolerance;
      for (std::size_t h = 0; same && h < msg.position.size(); ++h) {
        same = std::abs(q[lamarck::kFreeJointWidth + h] - msg.position[h]) < kTolerance;
      }
      if (same) {
        sample = k;
        break;
      }
    }
    ASSERT_LT(sample, motion.samples()) << "a frame that is none of the recorded samples";
    if (!seen[sample]) {
      seen[sample] = true;
      --unseen;
    }

    std::copy(motion.qpos.begin() + static_cast<std::ptrdiff_t>(sample * width),
              motion.qpos.begin() + static_cast<std::ptrdiff_t>((sample + 1) * width), data->qpos);
    mj_kinematics(model, data);
    for (int s = 0; s < model->nsite; ++s) {
      const std::string frame = std::string(kNamespace) + "/" + mj_id2name(model, mjOBJ_SITE, s);
      ASSERT_TRUE(tf.canTransform("world", frame, msg.header.stamp, ros::Duration(2.0), &error)) << error;
      const geometry_msgs::Transform t = tf.lookupTransform("world", frame, msg.header.stamp).transform;
      EXPECT_NEAR(t.translation.x, data->site_xpos[3 * s], kTolerance) << frame << " sample " << sample;
      EXPECT_NEAR(t.translation.y, data->site_xpos[3 * s + 1], kTolerance) << frame << " sample " << sample;
      EXPECT_NEAR(t.translation.z, data->site_xpos[3 * s + 2], kTolerance) << frame << " sample " << sample;
      const mjtNum quaternion[4] = {t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z};
      mjtNum rotation[9];
      mju_quat2Mat(rotation, quaternion);
      for (int k = 0; k < 9; ++k) {
        EXPECT_NEAR(rotation[k], data->site_xmat[9 * s + k], kTolerance) << frame << " sample " << sample;
      }
    }
    ++checked;
    if (::testing::Test::HasFailure()) {
      break;
    }
  }
  mj_deleteData(data);
  EXPECT_EQ(unseen, 0U) << "of the " << motion.samples() << " samples, " << unseen << " never came (" << checked
                        << " frames compared, " << skipped << " skipped by robot_state_publisher)";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_state");
  return RUN_ALL_TESTS();
}

// replay RUN.bag [--best | --rank K | --id N] [--rate R] [--frame-rate F] [--inherited B] [--loop B]
//        [--working-dir DIR]
//
// Plays an individual of a run's bag in rviz from its recorded motion, without simulating it,
// at real time or R times faster: the body's URDF as the parameter robot_description, its hinge
// angles on joint_states (robot_state_publisher turns them into the links' tf frames), its
// floating base as the transform world -> <prefix>core, markers for its path and the targets,
// and (latched) the ground of its generation's environment. A bag without the individual's motion (recorded before
// motions were) is simulated again here, with the configuration the bag records, and the replay says so.
#include <ros/ros.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lamarck_conversions/master_watch.hpp"
#include "lamarck_conversions/parameters.hpp"
#include "lamarck_conversions/scene_publisher.hpp"
#include "lamarck_core/evolution.hpp"
#include "lamarck_evolution/replay_scene.hpp"
#include "lamarck_evolution/replay_source.hpp"

namespace {

struct Options {
  std::string bag;
  bool best = false;
  std::uint32_t rank = 0;
  std::int64_t id = -1;
  double rate = 1.0;
  double frame_rate = 30.0;
  bool inherited = false;
  bool loop = false;
  std::string working_dir;
};

/// Plays the scene once from t = 0 to its end; false when ROS shut down on the way.
bool playOnce(lamarck_evolution::ReplayScene& scene, lamarck_conversions::SceneStream& stream,
              lamarck_conversions::ScenePublisher& publisher, const Options& options) {
  stream.restart();
  const ros::Time start = ros::Time::now();
  const ros::WallTime wall_start = ros::WallTime::now();
  const double speed = options.rate > 0.0 ? options.rate : 1.0;
  for (const double t : scene.frameTimes(options.frame_rate)) {
    if (!ros::ok()) {
      break;
    }
    if (options.rate > 0.0) {
      const ros::WallDuration wait = wall_start + ros::WallDuration(t / options.rate) - ros::WallTime::now();
      if (wait > ros::WallDuration(0)) {
        wait.sleep();
      }
    }
    scene.poseAt(t);
    // Stamped on the replay's own schedule: simulated time t shows at start + t / rate.
    publisher.publish(stream.next(scene.data(), start + ros::Duration(t / speed)));
  }
  return ros::ok();
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "replay", ros::init_options::AnonymousName);
  std::vector<std::string> args;
  ros::removeROSArgs(argc, argv, args);
  Options options;
  CLI::App app{
      "Replay an individual of a run's bag from its recorded motion: robot_description, joint_states, the base on "
      "tf, path and target markers"};
  app.add_option("bag", options.bag, "the run's bag")->required();
  // Unset values (rank 0, id -1) let a launch file pass all three.
  app.add_flag("--best", options.best, "the fittest individual of the last generation (the default)");
  app.add_option("--rank", options.rank, "the K-th fittest of the last generation (1: the fittest; 0: unset)");
  app.add_option("--id", options.id, "the individual with this id (-1: unset)");
  app.add_option("--rate", options.rate, "times real time (1: real time; 0: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--frame-rate", options.frame_rate, "frames per simulated second")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--inherited", options.inherited, "true: the brain as born, before learning (simulated here)");
  app.add_option("--loop", options.loop, "true: play again from the start until stopped");
  app.add_option("--working-dir", options.working_dir,
                 "a relative bag path is taken from here (launch files pass the caller's directory)");
  std::vector<const char*> cli_args;
  for (const std::string& a : args) {
    cli_args.push_back(a.c_str());
  }
  try {
    app.parse(static_cast<int>(cli_args.size()), cli_args.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    if (static_cast<int>(options.best) + static_cast<int>(options.rank > 0) + static_cast<int>(options.id >= 0) > 1) {
      throw std::invalid_argument("give one of --best, --rank K and --id N");
    }
    if (!options.working_dir.empty() && std::filesystem::path(options.bag).is_relative()) {
      options.bag = (std::filesystem::path(options.working_dir) / options.bag).string();
    }
    const lamarck_evolution::ReplaySource source(options.bag);
    const lamarck_evolution::Selection selection =
        options.id >= 0 ? lamarck_evolution::Selection::id(static_cast<std::uint32_t>(options.id))
                        : lamarck_evolution::Selection::rank(options.rank > 0 ? options.rank : 1);
    const std::uint32_t chosen = source.select(selection);
    const lamarck_msgs::Individual& individual = source.individual(chosen);
    // The world of the individual's generation (evolution.environment_schedule).
    const lamarck::Config config =
        lamarck::generationConfig(source.config(), source.info().seed, individual.generation);
    lamarck_evolution::ReplayScene scene(individual, source.motion(chosen), config, options.inherited);
    std::cout << "replay: " << selection.describe() << ": individual " << individual.id << " of generation "
              << individual.generation << ", recorded fitness " << scene.recordedFitness() << "; " << scene.note()
              << std::endl;
    ros::NodeHandle nh;
    ros::NodeHandle private_nh("~");
    lamarck_conversions::SceneFrames frames;
    frames.fixed_frame = lamarck_conversions::readString(private_nh, "fixed_frame", frames.fixed_frame);
    frames.prefix = lamarck_conversions::readString(private_nh, "frame_prefix",
                                                    lamarck_conversions::framePrefixOf(nh.getNamespace()));
    const double master_probe_period =
        lamarck_conversions::readDouble(private_nh, "master_probe_period", 1.0, lamarck_conversions::above(0.0));
    lamarck_conversions::ScenePublisher publisher(nh, frames);
    const lamarck_conversions::MasterWatch master({}, master_probe_period);
    publisher.describe(scene.urdf(frames.prefix));
    publisher.publishEnvironment(lamarck_conversions::environmentMarkers(config.environment, config.physics.ground_size,
                                                                         frames, ros::Time::now()));
    lamarck_conversions::SceneStream stream = scene.stream(frames);
    // Give rviz and tf listeners a moment to connect before the first frame.
    ros::WallDuration(0.5).sleep();
    while (playOnce(scene, stream, publisher, options) && options.loop) {
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "replay: " << e.what() << std::endl;
    return 1;
  }
}

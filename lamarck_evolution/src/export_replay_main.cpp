// export_replay RUN.bag [--best K | --id N ...] --out REPLAY.bag [--frame-rate F] [--prefix P]
//
// Writes a standard replay bag of individuals of a run: /tf (a frame per module) and
// /robot_markers (the robot, its path, the targets), stamped with simulated time, one
// individual after the other. `rosbag play --clock REPLAY.bag` replays them in rviz the
// ordinary ROS way: the bag's timeline is simulated time, and --clock publishes it on /clock.
#include <ros/time.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lamarck_evolution/replay_scene.hpp"
#include "lamarck_evolution/replay_source.hpp"

namespace {

constexpr const char* kTfTopic = "/tf";
constexpr const char* kMarkersTopic = "/robot_markers";
// The bag's timeline starts here: rosbag cannot hold time 0.
constexpr double kStartTime = 1.0;

}  // namespace

int main(int argc, char** argv) {
  std::string bag_path;
  std::string out_path;
  std::uint32_t best = 0;
  std::vector<std::uint32_t> ids;
  double frame_rate = 25.0;
  double gap = 1.0;
  bool inherited = false;
  bool force = false;
  lamarck_conversions::SceneFrames frames;
  CLI::App app{"Write a replay bag (/tf and /robot_markers in simulated time) of individuals of a run's bag"};
  app.add_option("bag", bag_path, "the run's bag")->required();
  auto* best_option = app.add_option("--best", best, "the K fittest of the last generation, fittest first (default 1)")
                          ->check(CLI::PositiveNumber);
  app.add_option("--id", ids, "these individuals, in this order")->excludes(best_option);
  app.add_option("--out", out_path, "the replay bag to write")->required();
  app.add_option("--frame-rate", frame_rate, "frames per simulated second")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--gap", gap, "simulated seconds between two individuals")->check(CLI::NonNegativeNumber);
  app.add_option("--prefix", frames.prefix, "before every frame name and marker namespace");
  app.add_flag("--inherited", inherited, "the brains as born, before learning (simulated here)");
  app.add_flag("--force", force, "replace REPLAY.bag when it exists");
  CLI11_PARSE(app, argc, argv);
  try {
    if (std::filesystem::exists(out_path) && (!force || std::filesystem::equivalent(out_path, bag_path))) {
      throw std::runtime_error(out_path + " exists already" +
                               (force ? " and is the run's bag itself" : " (--force replaces it)"));
    }
    const lamarck_evolution::ReplaySource source(bag_path);
    if (ids.empty()) {
      for (std::uint32_t k = 1; k <= std::max<std::uint32_t>(best, 1); ++k) {
        ids.push_back(source.select(lamarck_evolution::Selection::rank(k)));
      }
    }
    // Written beside its name and renamed when complete: a failed export leaves no half bag.
    const std::string partial = out_path + ".part";
    rosbag::Bag out(partial, rosbag::bagmode::Write);
    double offset = kStartTime;
    for (std::uint32_t id : ids) {
      const lamarck_msgs::Individual& individual =
          source.individual(source.select(lamarck_evolution::Selection::id(id)));
      lamarck_evolution::ReplayScene scene(individual, source.motion(id), source.config(), inherited);
      for (const double t : scene.frameTimes(frame_rate)) {
        const ros::Time stamp(offset + t);
        scene.poseAt(t);
        const lamarck_conversions::SceneMessages messages = scene.messages(stamp, frames);
        tf2_msgs::TFMessage tf;
        tf.transforms = messages.frames;
        out.write(kTfTopic, stamp, tf);
        out.write(kMarkersTopic, stamp, messages.markers);
      }
      std::cout << "export_replay: individual " << individual.id << " (generation " << individual.generation
                << ", fitness " << scene.recordedFitness() << ") at " << offset << " to " << offset + scene.duration()
                << " s; " << scene.note() << std::endl;
      offset += scene.duration() + gap;
    }
    out.close();
    std::filesystem::rename(partial, out_path);
    std::cout << "export_replay: wrote " << out_path << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export_replay: " << e.what() << std::endl;
    return 1;
  }
}

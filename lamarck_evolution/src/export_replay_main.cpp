// export_replay RUN.bag [--best K | --id N ...] --out REPLAY.bag [--frame-rate F] [--prefix P]
//
// Writes a standard replay bag of individuals of a run, one walk after the other, stamped with
// simulated time. Walk k (1, 2, ...) is a robot of its own namespace <prefix>walk_<k>: its URDF
// once on /<prefix>walk_<k>/robot_description (std_msgs/String), its hinge angles on
// /<prefix>walk_<k>/joint_states and its floating base on /tf as world -> <prefix>walk_<k>/core;
// /robot_markers holds the path (a segment per frame) and the targets. `play_replay REPLAY.bag`
// (or rosbag play --clock with a robot_state_publisher per walk) computes the links' frames and
// shows them in rviz; the bag's timeline is simulated time.
#include <ros/time.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>

#include "lamarck_evolution/replay_scene.hpp"
#include "lamarck_evolution/replay_source.hpp"

namespace {

constexpr const char* kTfTopic = "/tf";
constexpr const char* kJointsTopic = "joint_states";
constexpr const char* kDescriptionTopic = "robot_description";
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
  std::string prefix;
  CLI::App app{
      "Write a replay bag of individuals of a run's bag (per walk: robot_description, joint_states, the base on "
      "/tf; path and targets on /robot_markers), in simulated time"};
  app.add_option("bag", bag_path, "the run's bag")->required();
  auto* best_option = app.add_option("--best", best, "the K fittest of the last generation, fittest first (default 1)")
                          ->check(CLI::PositiveNumber);
  app.add_option("--id", ids, "these individuals, in this order")->excludes(best_option);
  app.add_option("--out", out_path, "the replay bag to write")->required();
  app.add_option("--frame-rate", frame_rate, "frames per simulated second")->check(CLI::Range(1.0, 1000.0));
  app.add_option("--gap", gap, "simulated seconds between two individuals")->check(CLI::NonNegativeNumber);
  app.add_option("--prefix", prefix, "before every walk's namespace (walk_<k>), frame names and marker namespaces");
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
    for (std::size_t walk = 0; walk < ids.size(); ++walk) {
      const std::uint32_t id = ids[walk];
      const lamarck_msgs::Individual& individual =
          source.individual(source.select(lamarck_evolution::Selection::id(id)));
      lamarck_evolution::ReplayScene scene(individual, source.motion(id), source.config(), inherited);
      const std::string ns = "/" + prefix + "walk_" + std::to_string(walk + 1) + "/";
      lamarck_conversions::SceneFrames frames;
      frames.prefix = ns.substr(1);
      std_msgs::String description;
      description.data = scene.urdf(frames.prefix);
      out.write(ns + kDescriptionTopic, ros::Time(offset), description);
      lamarck_conversions::SceneStream stream = scene.stream(frames);
      for (const double t : scene.frameTimes(frame_rate)) {
        const ros::Time stamp(offset + t);
        scene.poseAt(t);
        const lamarck_conversions::SceneMessages messages = stream.next(scene.data(), stamp);
        tf2_msgs::TFMessage tf;
        tf.transforms.push_back(messages.base);
        out.write(kTfTopic, stamp, tf);
        out.write(ns + kJointsTopic, stamp, messages.joints);
        if (!messages.markers.markers.empty()) {
          out.write(kMarkersTopic, stamp, messages.markers);
        }
      }
      std::cout << "export_replay: walk " << walk + 1 << " (namespace " << ns << "): individual " << individual.id
                << " (generation " << individual.generation << ", fitness " << scene.recordedFitness() << ") at "
                << offset << " to " << offset + scene.duration() << " s; " << scene.note() << std::endl;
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

// export_urdf RUN.bag [--best | --rank K | --id N] [--out ROBOT.urdf [--force]] [--prefix P]
//
// Writes the URDF of an individual of a run's bag, built from the model the simulator compiles
// of its body with the run's recorded robot and physics settings. Without --out it goes to
// standard output, e.g. for a launch file's <param name="robot_description" command="..."/>.
#include <CLI/CLI.hpp>
#include <iostream>

#include "lamarck_conversions/command_help.hpp"
#include "lamarck_conversions/conversions.hpp"
#include "lamarck_core/urdf_builder.hpp"
#include "lamarck_evolution/replay_source.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Write the URDF of an individual of a run's bag (a robot file's: rosrun lamarck_sim export_urdf)"};
  std::string bag_path;
  std::string out_path;  // empty: standard output
  std::string prefix;
  bool best = false;
  std::uint32_t rank = 0;
  std::int64_t id = -1;
  app.add_option("bag", bag_path, "the run's bag")->required();
  // Unset values (rank 0, id -1) let a launch file pass all three, as to replay.
  app.add_flag("--best", best, "the fittest individual of the last generation (the default)");
  app.add_option("--rank", rank, "the K-th fittest of the last generation (1: the fittest; 0: unset)");
  app.add_option("--id", id, "the individual with this id (-1: unset)");
  bool force = false;
  app.add_option("--out", out_path, "the URDF file to write (default: standard output)");
  app.add_flag("--force", force, "replace the --out file when it exists");
  app.add_option("--prefix", prefix, "before every link's name, e.g. replay/");
  CLI11_PARSE(app, argc, argv);
  try {
    lamarck_conversions::refuseToReplace(out_path, force);
    if (static_cast<int>(best) + static_cast<int>(rank > 0) + static_cast<int>(id >= 0) > 1) {
      throw std::invalid_argument("give one of --best, --rank K and --id N");
    }
    const lamarck_evolution::ReplaySource source(bag_path);
    const lamarck_evolution::Selection selection =
        id >= 0 ? lamarck_evolution::Selection::id(static_cast<std::uint32_t>(id))
                : lamarck_evolution::Selection::rank(rank > 0 ? rank : 1);
    const lamarck_msgs::Individual& individual = source.individual(source.select(selection));
    const lamarck::Config& config = source.config();
    const lamarck::Body body = lamarck_conversions::bodyFromMsg(individual.body, config.robot.max_modules);
    const std::string urdf = lamarck::buildUrdf(body, config.robot, config.physics, prefix);
    if (!lamarck_conversions::writeToFileOrStdout(urdf, out_path)) {
      return 0;
    }
    std::cerr << "export_urdf: " << selection.describe() << ": individual " << individual.id << " of generation "
              << individual.generation << " (" << body.size() << " modules) to " << out_path << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "export_urdf: " << e.what() << std::endl;
    return 1;
  }
}

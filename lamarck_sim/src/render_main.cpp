// render ROBOT_FILE [--out PICTURE.png] [--config FILE] [--width W] [--height H] [--qpos Q0,Q1,...]
//        [--frames QPOS.csv --out-dir DIR [--fps F]] [--targets [X1,Y1,...]] [--print-qpos]
//
// Pictures of a robot file's body, drawn by MuJoCo's own renderer into an offscreen buffer and
// written as PNG files. The model is the one the simulator steps (buildMjcf + compileMjcf). The
// --out picture shows the robot in its starting pose (dropped onto the ground as the simulator
// does) or in the given --qpos; with --frames, each line of a CSV file is one qpos, drawn to
// DIR/frame_00000.png, DIR/frame_00001.png, ... with the camera following the core. The OpenGL
// context comes from a hidden GLFW window, so an X display is needed: without one, run the
// command under `xvfb-run -a` (Mesa renders in software). Prints one JSON line of what it wrote
// and how long it took; bad input gets a message on stderr and exit code 1.
#include <mujoco/mujoco.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lamarck_conversions/default_config.hpp"
#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/mjcf_builder.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"
#include "lamarck_sim/offscreen_renderer.hpp"
#include "lamarck_sim/render_scene.hpp"

namespace {

using lamarck_sim::addGroundChecker;
using lamarck_sim::addSunLight;
using lamarck_sim::addTargetMarkers;
using lamarck_sim::Bounds;
using lamarck_sim::checkerTileBound;
using lamarck_sim::findGround;
using lamarck_sim::fittingDistance;
using lamarck_sim::freeCamera;
using lamarck_sim::Ground;
using lamarck_sim::OffscreenRenderer;
using lamarck_sim::Point3;
using lamarck_sim::robotBounds;
using lamarck_sim::writePng;

// MuJoCo's default error handler exits after writing MUJOCO_LOG.TXT to the working directory;
// this one only reports. MuJoCo cannot go on after an error, so the program ends here.
void exitOnMujocoError(const char* message) {
  std::cerr << "render: MuJoCo error: " << message << std::endl;
  std::exit(1);
}

void printMujocoWarning(const char* message) { std::cerr << "render: MuJoCo warning: " << message << std::endl; }

struct DataDeleter {
  void operator()(mjData* data) const { mj_deleteData(data); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Comma-separated finite numbers; throws naming `what` and the entry at fault.
std::vector<double> parseNumbers(const std::string& text, const std::string& what) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const char* begin = item.c_str();
    char* end = nullptr;
    const double value = std::strtod(begin, &end);
    while (*end == ' ' || *end == '\t' || *end == '\r') {
      ++end;
    }
    if (end == begin || *end != '\0' || !std::isfinite(value)) {
      throw std::runtime_error(what + ": value " + std::to_string(values.size() + 1) + " (\"" + item +
                               "\") is not a finite number");
    }
    values.push_back(value);
  }
  return values;
}

void checkQposSize(const std::vector<double>& qpos, int nq, const std::string& what) {
  if (static_cast<int>(qpos.size()) != nq) {
    throw std::runtime_error(what + " has " + std::to_string(qpos.size()) + " values, but the model has nq = " +
                             std::to_string(nq) + " (7 for the core's free joint, then one per hinge)");
  }
}

/// The qpos vectors of a CSV file, one a line; blank lines and lines starting with '#' are skipped.
std::vector<std::vector<double>> readQposFile(const std::string& path, int nq) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error("cannot read the qpos file " + path);
  }
  std::vector<std::vector<double>> frames;
  std::string line;
  for (int line_number = 1; std::getline(in, line); ++line_number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    const std::string where = path + " line " + std::to_string(line_number);
    std::vector<double> qpos = parseNumbers(line, where);
    checkQposSize(qpos, nq, where);
    frames.push_back(std::move(qpos));
  }
  if (frames.empty()) {
    throw std::runtime_error("the qpos file " + path + " holds no qpos lines");
  }
  return frames;
}

/// Targets from X1,Y1,X2,Y2,...
std::vector<lamarck::Vec2> parseTargets(const std::string& text) {
  const std::vector<double> numbers = parseNumbers(text, "--targets");
  if (numbers.empty() || numbers.size() % 2 != 0) {
    throw std::runtime_error("--targets needs x,y pairs: X1,Y1,X2,Y2,... (got " + std::to_string(numbers.size()) +
                             " numbers)");
  }
  std::vector<lamarck::Vec2> targets;
  for (std::size_t i = 0; i < numbers.size(); i += 2) {
    targets.push_back(lamarck::Vec2{numbers[i], numbers[i + 1]});
  }
  return targets;
}

std::string toCsv(const std::vector<double>& values) {
  std::ostringstream out;
  out.precision(17);  // enough digits to read back the same doubles
  for (std::size_t i = 0; i < values.size(); ++i) {
    out << (i == 0 ? "" : ",") << values[i];
  }
  return out.str();
}

/// Puts `data` in the simulator's starting pose (lamarck::Simulator does the same): the model's
/// qpos0, the core at the origin and every hinge at 0, raised so that the lowest corner of the
/// robot's boxes touches the ground (or clears the highest ground under it: startHeight).
void setStartingPose(const mjModel* model, mjData* data, const lamarck::EnvironmentConfig& environment) {
  mj_resetData(model, data);
  data->qpos[2] = lamarck::startHeight(model, environment);
}

/// Sets the pose (velocities zero) and computes everything the renderer reads.
void setPose(const mjModel* model, mjData* data, const std::vector<double>& qpos) {
  mj_resetData(model, data);
  std::copy(qpos.begin(), qpos.end(), data->qpos);
  mj_forward(model, data);
}

std::string framePath(const std::string& directory, std::size_t index) {
  std::array<char, 32> name{};
  std::snprintf(name.data(), name.size(), "frame_%05zu.png", index);
  return (std::filesystem::path(directory) / name.data()).string();
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Render a robot file's body with MuJoCo into PNG pictures (offscreen; without a display, run under "
      "xvfb-run -a)"};
  std::string robot_path;
  std::string config_path;  // empty: the default configuration
  std::string out_path;
  std::string qpos_text;
  std::string frames_path;
  std::string out_dir;
  std::string targets_text;
  int width = 640;
  int height = 480;
  double fps = 25.0;
  bool print_qpos = false;
  app.add_option("robot", robot_path, "robot file (YAML: body and brain)")->required();
  CLI::Option* out_option = app.add_option("--out", out_path, "write one picture (PNG) of the starting pose or --qpos");
  app.add_option("--config", config_path, "configuration file (default: config/paper.yaml of lamarck_core)");
  app.add_option("--width", width, "picture width (pixels)")->check(CLI::Range(16, 8192));
  app.add_option("--height", height, "picture height (pixels)")->check(CLI::Range(16, 8192));
  app.add_option("--qpos", qpos_text, "pose of the --out picture: the model's nq qpos values, comma separated")
      ->needs(out_option);
  CLI::Option* frames_option =
      app.add_option("--frames", frames_path, "CSV file, one qpos a line: one picture each, the camera on the core");
  CLI::Option* out_dir_option =
      app.add_option("--out-dir", out_dir, "folder of the --frames pictures (frame_00000.png, ...)");
  frames_option->needs(out_dir_option);
  out_dir_option->needs(frames_option);
  app.add_option("--fps", fps, "frame rate of the --frames pictures (for the video command printed)")
      ->check(CLI::PositiveNumber);
  CLI::Option* targets_option =
      app.add_option("--targets", targets_text, "mark the targets X1,Y1,X2,Y2,... (no value: the config's targets)")
          ->expected(0, 1);
  app.add_flag("--print-qpos", print_qpos, "print the starting qpos as one CSV line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }

  mju_user_error = exitOnMujocoError;
  mju_user_warning = printMujocoWarning;
  try {
    if (out_path.empty() && frames_path.empty() && !print_qpos) {
      throw std::runtime_error(
          "nothing to do: give --out PICTURE.png, --frames QPOS.csv --out-dir DIR or --print-qpos");
    }
    const lamarck::Config config = lamarck::loadConfig(lamarck_conversions::configPathOrDefault(config_path));
    const lamarck::RobotFile robot = lamarck::loadRobotFile(robot_path);
    const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules);
    lamarck::ModelPtr model = lamarck::compileMjcf(
        lamarck::buildMjcf(body, config.robot, config.physics, config.environment), config.environment);
    const int nq = model->nq;
    DataPtr data(mj_makeData(model.get()));
    setStartingPose(model.get(), data.get(), config.environment);
    const std::vector<double> start_qpos(data->qpos, data->qpos + nq);
    if (print_qpos) {
      std::cout << toCsv(start_qpos) << std::endl;
    }
    if (out_path.empty() && frames_path.empty()) {
      return 0;
    }

    // All input is read and checked before the OpenGL context is made.
    std::vector<double> picture_qpos = start_qpos;
    if (!qpos_text.empty()) {
      picture_qpos = parseNumbers(qpos_text, "--qpos");
      checkQposSize(picture_qpos, nq, "--qpos");
    }
    std::vector<std::vector<double>> frames;
    if (!frames_path.empty()) {
      frames = readQposFile(frames_path, nq);
    }
    std::vector<lamarck::Vec2> targets;
    if (targets_option->count() > 0) {
      targets = targets_text.empty() ? config.task.targets : parseTargets(targets_text);
    }
    // The checker lies on the flat plane; a slope or a height field is drawn as MuJoCo has it.
    const bool flat = config.environment.kind == lamarck::EnvironmentKind::kFlat;
    const Ground ground = flat ? findGround(model.get()) : Ground{};

    // The picture looks at the centre of the robot's bounds; the frames look at the core's xy
    // at the height of the first frame's centre, from one distance that fits every frame.
    Point3 picture_lookat{};
    double picture_distance = 0.0;
    if (!out_path.empty()) {
      setPose(model.get(), data.get(), picture_qpos);
      const Bounds bounds = robotBounds(model.get(), data.get());
      picture_lookat = bounds.centre();
      picture_distance = fittingDistance(model.get(), bounds, picture_lookat, width, height);
    }
    std::vector<Point3> frame_lookats;
    double frames_distance = 0.0;
    if (!frames.empty()) {
      for (const std::vector<double>& qpos : frames) {
        setPose(model.get(), data.get(), qpos);
        const Bounds bounds = robotBounds(model.get(), data.get());
        const double height_looked_at = frame_lookats.empty() ? bounds.centre()[2] : frame_lookats.front()[2];
        frame_lookats.push_back(Point3{qpos[0], qpos[1], height_looked_at});
        frames_distance =
            std::max(frames_distance, fittingDistance(model.get(), bounds, frame_lookats.back(), width, height));
      }
      std::filesystem::create_directories(out_dir);
    }

    const auto context_start = std::chrono::steady_clock::now();
    const double farthest = std::max(picture_distance, frames_distance);
    const int max_geoms =
        model->ngeom + model->nsite + checkerTileBound(farthest) + 3 * static_cast<int>(targets.size()) + 1000;
    // The headlight alone would light everything evenly; it fills in beside the sun light.
    for (int c = 0; c < 3; ++c) {
      model->vis.headlight.ambient[c] = 0.25F;
      model->vis.headlight.diffuse[c] = 0.35F;
      model->vis.headlight.specular[c] = 0.1F;
    }
    OffscreenRenderer renderer(model.get(), width, height, max_geoms);
    const double context_seconds = secondsSince(context_start);

    const auto drawPicture = [&](const std::vector<double>& qpos, const Point3& lookat, double distance,
                                 const std::string& path) {
      setPose(model.get(), data.get(), qpos);
      mjvCamera camera = freeCamera(lookat, distance);
      renderer.update(model.get(), data.get(), &camera);
      if (flat) {
        addGroundChecker(renderer.scene(), ground, lookat[0], lookat[1], distance);
      }
      addTargetMarkers(renderer.scene(), targets, config.task.target_tolerance, ground.height);
      addSunLight(renderer.scene(), lookat);
      writePng(path, renderer.draw(), width, height);
    };

    const auto render_start = std::chrono::steady_clock::now();
    nlohmann::json summary;
    summary["robot"] = robot.name;
    summary["nq"] = nq;
    summary["width"] = width;
    summary["height"] = height;
    int pictures = 0;
    if (!out_path.empty()) {
      drawPicture(picture_qpos, picture_lookat, picture_distance, out_path);
      summary["out"] = out_path;
      ++pictures;
    }
    for (std::size_t f = 0; f < frames.size(); ++f) {
      drawPicture(frames[f], frame_lookats[f], frames_distance, framePath(out_dir, f));
      ++pictures;
    }
    if (!frames.empty()) {
      summary["out_dir"] = out_dir;
      summary["frames"] = frames.size();
      summary["fps"] = fps;
      // The pictures are plain PNG files; this is one way to make them a video at --fps.
      std::ostringstream video;
      video << "ffmpeg -framerate " << fps << " -i " << (std::filesystem::path(out_dir) / "frame_%05d.png").string()
            << " -pix_fmt yuv420p video.mp4";
      summary["video_command"] = video.str();
    }
    summary["pictures"] = pictures;
    summary["context_seconds"] = context_seconds;
    summary["seconds_per_picture"] = secondsSince(render_start) / pictures;
    std::cout << summary.dump() << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "render: " << e.what() << std::endl;
    return 1;
  }
}

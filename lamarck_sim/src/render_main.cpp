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
#include <GLFW/glfw3.h>
#include <mujoco/mujoco.h>
#include <png.h>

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
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lamarck_core/body.hpp"
#include "lamarck_core/config.hpp"
#include "lamarck_core/mjcf_builder.hpp"
#include "lamarck_core/robot_file.hpp"
#include "lamarck_core/simulator.hpp"

namespace {

using Point3 = std::array<double, 3>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The camera: elevated, on the diagonal behind and left of the robot's +x front, so that the
// default targets (towards -y) lie ahead of it.
constexpr double kCameraAzimuth = -45.0;    // degrees
constexpr double kCameraElevation = -30.0;  // degrees, negative: looking down
constexpr double kFramingMargin = 1.1;      // room around the robot

// The ground checker, drawn as decoration over the plane's own colour out to kCheckerReach
// camera distances from the point looked at.
constexpr double kTileSide = 0.25;  // m
constexpr double kTileHalfHeight = 0.001;
constexpr double kCheckerReach = 4.0;
constexpr float kTileRgba[4] = {0.62F, 0.72F, 0.62F, 1.0F};

// Target markers: a translucent square as large as the zone that counts as reached, and a pole
// with a ball on top so that a target far from the camera still shows.
constexpr double kMarkerPoleHeight = 0.2;  // m
constexpr double kMarkerPoleRadius = 0.006;
constexpr double kMarkerBallRadius = 0.025;
// Blue, a colour no module has.
constexpr float kMarkerZoneRgba[4] = {0.15F, 0.35F, 0.95F, 0.45F};
constexpr float kMarkerRgba[4] = {0.15F, 0.35F, 0.95F, 1.0F};

// The background where nothing was drawn: a sky from kSkyTop (top row) to kSkyHorizon.
constexpr float kSkyTop[3] = {0.45F, 0.62F, 0.85F};
constexpr float kSkyHorizon[3] = {0.85F, 0.9F, 0.96F};

constexpr mjtNum kIdentityMatrix[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

// MuJoCo's default error handler exits after writing MUJOCO_LOG.TXT to the working directory;
// this one only reports. MuJoCo cannot go on after an error, so the program ends here.
void exitOnMujocoError(const char* message) {
  std::cerr << "render: MuJoCo error: " << message << std::endl;
  std::exit(1);
}

void printMujocoWarning(const char* message) { std::cerr << "render: MuJoCo warning: " << message << std::endl; }

// GLFW reports errors through a callback; the last one goes into the exception thrown.
std::string& lastGlfwError() {
  static std::string message = "no GLFW error reported";
  return message;
}

void recordGlfwError(int code, const char* description) {
  lastGlfwError() = std::string(description) + " (GLFW error " + std::to_string(code) + ")";
}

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
/// robot's boxes touches the ground.
void setStartingPose(const mjModel* model, mjData* data) {
  mj_resetData(model, data);
  data->qpos[2] = lamarck::dropHeight(model);
}

/// Sets the pose (velocities zero) and computes everything the renderer reads.
void setPose(const mjModel* model, mjData* data, const std::vector<double>& qpos) {
  mj_resetData(model, data);
  std::copy(qpos.begin(), qpos.end(), data->qpos);
  mj_forward(model, data);
}

/// Axis-aligned box around the robot.
struct Bounds {
  Point3 low{kInfinity, kInfinity, kInfinity};
  Point3 high{-kInfinity, -kInfinity, -kInfinity};

  Point3 centre() const { return {0.5 * (low[0] + high[0]), 0.5 * (low[1] + high[1]), 0.5 * (low[2] + high[2])}; }

  /// Radius of the smallest sphere about `point` that holds the box.
  double radiusAbout(const Point3& point) const {
    double squares = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double reach = std::max(std::fabs(low[i] - point[i]), std::fabs(high[i] - point[i]));
      squares += reach * reach;
    }
    return std::sqrt(squares);
  }
};

/// Bounds of every geom outside the world body (so all but the ground), in the current pose.
Bounds robotBounds(const mjModel* model, const mjData* data) {
  Bounds bounds;
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] == 0) {
      continue;
    }
    const mjtNum* axes = data->geom_xmat + 9 * static_cast<std::ptrdiff_t>(g);
    const mjtNum* half = model->geom_size + 3 * static_cast<std::ptrdiff_t>(g);
    for (int i = 0; i < 3; ++i) {
      // A box reaches sum_j |R_ij| h_j along world axis i; other shapes their bounding sphere.
      const mjtNum* row = axes + 3 * i;
      const double box_reach = std::fabs(row[0]) * half[0] + std::fabs(row[1]) * half[1] + std::fabs(row[2]) * half[2];
      const double reach = model->geom_type[g] == mjGEOM_BOX ? box_reach : model->geom_rbound[g];
      const double centre = data->geom_xpos[3 * g + i];
      bounds.low[i] = std::min(bounds.low[i], centre - reach);
      bounds.high[i] = std::max(bounds.high[i], centre + reach);
    }
  }
  return bounds;
}

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Smallest camera distance (times a margin) at which every corner of `bounds` is inside both
/// fields of view of the free camera looking at `lookat`. MuJoCo places the camera at
/// lookat - distance * forward, with forward and up set by the azimuth and elevation.
double fittingDistance(const mjModel* model, const Bounds& bounds, const Point3& lookat, int width, int height) {
  const double azimuth = kCameraAzimuth * mjPI / 180.0;
  const double elevation = kCameraElevation * mjPI / 180.0;
  const Point3 forward{std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                       std::sin(elevation)};
  const Point3 up{-std::sin(elevation) * std::cos(azimuth), -std::sin(elevation) * std::sin(azimuth),
                  std::cos(elevation)};
  const Point3 right{forward[1] * up[2] - forward[2] * up[1], forward[2] * up[0] - forward[0] * up[2],
                     forward[0] * up[1] - forward[1] * up[0]};
  const double tan_half_fovy = std::tan(0.5 * model->vis.global.fovy * mjPI / 180.0);
  const double tan_half_fovx = tan_half_fovy * width / height;
  double distance = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    Point3 offset{};
    for (int i = 0; i < 3; ++i) {
      offset[i] = (((corner >> i) & 1) != 0 ? bounds.high[i] : bounds.low[i]) - lookat[i];
    }
    // In view when the sideways offset is at most tan(half fov) times the depth from the camera.
    const double depth_beyond_lookat = dot(offset, forward);
    distance = std::max({distance, std::fabs(dot(offset, right)) / tan_half_fovx - depth_beyond_lookat,
                         std::fabs(dot(offset, up)) / tan_half_fovy - depth_beyond_lookat});
  }
  // Never inside the robot's bounding sphere, whatever the field of view.
  return std::max(kFramingMargin * distance, 1.5 * bounds.radiusAbout(lookat));
}

mjvCamera freeCamera(const Point3& lookat, double distance) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  std::copy(lookat.begin(), lookat.end(), camera.lookat);
  camera.distance = distance;
  camera.azimuth = kCameraAzimuth;
  camera.elevation = kCameraElevation;
  return camera;
}

/// The ground plane's rectangle (the MJCF's geom "ground").
struct Ground {
  double centre_x = 0.0;
  double centre_y = 0.0;
  double half_x = 0.0;
  double half_y = 0.0;
  double height = 0.0;
};

Ground findGround(const mjModel* model) {
  const int id = mj_name2id(model, mjOBJ_GEOM, "ground");
  if (id < 0 || model->geom_type[id] != mjGEOM_PLANE) {
    throw std::runtime_error("the model has no ground plane named \"ground\"");
  }
  const mjtNum* position = model->geom_pos + 3 * static_cast<std::ptrdiff_t>(id);
  const mjtNum* size = model->geom_size + 3 * static_cast<std::ptrdiff_t>(id);
  return Ground{position[0], position[1], size[0], size[1], position[2]};
}

/// Appends one decorative geom to the scene; false when the scene is full.
bool addDecoration(mjvScene* scene, int type, const Point3& size, const Point3& position, const float rgba[4]) {
  if (scene->ngeom >= scene->maxgeom) {
    return false;
  }
  mjvGeom* geom = scene->geoms + scene->ngeom;
  mjv_initGeom(geom, type, size.data(), position.data(), kIdentityMatrix, rgba);
  geom->category = mjCAT_DECOR;
  ++scene->ngeom;
  return true;
}

/// The largest number of checker tiles addGroundChecker draws at this camera distance.
int checkerTileBound(double distance) {
  const int per_side = static_cast<int>(std::ceil(2.0 * kCheckerReach * distance / kTileSide)) + 2;
  return per_side * per_side / 2 + per_side;
}

/// Darker tiles in a checker pattern fixed to the world (so that motion shows when the camera
/// follows the robot), around (x, y) and inside the plane. Only decoration: the ground geom,
/// and so the simulated model, stay as they are.
void addGroundChecker(mjvScene* scene, const Ground& ground, double x, double y, double distance) {
  const double reach = kCheckerReach * distance;
  const double west = std::max(x - reach, ground.centre_x - ground.half_x);
  const double east = std::min(x + reach, ground.centre_x + ground.half_x);
  const double south = std::max(y - reach, ground.centre_y - ground.half_y);
  const double north = std::min(y + reach, ground.centre_y + ground.half_y);
  const auto first_column = static_cast<int>(std::floor(west / kTileSide));
  const auto last_column = static_cast<int>(std::ceil(east / kTileSide));
  const auto first_row = static_cast<int>(std::floor(south / kTileSide));
  const auto last_row = static_cast<int>(std::ceil(north / kTileSide));
  for (int column = first_column; column < last_column; ++column) {
    for (int row = first_row; row < last_row; ++row) {
      if (((column + row) & 1) != 0) {
        continue;
      }
      // The tile, clipped to the region.
      const double tile_west = std::max(west, column * kTileSide);
      const double tile_east = std::min(east, (column + 1) * kTileSide);
      const double tile_south = std::max(south, row * kTileSide);
      const double tile_north = std::min(north, (row + 1) * kTileSide);
      if (tile_east <= tile_west || tile_north <= tile_south) {
        continue;
      }
      const Point3 size{0.5 * (tile_east - tile_west), 0.5 * (tile_north - tile_south), kTileHalfHeight};
      const Point3 centre{0.5 * (tile_west + tile_east), 0.5 * (tile_south + tile_north), ground.height};
      if (!addDecoration(scene, mjGEOM_BOX, size, centre, kTileRgba)) {
        return;
      }
    }
  }
}

/// Each target as a translucent square of half side `tolerance` (the zone that counts as
/// reached) and a pole with a ball on top.
void addTargetMarkers(mjvScene* scene, const std::vector<lamarck::Vec2>& targets, double tolerance,
                      double ground_height) {
  for (const lamarck::Vec2& target : targets) {
    const double zone_height = ground_height + 2.0 * kTileHalfHeight;
    addDecoration(scene, mjGEOM_BOX, {tolerance, tolerance, kTileHalfHeight}, {target.x, target.y, zone_height},
                  kMarkerZoneRgba);
    addDecoration(scene, mjGEOM_CYLINDER, {kMarkerPoleRadius, 0.5 * kMarkerPoleHeight, 0.0},
                  {target.x, target.y, ground_height + 0.5 * kMarkerPoleHeight}, kMarkerRgba);
    addDecoration(scene, mjGEOM_SPHERE, {kMarkerBallRadius, kMarkerBallRadius, kMarkerBallRadius},
                  {target.x, target.y, ground_height + kMarkerPoleHeight}, kMarkerRgba);
  }
}

/// A directional light from high up on one side, so that the faces of a box differ in shade.
/// It casts no shadows: with Mesa's software renderer MuJoCo's shadow map streaks the boxes.
void addSunLight(mjvScene* scene, const Point3& lookat) {
  if (scene->nlight >= mjMAXLIGHT) {
    return;
  }
  mjvLight& light = scene->lights[scene->nlight++];
  light = mjvLight{};
  const std::array<double, 3> direction{0.3, 0.5, -1.0};
  const double length = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] + 1.0);
  for (int i = 0; i < 3; ++i) {
    light.dir[i] = static_cast<float>(direction[i] / length);
    light.pos[i] = static_cast<float>(lookat[i] - direction[i] / length);
    light.ambient[i] = 0.1F;
    light.diffuse[i] = 0.6F;
    light.specular[i] = 0.2F;
  }
  light.attenuation[0] = 1.0F;
  light.cutoff = 45.0F;
  light.exponent = 10.0F;
  light.directional = 1;
  light.castshadow = 0;
}

/// GLFW with one hidden window, whose OpenGL context is current while this object lives.
class HiddenGlWindow {
 public:
  HiddenGlWindow() {
    glfwSetErrorCallback(recordGlfwError);
    if (glfwInit() != GLFW_TRUE) {
      throw std::runtime_error("cannot start GLFW for an OpenGL context: " + lastGlfwError() + displayHint());
    }
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    window_ = glfwCreateWindow(64, 64, "lamarck render", nullptr, nullptr);
    if (window_ == nullptr) {
      const std::string error = lastGlfwError();
      glfwTerminate();
      throw std::runtime_error("cannot create an OpenGL context: " + error + displayHint());
    }
    glfwMakeContextCurrent(window_);
  }
  ~HiddenGlWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  HiddenGlWindow(const HiddenGlWindow&) = delete;
  HiddenGlWindow& operator=(const HiddenGlWindow&) = delete;

 private:
  static std::string displayHint() {
    return std::getenv("DISPLAY") == nullptr ? ". DISPLAY is not set: without a display, run under `xvfb-run -a`" : "";
  }

  GLFWwindow* window_ = nullptr;
};

/// MuJoCo's scene and rendering context, drawing into an offscreen buffer of the picture's size.
class OffscreenRenderer {
 public:
  /// Sets the model's offscreen size (a visual setting only) before making the context.
  OffscreenRenderer(mjModel* model, int width, int height, int max_geoms)
      : width_(width), height_(height), rgb_(3 * static_cast<std::size_t>(width) * height), depth_(rgb_.size() / 3) {
    model->vis.global.offwidth = width;
    model->vis.global.offheight = height;
    mjv_defaultOption(&option_);
    for (mjtByte& shown : option_.sitegroup) {
      shown = 0;  // the module sites are frames for tf, not parts of the robot
    }
    mjv_defaultScene(&scene_);
    mjv_makeScene(model, &scene_, max_geoms);
    mjr_defaultContext(&context_);
    mjr_makeContext(model, &context_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
    if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width || context_.offHeight < height) {
      mjr_freeContext(&context_);
      mjv_freeScene(&scene_);
      throw std::runtime_error("the OpenGL context has no offscreen buffer of " + std::to_string(width) + " x " +
                               std::to_string(height) + " pixels");
    }
  }
  ~OffscreenRenderer() {
    mjr_freeContext(&context_);
    mjv_freeScene(&scene_);
  }
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Makes the scene of the current state; decorations may be added to scene() after this.
  void update(const mjModel* model, mjData* data, mjvCamera* camera) {
    mjv_updateScene(model, data, &option_, nullptr, camera, mjCAT_ALL, &scene_);
  }
  mjvScene* scene() { return &scene_; }

  /// Renders the scene and returns its RGB pixels, bottom row first (as OpenGL reads them).
  const std::vector<unsigned char>& draw() {
    const mjrRect viewport{0, 0, width_, height_};
    mjr_render(viewport, &scene_, &context_);
    mjr_readPixels(rgb_.data(), depth_.data(), viewport, &context_);
    paintSky();
    return rgb_;
  }

 private:
  /// MuJoCo clears to black; where nothing was drawn (depth at the far plane), paint a sky
  /// that lightens towards the bottom of the picture.
  void paintSky() {
    for (int row = 0; row < height_; ++row) {
      const float up = height_ > 1 ? static_cast<float>(row) / static_cast<float>(height_ - 1) : 1.0F;
      std::array<unsigned char, 3> sky{};
      for (int c = 0; c < 3; ++c) {
        sky[c] =
            static_cast<unsigned char>(std::lround(255.0F * (kSkyHorizon[c] + up * (kSkyTop[c] - kSkyHorizon[c]))));
      }
      for (int column = 0; column < width_; ++column) {
        const std::size_t pixel = static_cast<std::size_t>(row) * width_ + column;
        if (depth_[pixel] >= 1.0F) {
          std::copy(sky.begin(), sky.end(), rgb_.begin() + 3 * static_cast<std::ptrdiff_t>(pixel));
        }
      }
    }
  }

  HiddenGlWindow window_;  // first: the context must exist before MuJoCo's and outlive it
  int width_;
  int height_;
  mjvOption option_{};
  mjvScene scene_{};
  mjrContext context_{};
  std::vector<unsigned char> rgb_;
  std::vector<float> depth_;
};

/// Writes RGB pixels stored bottom row first as a PNG file (top row first).
void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  // A negative row stride tells libpng that the first row in memory is the bottom one.
  const png_int_32 row_stride = -3 * width;
  if (png_image_write_to_file(&image, path.c_str(), 0, rgb.data(), row_stride, nullptr) == 0) {
    throw std::runtime_error("cannot write " + path + ": " + image.message);
  }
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
  std::string config_path = LAMARCK_DEFAULT_CONFIG;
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
  app.add_option("--config", config_path, "configuration file");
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
    const lamarck::Config config = lamarck::loadConfig(config_path);
    const lamarck::RobotFile robot = lamarck::loadRobotFile(robot_path);
    const lamarck::Body body = lamarck::Body::fromSpecs(robot.modules, config.robot.max_modules);
    lamarck::ModelPtr model = lamarck::compileMjcf(lamarck::buildMjcf(body, config.robot, config.physics));
    const int nq = model->nq;
    DataPtr data(mj_makeData(model.get()));
    setStartingPose(model.get(), data.get());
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
    const Ground ground = findGround(model.get());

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
      addGroundChecker(renderer.scene(), ground, lookat[0], lookat[1], distance);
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

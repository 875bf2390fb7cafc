#include "lamarck_sim/render_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace lamarck_sim {

namespace {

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

constexpr mjtNum kIdentityMatrix[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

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

}  // namespace

double Bounds::radiusAbout(const Point3& point) const {
  double squares = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double reach = std::max(std::fabs(low[i] - point[i]), std::fabs(high[i] - point[i]));
    squares += reach * reach;
  }
  return std::sqrt(squares);
}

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

Ground findGround(const mjModel* model) {
  const int id = mj_name2id(model, mjOBJ_GEOM, "ground");
  if (id < 0 || model->geom_type[id] != mjGEOM_PLANE) {
    throw std::runtime_error("the model has no ground plane named \"ground\"");
  }
  const mjtNum* position = model->geom_pos + 3 * static_cast<std::ptrdiff_t>(id);
  const mjtNum* size = model->geom_size + 3 * static_cast<std::ptrdiff_t>(id);
  return Ground{position[0], position[1], size[0], size[1], position[2]};
}

int checkerTileBound(double distance) {
  const int per_side = static_cast<int>(std::ceil(2.0 * kCheckerReach * distance / kTileSide)) + 2;
  return per_side * per_side / 2 + per_side;
}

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

}  // namespace lamarck_sim

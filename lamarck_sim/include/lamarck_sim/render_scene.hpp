// Composing a render picture: the robot's bounds and the free camera at a distance that fits
// them, and the decorations added to MuJoCo's scene (the ground checker, the target markers and
// a sun light). The simulated model itself is left as it is.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <limits>
#include <vector>

#include "lamarck_core/config.hpp"

namespace lamarck_sim {

using Point3 = std::array<double, 3>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Axis-aligned box around the robot.
struct Bounds {
  Point3 low{kInfinity, kInfinity, kInfinity};
  Point3 high{-kInfinity, -kInfinity, -kInfinity};

  Point3 centre() const { return {0.5 * (low[0] + high[0]), 0.5 * (low[1] + high[1]), 0.5 * (low[2] + high[2])}; }

  /// Radius of the smallest sphere about `point` that holds the box.
  double radiusAbout(const Point3& point) const;
};

/// Bounds of every geom outside the world body (so all but the ground), in the current pose.
Bounds robotBounds(const mjModel* model, const mjData* data);

/// Smallest camera distance (times a margin) at which every corner of `bounds` is inside both
/// fields of view of the free camera looking at `lookat`. MuJoCo places the camera at
/// lookat - distance * forward, with forward and up set by the azimuth and elevation.
double fittingDistance(const mjModel* model, const Bounds& bounds, const Point3& lookat, int width, int height);

mjvCamera freeCamera(const Point3& lookat, double distance);

/// The ground plane's rectangle (the MJCF's geom "ground").
struct Ground {
  double centre_x = 0.0;
  double centre_y = 0.0;
  double half_x = 0.0;
  double half_y = 0.0;
  double height = 0.0;
};

Ground findGround(const mjModel* model);

/// The largest number of checker tiles addGroundChecker draws at this camera distance.
int checkerTileBound(double distance);

/// Darker tiles in a checker pattern fixed to the world (so that motion shows when the camera
/// follows the robot), around (x, y) and inside the plane. Only decoration: the ground geom,
/// and so the simulated model, stay as they are.
void addGroundChecker(mjvScene* scene, const Ground& ground, double x, double y, double distance);

/// Each target as a translucent square of half side `tolerance` (the zone that counts as
/// reached) and a pole with a ball on top.
void addTargetMarkers(mjvScene* scene, const std::vector<lamarck::Vec2>& targets, double tolerance,
                      double ground_height);

/// A directional light from high up on one side, so that the faces of a box differ in shade.
/// It casts no shadows: with Mesa's software renderer MuJoCo's shadow map streaks the boxes.
void addSunLight(mjvScene* scene, const Point3& lookat);

}  // namespace lamarck_sim

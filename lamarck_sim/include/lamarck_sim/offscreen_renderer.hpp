// The render command's drawing machinery: an OpenGL context from a hidden GLFW window, MuJoCo's
// scene and rendering context drawing into an offscreen buffer (with a sky where nothing was
// drawn), and PNG output of the pixels.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

struct GLFWwindow;

namespace lamarck_sim {

/// GLFW with one hidden window, whose OpenGL context is current while this object lives.
class HiddenGlWindow {
 public:
  HiddenGlWindow();
  ~HiddenGlWindow();
  HiddenGlWindow(const HiddenGlWindow&) = delete;
  HiddenGlWindow& operator=(const HiddenGlWindow&) = delete;

 private:
  static std::string displayHint();

  GLFWwindow* window_ = nullptr;
};

/// MuJoCo's scene and rendering context, drawing into an offscreen buffer of the picture's size.
class OffscreenRenderer {
 public:
  /// Sets the model's offscreen size (a visual setting only) before making the context.
  OffscreenRenderer(mjModel* model, int width, int height, int max_geoms);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Makes the scene of the current state; decorations may be added to scene() after this.
  void update(const mjModel* model, mjData* data, mjvCamera* camera);
  mjvScene* scene() { return &scene_; }

  /// Renders the scene and returns its RGB pixels, bottom row first (as OpenGL reads them).
  const std::vector<unsigned char>& draw();

 private:
  /// MuJoCo clears to black; where nothing was drawn (depth at the far plane), paint a sky
  /// that lightens towards the bottom of the picture.
  void paintSky();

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
void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace lamarck_sim

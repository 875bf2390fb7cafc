#include "lamarck_sim/offscreen_renderer.hpp"

#include <GLFW/glfw3.h>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace lamarck_sim {

namespace {

// The background where nothing was drawn: a sky from kSkyTop (top row) to kSkyHorizon.
constexpr float kSkyTop[3] = {0.45F, 0.62F, 0.85F};
constexpr float kSkyHorizon[3] = {0.85F, 0.9F, 0.96F};

// GLFW reports errors through a callback; the last one goes into the exception thrown.
std::string& lastGlfwError() {
  static std::string message = "no GLFW error reported";
  return message;
}

void recordGlfwError(int code, const char* description) {
  lastGlfwError() = std::string(description) + " (GLFW error " + std::to_string(code) + ")";
}

}  // namespace

HiddenGlWindow::HiddenGlWindow() {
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

HiddenGlWindow::~HiddenGlWindow() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::string HiddenGlWindow::displayHint() {
  return std::getenv("DISPLAY") == nullptr ? ". DISPLAY is not set: without a display, run under `xvfb-run -a`" : "";
}

OffscreenRenderer::OffscreenRenderer(mjModel* model, int width, int height, int max_geoms)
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

OffscreenRenderer::~OffscreenRenderer() {
  mjr_freeContext(&context_);
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::update(const mjModel* model, mjData* data, mjvCamera* camera) {
  mjv_updateScene(model, data, &option_, nullptr, camera, mjCAT_ALL, &scene_);
}

const std::vector<unsigned char>& OffscreenRenderer::draw() {
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  mjr_readPixels(rgb_.data(), depth_.data(), viewport, &context_);
  paintSky();
  return rgb_;
}

void OffscreenRenderer::paintSky() {
  for (int row = 0; row < height_; ++row) {
    const float up = height_ > 1 ? static_cast<float>(row) / static_cast<float>(height_ - 1) : 1.0F;
    std::array<unsigned char, 3> sky{};
    for (int c = 0; c < 3; ++c) {
      sky[c] = static_cast<unsigned char>(std::lround(255.0F * (kSkyHorizon[c] + up * (kSkyTop[c] - kSkyHorizon[c]))));
    }
    for (int column = 0; column < width_; ++column) {
      const std::size_t pixel = static_cast<std::size_t>(row) * width_ + column;
      if (depth_[pixel] >= 1.0F) {
        std::copy(sky.begin(), sky.end(), rgb_.begin() + 3 * static_cast<std::ptrdiff_t>(pixel));
      }
    }
  }
}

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

}  // namespace lamarck_sim

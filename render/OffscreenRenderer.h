#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

class SoNode;

namespace evograsp::render {

// How to look at a scene. The camera is fitted to the bounding box of `fit` (the whole scene
// when null) from `view_direction`, so callers say where to look from, not how far.
struct RenderOptions {
  int width = 800;
  int height = 600;
  Eigen::Vector3d view_direction{1.0, -1.3, 0.9};  // from the scene's centre toward the camera
  Eigen::Vector3d up{0.0, 0.0, 1.0};               // what should point up in the image
  Eigen::Vector3f background{0.93f, 0.93f, 0.93f};
  SoNode* fit = nullptr;
  double vertical_fov_deg = 35.0;
  // Fraction of the image the fitted box may fill; the rest is margin.
  double fill = 0.9;
  // Rendered at this many times the size and averaged down: OSMesa has no multisampling.
  int supersample = 2;
};

// Renders `scene` headless through OSMesa (no X display needed), adding its own perspective
// camera and lights. `rgba` receives width × height × 4 bytes, rows top-down. False with a
// message when the options are bad or no GL context could be made; never throws for that.
bool renderToRgba(SoNode* scene, const RenderOptions& options, std::vector<std::uint8_t>& rgba,
                  std::string& error);

bool renderToPng(SoNode* scene, const RenderOptions& options, const std::string& path,
                 std::string& error);
bool renderToPng(SoNode* scene, int width, int height, const std::string& path, std::string& error);

}  // namespace evograsp::render

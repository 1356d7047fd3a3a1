// The population as a user sees it: among a hundred blue arrows the two elitists stay visible,
// red, even where the object would hide them.
#include <gtest/gtest.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdlib>

#include "core/io/HandLoader.h"
#include "core/io/ResourceLocator.h"
#include "core/search/SearchSpace.h"
#include "render/GraspScene.h"
#include "render/OffscreenRenderer.h"

namespace evograsp {
namespace {

// An opaque wooden box of side 120 mm centred on the origin.
ObjectModel woodenBox() {
  ObjectModel box;
  box.name = "box";
  box.material.name = "wood";
  for (int i = 0; i < 8; ++i)
    box.mesh.vertices.emplace_back(i & 1 ? 60 : -60, i & 2 ? 60 : -60, i & 4 ? 60 : -60);
  const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                            {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) box.mesh.triangles.emplace_back(f[0], f[1], f[2]);
  box.max_radius = 60 * std::sqrt(3.0);
  return box;
}

// Arrows on a ring 250 mm out, pointing at the box, with one approach frame's z-axis each.
Eigen::Isometry3d lookingAtTheOrigin(double angle, double height) {
  const Eigen::Vector3d at(250 * std::cos(angle), 250 * std::sin(angle), height);
  const Eigen::Vector3d z = -at.normalized();
  const Eigen::Vector3d x = z.unitOrthogonal();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = z.cross(x);
  X.linear().col(2) = z;
  X.translation() = at;
  return X;
}

int redPixels(const std::vector<std::uint8_t>& rgba) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4)
    if (rgba[i] > 150 && rgba[i + 1] < 90 && rgba[i + 2] < 90) ++n;
  return n;
}

TEST(PopulationRender, ElitistsAreRedAndVisibleAmongAHundredArrowsInsideTheObject) {
  unsetenv("DISPLAY");
  const HandModel hand = io::loadHand(io::ResourceLocator::fromEnvironment().hand("barrett"));
  render::GraspScene scene(hand, woodenBox());
  std::vector<Eigen::Isometry3d> frames;
  for (int i = 0; i < 100; ++i)
    frames.push_back(lookingAtTheOrigin(2 * EIGEN_PI * i / 100, 80 * std::sin(0.37 * i)));
  // The two elitists lie wholly inside the box, along +x (the enlarged arrow is ~100 mm long):
  // only drawn over everything can they be seen.
  for (int k = 0; k < 2; ++k) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    X.translation() = Eigen::Vector3d(-50, -20 + 40 * k, 0);
    frames.push_back(X);
  }
  render::RenderOptions options;
  options.width = 400;
  options.height = 300;
  std::vector<std::uint8_t> rgba;
  std::string error;

  scene.setPopulation(frames, {});
  ASSERT_TRUE(render::renderToRgba(scene.root(), options, rgba, error)) << error;
  const int without = redPixels(rgba);
  scene.setPopulation(frames, {100, 101});
  EXPECT_EQ(scene.arrowCount(), 102);
  EXPECT_EQ(scene.redArrowCount(), 2);
  ASSERT_TRUE(render::renderToRgba(scene.root(), options, rgba, error)) << error;
  const int with = redPixels(rgba);
  if (const char* png = std::getenv("EVOGRASP_POPULATION_PNG"))
    render::renderToPng(scene.root(), options, png, error);
  EXPECT_LT(without, 20);
  EXPECT_GT(with, without + 150) << "red pixels: " << with << " (none marked: " << without << ")";
}

}  // namespace
}  // namespace evograsp

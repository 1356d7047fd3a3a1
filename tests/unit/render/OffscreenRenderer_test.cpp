// Headless rendering through OSMesa: runs with no X display at all.
#include "render/OffscreenRenderer.h"

#include <gtest/gtest.h>

#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoCube.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoTranslation.h>
#include <cstdlib>

#include "render/CoinInit.h"
#include "support/TempDir.h"
#include "unit/render/PngDecode.h"

namespace evograsp {
namespace {

// A red cube of side `size` mm centred at `centre`; the caller unrefs it.
SoSeparator* redCube(float size, const SbVec3f& centre = SbVec3f(0, 0, 0)) {
  render::initCoin();
  auto* root = new SoSeparator;
  root->ref();
  auto* at = new SoTranslation;
  at->translation = centre;
  root->addChild(at);
  auto* colour = new SoBaseColor;
  colour->rgb.setValue(0.9f, 0.1f, 0.1f);
  root->addChild(colour);
  auto* cube = new SoCube;
  cube->width = cube->height = cube->depth = size;
  root->addChild(cube);
  return root;
}

class OffscreenRenderer : public ::testing::Test {
 protected:
  // Headless means headless: a display in the environment must not be what makes this work.
  void SetUp() override {
    unsetenv("DISPLAY");
    unsetenv("XAUTHORITY");
  }
};

TEST_F(OffscreenRenderer, DrawsTheSceneCentredOnTheBackground) {
  SoSeparator* scene = redCube(50, SbVec3f(500, 300, -200));  // far from the origin
  render::RenderOptions options;
  options.width = 160;
  options.height = 120;
  std::vector<std::uint8_t> rgba;
  std::string error;
  ASSERT_TRUE(render::renderToRgba(scene, options, rgba, error)) << error;
  ASSERT_EQ(rgba.size(), 160u * 120u * 4u);
  // Corners are background; the cube fills the middle and is reddish there.
  const auto pixel = [&](int x, int y) { return rgba.data() + (y * 160 + x) * 4; };
  EXPECT_NEAR(pixel(0, 0)[0], 237, 2);
  EXPECT_NEAR(pixel(159, 119)[1], 237, 2);
  EXPECT_GT(pixel(80, 60)[0], 2 * pixel(80, 60)[1]);
  // Framing: the cube's extent is centred and fills most of the smaller side.
  int x0 = 160, x1 = -1, y0 = 120, y1 = -1;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x)
      if (pixel(x, y)[0] > pixel(x, y)[1] + 40) {
        x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
      }
  EXPECT_NEAR(0.5 * (x0 + x1), 80, 4);
  EXPECT_NEAR(0.5 * (y0 + y1), 60, 4);
  EXPECT_GT(y1 - y0, 0.75 * 120);
  EXPECT_LE(y1 - y0, 0.95 * 120);
  // The caller's reference is left as it was.
  EXPECT_EQ(scene->getRefCount(), 1);
  scene->unref();
}

TEST_F(OffscreenRenderer, WritesAPngAndReportsBadRequests) {
  SoSeparator* scene = redCube(10);
  const test::TempDir dir;
  const std::string path = (dir.path() / "cube.png").string();
  std::string error;
  ASSERT_TRUE(render::renderToPng(scene, 64, 48, path, error)) << error;
  const auto png = test::readPngFile(path);
  ASSERT_EQ(png.error, "");
  EXPECT_EQ(png.width, 64);
  EXPECT_EQ(png.height, 48);
  EXPECT_GT(png.foregroundFraction(), 0.1);

  EXPECT_FALSE(render::renderToPng(scene, 0, 48, path, error));
  EXPECT_NE(error.find("0x48"), std::string::npos) << error;
  EXPECT_FALSE(render::renderToPng(nullptr, 64, 48, path, error));
  const std::string nowhere = (dir.path() / "no" / "such" / "dir.png").string();
  EXPECT_FALSE(render::renderToPng(scene, 64, 48, nowhere, error));
  EXPECT_NE(error.find(nowhere), std::string::npos) << error;
  scene->unref();
}

}  // namespace
}  // namespace evograsp

// PngWriter against an independent decoder: bytes in, same bytes out, and honest errors.
#include "render/PngWriter.h"

#include <gtest/gtest.h>

#include "support/TempDir.h"
#include "unit/render/PngDecode.h"

namespace evograsp {
namespace {

std::vector<std::uint8_t> gradient(int w, int h) {
  std::vector<std::uint8_t> rgba;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      rgba.insert(rgba.end(),
                  {static_cast<std::uint8_t>(37 * x), static_cast<std::uint8_t>(91 * y),
                   static_cast<std::uint8_t>(x * y), static_cast<std::uint8_t>(255 - x)});
  return rgba;
}

TEST(PngWriter, RoundTripsEveryByte) {
  const auto rgba = gradient(7, 5);
  const auto decoded = test::decodePng(render::encodePng(7, 5, rgba));
  ASSERT_EQ(decoded.error, "");
  EXPECT_EQ(decoded.width, 7);
  EXPECT_EQ(decoded.height, 5);
  EXPECT_EQ(decoded.rgba, rgba);
}

TEST(PngWriter, FlatImagesCompress) {
  const std::vector<std::uint8_t> grey(640 * 480 * 4, 200);
  EXPECT_LT(render::encodePng(640, 480, grey).size(), 5000u);
}

TEST(PngWriter, RefusesInconsistentSizes) {
  EXPECT_TRUE(render::encodePng(4, 4, std::vector<std::uint8_t>(10)).empty());
  EXPECT_TRUE(render::encodePng(0, 4, {}).empty());
  std::string error;
  EXPECT_FALSE(render::writePng("/tmp/never.png", 4, 4, std::vector<std::uint8_t>(10), error));
  EXPECT_NE(error.find("4x4"), std::string::npos) << error;
}

TEST(PngWriter, WritesAFileOrSaysWhyNot) {
  const test::TempDir dir;
  const std::string path = (dir.path() / "g.png").string();
  std::string error;
  ASSERT_TRUE(render::writePng(path, 7, 5, gradient(7, 5), error)) << error;
  EXPECT_EQ(test::readPngFile(path).rgba, gradient(7, 5));

  const std::string nowhere = (dir.path() / "missing" / "g.png").string();
  EXPECT_FALSE(render::writePng(nowhere, 7, 5, gradient(7, 5), error));
  EXPECT_NE(error.find(nowhere), std::string::npos) << error;
}

}  // namespace
}  // namespace evograsp

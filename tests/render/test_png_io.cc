// PNG files: colour round trip, the depth-in-millimetres convention, and clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/common/error.h"
#include "render/png_io.h"

namespace graspsim::render {
namespace {

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "graspsim_test_png_io";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

TEST(PngIo, ColourRoundTripIsExactAndKeepsChannelOrder) {
  ImageRGB8 image(7, 5);
  for (int v = 0; v < 5; ++v)
    for (int u = 0; u < 7; ++u) image.at(u, v) = Rgb8{static_cast<std::uint8_t>(30 * u), static_cast<std::uint8_t>(40 * v), 200};
  image.at(0, 0) = Rgb8{255, 0, 0};  // pure red must stay red (OpenCV is BGR inside)
  const std::string path = tempPath("colour.png");
  writePng(path, image);
  const ImageRGB8 back = readPng(path);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 5);
  EXPECT_EQ(back.data, image.data);
  EXPECT_EQ(back.at(0, 0), (Rgb8{255, 0, 0}));
  // The in-memory encoding is a PNG (signature) of the same pixels.
  const auto bytes = encodePng(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_EQ(bytes[2], 'N');
  EXPECT_EQ(bytes[3], 'G');
}

TEST(PngIo, DepthIsSixteenBitMillimetresWithZeroForNothing) {
  EXPECT_EQ(depthToMillimetres(0.9204f), 920);
  EXPECT_EQ(depthToMillimetres(0.9206f), 921);
  EXPECT_EQ(depthToMillimetres(kNoDepth), 0);
  EXPECT_EQ(depthToMillimetres(std::nanf("")), 0);
  EXPECT_EQ(depthToMillimetres(0.0001f), 1);  // a real surface never reads as "nothing"
  EXPECT_EQ(depthToMillimetres(100.0f), 65534);
  EXPECT_TRUE(std::isinf(millimetresToDepth(0)));

  ImageDepth depth(3, 2, kNoDepth);
  depth.at(1, 0) = 1.0f;
  depth.at(2, 1) = 0.5004f;
  const std::string path = tempPath("depth.png");
  writeDepthPng(path, depth);
  const ImageDepth back = readDepthPng(path);
  ASSERT_EQ(back.width, 3);
  EXPECT_FLOAT_EQ(back.at(1, 0), 1.0f);
  EXPECT_FLOAT_EQ(back.at(2, 1), 0.5f);
  EXPECT_TRUE(std::isinf(back.at(0, 0)));
  // A colour PNG is not a depth image.
  ImageRGB8 colour(2, 2);
  writePng(tempPath("not_depth.png"), colour);
  EXPECT_THROW(readDepthPng(tempPath("not_depth.png")), InputError);
}

TEST(PngIo, ErrorsNameThePath) {
  ImageRGB8 image(2, 2);
  try {
    writePng("/nonexistent_folder_graspsim/x.png", image);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nonexistent_folder_graspsim"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readPng(tempPath("missing.png")), InputError);
  EXPECT_THROW(writePng(tempPath("empty.png"), ImageRGB8{}), std::runtime_error);
}

}  // namespace
}  // namespace graspsim::render

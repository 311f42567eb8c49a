// Checks the images `graspsim render` wrote for the robot cell (CTest test render_cli_robot_cell,
// a fixture of these tests): what a user would check by eye, as pixel statistics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "render/png_io.h"

namespace graspsim::render {
namespace {

std::string artifact(const char* name) { return std::string(GRASPSIM_RENDER_ARTIFACT_DIR) + "/" + name; }

TEST(RenderCliImage, RobotCellOverheadShowsTheTable) {
  const ImageRGB8 img = readPng(artifact("robot_cell_overhead.png"));
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  // The table top (grey 0.55, facing the camera) renders as 0.55 * 255 = 140 under the plain preset;
  // it fills most of the view (the table is 0.7 m wide, the view ~0.83 m x 0.62 m at 1 m).
  long table = 0;
  for (const Rgb8& p : img.data)
    table += std::abs(p.r - 140) <= 2 && std::abs(p.g - 140) <= 2 && std::abs(p.b - 140) <= 2;
  const double fraction = static_cast<double>(table) / img.data.size();
  EXPECT_GT(fraction, 0.7) << "table-grey pixels: " << fraction;
  EXPECT_LT(fraction, 0.95) << "expected the background and the pedestal at the sides";
  // The image centre sees the table top, 1 m below the camera.
  EXPECT_EQ(img.at(320, 240), (Rgb8{140, 140, 140}));
}

TEST(RenderCliImage, RobotCellDepthIsInMillimetres) {
  const ImageDepth depth = readDepthPng(artifact("robot_cell_overhead_depth.png"));
  ASSERT_EQ(depth.width, 640);
  EXPECT_FLOAT_EQ(depth.at(320, 240), 1.0f);  // table top at z = 0, camera at z = 1 m
  EXPECT_TRUE(std::isinf(depth.at(639, 240))) << "beyond the table's edge nothing is seen";
}

}  // namespace
}  // namespace graspsim::render

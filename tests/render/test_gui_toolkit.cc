// The report drawing toolkit's plain-C++ parts (render/gui/): colour maps and axis ticks.
#include <gtest/gtest.h>

#include "render/gui/axis_ticks.h"
#include "render/gui/colormap.h"

namespace graspsim::render::gui {
namespace {

TEST(GuiColours, MagnitudeMapGetsLighterAndRateMapGoesRedToGreen) {
  double last = -1;
  for (int k = 0; k <= 20; ++k) {
    const Rgb8 c = magnitudeColour(k / 20.0);
    const double luma = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
    EXPECT_GT(luma, last) << "at " << k / 20.0;
    last = luma;
  }
  EXPECT_EQ(magnitudeColour(-1), magnitudeColour(0));
  EXPECT_EQ(magnitudeColour(7), magnitudeColour(1));
  EXPECT_GT(rateColour(0).r, rateColour(0).g);
  EXPECT_GT(rateColour(1).g, rateColour(1).r);
}

TEST(GuiAxes, TicksAreRoundNumbers) {
  EXPECT_DOUBLE_EQ(niceStep(0, 1, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(0, 73, 5), 20);
  const auto t = niceTicks(-0.3, 1.05, 5);  // step 0.5 (0.27 rounded up)
  ASSERT_EQ(t.size(), 3u);
  EXPECT_NEAR(t.front(), 0.0, 1e-12);
  EXPECT_NEAR(t.back(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(niceCeil(37, 5), 40);
  EXPECT_EQ(tickLabel(0.25, 0.25), "0.25");
  EXPECT_EQ(tickLabel(-1e-17, 0.5), "0.0");
  EXPECT_EQ(tickLabel(40, 20), "40");
}

}  // namespace
}  // namespace graspsim::render::gui

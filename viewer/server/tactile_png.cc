#include "viewer/server/tactile_png.h"

#include "render/png_io.h"
#include "render/gui/colormap.h"

namespace graspsim::viewer {

std::vector<std::uint8_t> tactileHeatmapPng(const std::vector<float>& pressure, int rows, int cols) {
  render::ImageRGB8 img(cols * kHeatmapCellPixels, rows * kHeatmapCellPixels);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const size_t k = static_cast<size_t>(i) * cols + j;
      const double p = k < pressure.size() ? pressure[k] : 0.0;
      const render::Rgb8 c = render::gui::magnitudeColour(p / kHeatmapFullScale);
      for (int v = 0; v < kHeatmapCellPixels; ++v)
        for (int u = 0; u < kHeatmapCellPixels; ++u) img.at(j * kHeatmapCellPixels + u, i * kHeatmapCellPixels + v) = c;
    }
  return render::encodePng(img);
}

}  // namespace graspsim::viewer

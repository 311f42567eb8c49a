// A tactile pad's frame as a heatmap PNG: one 16x16 block per cell, image row i = pad x index,
// column j = pad y index, 0-100 kPa on the reports' magnitude colour map (render/gui/colormap.h).
#pragma once

#include <cstdint>
#include <vector>

namespace graspsim::viewer {

constexpr double kHeatmapFullScale = 100e3;  // [Pa]
constexpr int kHeatmapCellPixels = 16;

// `pressure`: rows*cols cell pressures [Pa], cell (i, j) at i*cols + j. Shorter input is drawn as 0.
std::vector<std::uint8_t> tactileHeatmapPng(const std::vector<float>& pressure, int rows, int cols);

}  // namespace graspsim::viewer

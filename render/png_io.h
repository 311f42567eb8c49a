// PNG files of plain images (libpng, render/png_codec.h; deterministic for the same pixels).
//
// Depth PNGs are 16-bit greyscale in millimetres: value = round(depth [m] * 1000), so 1 mm
// resolution up to 65.534 m; depths beyond that are stored as 65534. 0 means "no surface"
// (kNoDepth, +inf in an ImageDepth) and reads back as kNoDepth. This is the usual convention of
// depth cameras and datasets (e.g. Kinect, TUM RGB-D use mm or a fixed scale), so other tools
// read our depth images without a side channel.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"

namespace graspsim::render {

// Throw std::runtime_error naming the path when the file cannot be written (e.g. missing folder).
void writePng(const std::string& path, const ImageRGB8& image);
void writeDepthPng(const std::string& path, const ImageDepth& depth);

// The PNG file's bytes in memory (for HTTP responses and reports).
std::vector<std::uint8_t> encodePng(const ImageRGB8& image);

// Throw InputError naming the path when it is missing, not a PNG, damaged, larger than 16384
// pixels a side, or of the wrong kind (readDepthPng needs a 16-bit single-channel PNG).
ImageRGB8 readPng(const std::string& path);
ImageDepth readDepthPng(const std::string& path);

// The conversion used by the depth files, exposed for tests and other writers.
std::uint16_t depthToMillimetres(float depth_m);
float millimetresToDepth(std::uint16_t mm);

}  // namespace graspsim::render

#include "render/png_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/error.h"
#include "core/io/durable_files.h"

namespace graspsim::render {

namespace {

template <typename Pixel>
void checkShape(const Image<Pixel>& image, const std::string& what) {
  if (image.empty() || image.width < 1 || image.height < 1)
    throw std::runtime_error("cannot write " + what + ": the image is empty");
  if (image.data.size() != static_cast<size_t>(image.width) * image.height)
    throw std::runtime_error("cannot write " + what + ": pixel count does not match " + std::to_string(image.width) +
                             "x" + std::to_string(image.height));
}

// OpenCV stores colour as BGR; our images are RGB.
cv::Mat toBgr(const ImageRGB8& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<Rgb8*>(image.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// Encoded in memory, then written by the one checked writer (core/io/durable_files.h): a full
// disk is a StorageError naming the file, and a half-written image never replaces a whole one.
void write(const std::string& path, const cv::Mat& mat) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw std::runtime_error("cannot write '" + path + "': folder '" + parent.string() + "' does not exist");
  std::vector<uchar> encoded;
  bool ok = false;
  try {
    ok = cv::imencode(std::filesystem::path(path).extension().string(), mat, encoded);
  } catch (const cv::Exception& e) {
    throw std::runtime_error("cannot write '" + path + "': " + e.what());
  }
  if (!ok) throw std::runtime_error("cannot write '" + path + "' (is the name a .png?)");
  writeFileAtomically(path, std::string(encoded.begin(), encoded.end()));
}

cv::Mat read(const std::string& path, int flags) {
  if (!std::filesystem::is_regular_file(path)) throw InputError(SourceLoc{path, 0}, "no such image file");
  cv::Mat mat = cv::imread(path, flags);
  if (mat.empty()) throw InputError(SourceLoc{path, 0}, "not a readable image");
  return mat;
}

}  // namespace

std::uint16_t depthToMillimetres(float depth_m) {
  if (!std::isfinite(depth_m) || depth_m <= 0) return 0;
  const double mm = std::round(static_cast<double>(depth_m) * 1000.0);
  return static_cast<std::uint16_t>(std::clamp(mm, 1.0, 65534.0));
}

float millimetresToDepth(std::uint16_t mm) { return mm == 0 ? kNoDepth : static_cast<float>(mm * 1e-3); }

void writePng(const std::string& path, const ImageRGB8& image) {
  checkShape(image, "'" + path + "'");
  write(path, toBgr(image));
}

void writeDepthPng(const std::string& path, const ImageDepth& depth) {
  checkShape(depth, "'" + path + "'");
  cv::Mat mm(depth.height, depth.width, CV_16UC1);
  for (int v = 0; v < depth.height; ++v)
    for (int u = 0; u < depth.width; ++u) mm.at<std::uint16_t>(v, u) = depthToMillimetres(depth.at(u, v));
  write(path, mm);
}

void prepareImageCodecs() { static_cast<void>(cv::haveImageWriter(".png")); }

std::vector<std::uint8_t> encodePng(const ImageRGB8& image) {
  checkShape(image, "a PNG in memory");
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", toBgr(image), bytes)) throw std::runtime_error("PNG encoding failed");
  return bytes;
}

ImageRGB8 readPng(const std::string& path) {
  cv::Mat bgr = read(path, cv::IMREAD_COLOR);
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  ImageRGB8 image(rgb.cols, rgb.rows);
  for (int v = 0; v < rgb.rows; ++v) {
    const auto* row = rgb.ptr<Rgb8>(v);
    std::copy(row, row + rgb.cols, &image.at(0, v));
  }
  return image;
}

ImageDepth readDepthPng(const std::string& path) {
  cv::Mat mm = read(path, cv::IMREAD_UNCHANGED);
  if (mm.type() != CV_16UC1)
    throw InputError(SourceLoc{path, 0}, "not a depth image (need a 16-bit single-channel PNG in millimetres)");
  ImageDepth depth(mm.cols, mm.rows);
  for (int v = 0; v < mm.rows; ++v)
    for (int u = 0; u < mm.cols; ++u) depth.at(u, v) = millimetresToDepth(mm.at<std::uint16_t>(v, u));
  return depth;
}

}  // namespace graspsim::render

#include "render/png_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/common/error.h"
#include "core/io/durable_files.h"
#include "render/png_codec.h"

namespace graspsim::render {

namespace {

// A file larger than this is not one of graspsim's images (a 2048 x 2048 report is ~1 MB).
constexpr std::uintmax_t kMaxPngFileBytes = 256u << 20;

template <typename Pixel>
void checkShape(const Image<Pixel>& image, const std::string& what) {
  if (image.empty() || image.width < 1 || image.height < 1)
    throw std::runtime_error("cannot write " + what + ": the image is empty");
  if (image.data.size() != static_cast<size_t>(image.width) * image.height)
    throw std::runtime_error("cannot write " + what + ": pixel count does not match " + std::to_string(image.width) +
                             "x" + std::to_string(image.height));
  if (image.width > png::kMaxSide || image.height > png::kMaxSide)
    throw std::runtime_error("cannot write " + what + ": larger than " + std::to_string(png::kMaxSide) + " pixels a side");
}

png::RawImage rawRgb(const ImageRGB8& image) {
  png::RawImage raw{image.width, image.height, png::Pixels::Rgb8, {}};
  raw.bytes.resize(image.data.size() * sizeof(Rgb8));
  std::memcpy(raw.bytes.data(), image.data.data(), raw.bytes.size());
  return raw;
}

// Encoded in memory, then written by the one checked writer (core/io/durable_files.h): a full
// disk is a StorageError naming the file, and a half-written image never replaces a whole one.
void write(const std::string& path, const png::RawImage& raw) {
  const std::filesystem::path file(path);
  const std::filesystem::path parent = file.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent))
    throw std::runtime_error("cannot write '" + path + "': folder '" + parent.string() + "' does not exist");
  if (file.extension() != ".png") throw std::runtime_error("cannot write '" + path + "': images are written as .png files");
  const std::vector<std::uint8_t> encoded = png::encode(raw);
  writeFileAtomically(path, std::string(encoded.begin(), encoded.end()));
}

std::string fileBytes(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(SourceLoc{path, 0}, "no such image file");
  if (std::filesystem::file_size(path, ec) > kMaxPngFileBytes)
    throw InputError(SourceLoc{path, 0}, "larger than any image graspsim reads (256 MiB)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot be read");
  return bytes.str();
}

png::RawImage read(const std::string& path, png::Pixels wanted) {
  png::RawImage raw;
  std::string why;
  if (!png::decode(fileBytes(path), wanted, raw, why)) throw InputError(SourceLoc{path, 0}, "not a readable image: " + why);
  return raw;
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
  write(path, rawRgb(image));
}

void writeDepthPng(const std::string& path, const ImageDepth& depth) {
  checkShape(depth, "'" + path + "'");
  png::RawImage raw{depth.width, depth.height, png::Pixels::Gray16, std::vector<std::uint8_t>(depth.data.size() * 2)};
  for (size_t i = 0; i < depth.data.size(); ++i) {
    const std::uint16_t mm = depthToMillimetres(depth.data[i]);
    std::memcpy(raw.bytes.data() + 2 * i, &mm, 2);
  }
  write(path, raw);
}

std::vector<std::uint8_t> encodePng(const ImageRGB8& image) {
  checkShape(image, "a PNG in memory");
  return png::encode(rawRgb(image));
}

ImageRGB8 readPng(const std::string& path) {
  const png::RawImage raw = read(path, png::Pixels::Rgb8);
  ImageRGB8 image(raw.width, raw.height);
  std::memcpy(image.data.data(), raw.bytes.data(), raw.bytes.size());
  return image;
}

ImageDepth readDepthPng(const std::string& path) {
  const png::RawImage raw = read(path, png::Pixels::Gray16);
  ImageDepth depth(raw.width, raw.height);
  for (size_t i = 0; i < depth.data.size(); ++i) {
    std::uint16_t mm = 0;
    std::memcpy(&mm, raw.bytes.data() + 2 * i, 2);
    depth.data[i] = millimetresToDepth(mm);
  }
  return depth;
}

}  // namespace graspsim::render

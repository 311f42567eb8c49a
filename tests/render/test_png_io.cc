// PNG files: colour round trip, the depth-in-millimetres convention, and clear errors.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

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
  image.at(0, 0) = Rgb8{255, 0, 0};  // pure red must stay red (no channel swap anywhere)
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

TEST(PngIo, EncodingIsDeterministic) {
  ImageRGB8 image(64, 48);
  for (int v = 0; v < 48; ++v)
    for (int u = 0; u < 64; ++u) image.at(u, v) = Rgb8{static_cast<std::uint8_t>(u * v), static_cast<std::uint8_t>(u + v), 7};
  EXPECT_EQ(encodePng(image), encodePng(image));
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// CRC-32 of PNG chunks (ISO 3309), bit by bit: an independent check of what libpng verifies.
std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

std::string bigEndian(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// A PNG signature and a valid IHDR chunk declaring width x height RGB pixels, and nothing else.
std::string pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  const std::string body = "IHDR" + bigEndian(width) + bigEndian(height) + std::string("\x08\x02\x00\x00\x00", 5);
  return std::string("\x89PNG\r\n\x1a\n", 8) + bigEndian(13) + body + bigEndian(crc32(body));
}

void expectUnreadable(const std::string& path, const std::string& words) {
  try {
    readPng(path);
    FAIL() << "expected an InputError for " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(words), std::string::npos) << what;
  }
}

TEST(PngIo, DamagedHugeAndForeignFilesAreInputErrorsNamingTheFile) {
  ImageRGB8 image(40, 30, Rgb8{9, 99, 199});
  const auto whole = encodePng(image);
  const std::string cut = tempPath("cut.png");
  writeBytes(cut, std::string(whole.begin(), whole.begin() + whole.size() / 2));
  expectUnreadable(cut, "PNG");

  // 100000 x 100000 pixels would be 30 GB: refused from the header, before any pixel memory.
  const std::string huge = tempPath("huge.png");
  writeBytes(huge, pngHeaderOnly(100000, 100000));
  expectUnreadable(huge, "limit");

  // A valid header with no image data after it.
  const std::string empty_data = tempPath("header_only.png");
  writeBytes(empty_data, pngHeaderOnly(4, 4));
  expectUnreadable(empty_data, "PNG");

  const std::string text = tempPath("text.png");
  writeBytes(text, "just some text, named like a picture\n");
  expectUnreadable(text, "not a PNG file");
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
  EXPECT_THROW(writePng(tempPath("picture.jpg"), image), std::runtime_error);  // only PNG files are written
}

}  // namespace
}  // namespace graspsim::render

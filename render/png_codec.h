// PNG encoding and decoding of raw pixel rows with libpng: the only code that calls libpng
// (render/png_io.h builds images on it). Private to render/.
//
// Why libpng and not OpenCV's imgcodecs: imgcodecs links GDAL, GDCM, libheif, Poppler and about
// 140 more shared libraries, whose loading and static initialisers cost every graspsim process
// ~0.18 s of CPU at start (a campaign starts one worker process per trial); libpng is one library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace graspsim::render::png {

enum class Pixels { Rgb8, Gray16 };  // 3 bytes per pixel, or one 16-bit value per pixel (native byte order)

struct RawImage {
  int width = 0, height = 0;
  Pixels pixels = Pixels::Rgb8;
  std::vector<std::uint8_t> bytes;  // rows top first, tightly packed: width * (3 or 2) bytes per row
};

// Largest width or height a file may declare; a bigger one is refused before any pixel memory is
// taken (a 100-byte PNG can declare 2^31 x 2^31 pixels).
constexpr int kMaxSide = 16384;

// The PNG file's bytes. Deterministic: the same pixels give the same bytes. Throws
// std::runtime_error only if libpng fails (out of memory).
std::vector<std::uint8_t> encode(const RawImage& image);

// Decodes a whole PNG held in memory into `wanted`: Rgb8 takes any 8-bit colour, grey or palette
// image (alpha dropped, 16-bit reduced to 8); Gray16 takes only a 16-bit single-channel one.
// Returns false with `why` set ("not a PNG file", "... is not a 16-bit grey image", libpng's
// message for a damaged one) instead of throwing.
bool decode(const std::string& file_bytes, Pixels wanted, RawImage& out, std::string& why);

}  // namespace graspsim::render::png

#include "render/png_codec.h"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace graspsim::render::png {

// libpng reports errors by longjmp to the setjmp of the calling function. So every function below
// that arms setjmp creates no C++ object after it, and the callbacks never let an exception cross
// libpng's C frames: they record the failure and call png_error, which jumps.

namespace {

// libpng's error message, and the warning before it, which often says why ("Invalid IHDR data"
// follows "Image width exceeds user limit in IHDR").
struct Failure {
  char message[200] = "";
  char warning[200] = "";
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
  auto* failure = static_cast<Failure*>(png_get_error_ptr(png));
  if (failure->warning[0] != 0)
    std::snprintf(failure->message, sizeof(failure->message), "%s (%s)", message, failure->warning);
  else
    std::snprintf(failure->message, sizeof(failure->message), "%s", message);
  png_longjmp(png, 1);
}

// A warning alone (a bad CRC in an ancillary chunk, say) does not stop reading: it is kept for
// the error message, should one follow.
void onWarning(png_structp png, png_const_charp message) {
  auto* failure = static_cast<Failure*>(png_get_error_ptr(png));
  std::snprintf(failure->warning, sizeof(failure->warning), "%s", message);
}

bool isLittleEndian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

// ---- writing -------------------------------------------------------------------------------

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  bool full = false;
  try {
    out->insert(out->end(), data, data + length);
  } catch (const std::bad_alloc&) {
    full = true;
  }
  if (full) png_error(png, "out of memory");
}

void flushNothing(png_structp) {}

// Compression level 1 (zlib's fastest) and every row filtered "up" (the difference to the row
// above): report images are written once per trial and read by a browser; a smaller file is not
// worth several times the CPU. libpng's adaptive choice tries all five filters on every row: on
// trial reports (1600 x 1200) it took 42-54 ms against 15-24 ms for "up", for files 1.5-4 % smaller
// (camera images: 8.1 against 2.7 ms, 0.6 % smaller). "none" is as fast and smaller still on the
// reports' flat panels, but 37 % larger on rendered camera images.
bool writeRows(png_structp png, png_infop info, const RawImage& image, png_bytep* rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  const bool gray16 = image.pixels == Pixels::Gray16;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), gray16 ? 16 : 8,
               gray16 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_write_info(png, info);
  if (gray16 && isLittleEndian()) png_set_swap(png);  // PNG stores 16-bit samples big-endian
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

int bytesPerPixel(Pixels pixels) { return pixels == Pixels::Rgb8 ? 3 : 2; }

std::vector<png_bytep> rowPointers(std::uint8_t* first, int height, size_t stride) {
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int v = 0; v < height; ++v) rows[v] = first + static_cast<size_t>(v) * stride;
  return rows;
}

// ---- reading -------------------------------------------------------------------------------

struct MemoryReader {
  const std::string* bytes;
  size_t at = 0;
};

void readBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->bytes->size() - reader->at < length) png_error(png, "the file ends before the image does");
  std::memcpy(data, reader->bytes->data() + reader->at, length);
  reader->at += length;
}

struct Header {
  png_uint_32 width = 0, height = 0;
  int bit_depth = 0, color_type = 0;
};

bool readHeader(png_structp png, png_infop info, Header& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_read_info(png, info);
  png_get_IHDR(png, info, &h.width, &h.height, &h.bit_depth, &h.color_type, nullptr, nullptr, nullptr);
  return true;
}

// The transformations that turn any 8-bit-or-less colour, grey or palette image into RGB.
void askForRgb8(png_structp png, const Header& h) {
  if (h.color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (h.color_type == PNG_COLOR_TYPE_GRAY || h.color_type == PNG_COLOR_TYPE_GRAY_ALPHA) png_set_gray_to_rgb(png);
  if (h.bit_depth < 8) png_set_expand(png);
  if (h.bit_depth == 16) png_set_strip_16(png);
  png_set_strip_alpha(png);
}

bool readRows(png_structp png, png_infop info, png_bytep* rows, Pixels wanted, const Header& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (wanted == Pixels::Rgb8) askForRgb8(png, h);
  else if (isLittleEndian()) png_set_swap(png);
  png_read_update_info(png, info);
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

std::string kindProblem(Pixels wanted, const Header& h) {
  if (wanted == Pixels::Gray16 && !(h.color_type == PNG_COLOR_TYPE_GRAY && h.bit_depth == 16))
    return "not a 16-bit grey image";
  return "";
}

// Owns libpng's read or write structures for one call.
struct ReadStructs {
  Failure failure;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &failure, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  ~ReadStructs() { png_destroy_read_struct(&png, &info, nullptr); }
};

struct WriteStructs {
  Failure failure;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &failure, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  ~WriteStructs() { png_destroy_write_struct(&png, &info); }
};

}  // namespace

std::vector<std::uint8_t> encode(const RawImage& image) {
  WriteStructs s;
  if (!s.png || !s.info) throw std::runtime_error("PNG encoding failed: out of memory");
  std::vector<std::uint8_t> out;
  png_set_write_fn(s.png, &out, appendBytes, flushNothing);
  const size_t stride = static_cast<size_t>(image.width) * bytesPerPixel(image.pixels);
  std::vector<png_bytep> rows = rowPointers(const_cast<std::uint8_t*>(image.bytes.data()), image.height, stride);
  if (!writeRows(s.png, s.info, image, rows.data()))
    throw std::runtime_error(std::string("PNG encoding failed: ") + s.failure.message);
  return out;
}

bool decode(const std::string& file_bytes, Pixels wanted, RawImage& out, std::string& why) {
  if (file_bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(file_bytes.data()), 0, 8) != 0) {
    why = "not a PNG file";
    return false;
  }
  ReadStructs s;
  if (!s.png || !s.info) {
    why = "out of memory";
    return false;
  }
  MemoryReader reader{&file_bytes};
  png_set_read_fn(s.png, &reader, readBytes);
  Header h;
  if (!readHeader(s.png, s.info, h)) {
    why = std::string("unreadable PNG: ") + s.failure.message;
    return false;
  }
  why = kindProblem(wanted, h);
  if (!why.empty()) return false;
  out.width = static_cast<int>(h.width);
  out.height = static_cast<int>(h.height);
  out.pixels = wanted;
  const size_t stride = static_cast<size_t>(out.width) * bytesPerPixel(wanted);
  out.bytes.assign(stride * out.height, 0);
  std::vector<png_bytep> rows = rowPointers(out.bytes.data(), out.height, stride);
  if (!readRows(s.png, s.info, rows.data(), wanted, h)) {
    why = std::string("damaged PNG: ") + s.failure.message;
    return false;
  }
  return true;
}

}  // namespace graspsim::render::png

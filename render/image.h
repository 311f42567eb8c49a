// Plain CPU images: what the renderer returns and what vision, reports and PNG I/O consume.
// No GL here on purpose (as Magnum's Image vs GL::Texture): code that only reads pixels must not
// need, or be able to touch, a GL context.
//
// Layout: row-major, row 0 is the top of the image, pixel (u, v) is column u, row v, matching
// the camera convention (render/camera.h): pixel centres at integer (u, v).
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace graspsim::render {

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb8& a, const Rgb8& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
  friend bool operator!=(const Rgb8& a, const Rgb8& b) { return !(a == b); }
};
static_assert(sizeof(Rgb8) == 3, "Rgb8 must be tightly packed: images are handed to GL/OpenCV as bytes");

template <typename Pixel>
struct Image {
  int width = 0, height = 0;
  std::vector<Pixel> data;  // (height x width), row-major, top row first

  Image() = default;
  Image(int w, int h, Pixel fill = Pixel{}) : width(w), height(h), data(static_cast<size_t>(w) * h, fill) {}

  bool empty() const { return data.empty(); }
  size_t index(int u, int v) const {
    assert(u >= 0 && u < width && v >= 0 && v < height);
    return static_cast<size_t>(v) * width + u;
  }
  Pixel& at(int u, int v) { return data[index(u, v)]; }
  const Pixel& at(int u, int v) const { return data[index(u, v)]; }
};

// Colour image, 8 bits per channel (sRGB-ish values as declared in the scene, no gamma applied).
using ImageRGB8 = Image<Rgb8>;

// Metric depth: camera z [m] of the surface seen at each pixel, i.e. the distance along the optical
// axis, NOT along the pixel's ray. Pixels that see no surface between near and far hold kNoDepth.
using ImageDepth = Image<float>;
constexpr float kNoDepth = std::numeric_limits<float>::infinity();

}  // namespace graspsim::render

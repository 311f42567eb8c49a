// A headless OpenGL context (OSMesa, software rendering by Mesa's llvmpipe): no X display, no GPU.
// The only file of the project that includes OSMesa's header; everything else sees this class.
//
// A context is current on one thread at a time. makeCurrent() binds it (and its buffer) to the
// calling thread; each Renderer owns one, so one Renderer per thread renders in parallel.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace graspsim::render {

class OffscreenContext {
 public:
  // A context with an RGBA8 + depth default framebuffer of width x height, OpenGL 3.3 or newer
  // (core profile preferred, compatibility accepted). Throws InputError for a size outside
  // 1..16384 (or beyond what OSMesa reports), std::runtime_error when Mesa cannot create a
  // context or offers less than GL 3.3, with what it did offer in the message.
  static std::unique_ptr<OffscreenContext> create(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  void makeCurrent();
  int width() const { return width_; }
  int height() const { return height_; }
  // The default framebuffer's memory (RGBA8, bottom row first, as OSMesa stores it).
  const std::vector<std::uint8_t>& buffer() const { return buffer_; }

  // GL_VERSION and GL_RENDERER, e.g. "4.5 (Core Profile) Mesa 22.3.6", "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& glVersion() const { return version_; }
  const std::string& glRenderer() const { return renderer_; }

 private:
  OffscreenContext() = default;
  struct Handle;  // the OSMesaContext, kept out of this header
  std::unique_ptr<Handle> handle_;
  std::vector<std::uint8_t> buffer_;
  int width_ = 0, height_ = 0;
  std::string version_, renderer_;
};

}  // namespace graspsim::render

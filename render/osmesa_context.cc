#include "render/osmesa_context.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include <GL/osmesa.h>

#include "core/common/error.h"
#include "render/camera.h"

namespace graspsim::render {

struct OffscreenContext::Handle {
  OSMesaContext context = nullptr;
  ~Handle() {
    if (context) OSMesaDestroyContext(context);
  }
};

namespace {

OSMesaContext createContext(int profile) {
  const int attributes[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS,   0,           OSMESA_PROFILE,    profile,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3,  OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  return OSMesaCreateContextAttribs(attributes, nullptr);
}

std::string glString(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "";
}

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    std::ostringstream out;
    out << "size " << width << "x" << height << " is not in 1.." << kMaxImageSide << " per side";
    throw InputError(SourceLoc{"off-screen context", 0}, out.str());
  }
  std::unique_ptr<OffscreenContext> ctx(new OffscreenContext);
  ctx->handle_ = std::make_unique<Handle>();
  // Core profile first (no legacy state to leak between draws); some Mesa builds only offer 3.x
  // through the compatibility profile.
  ctx->handle_->context = createContext(OSMESA_CORE_PROFILE);
  if (!ctx->handle_->context) ctx->handle_->context = createContext(OSMESA_COMPAT_PROFILE);
  if (!ctx->handle_->context)
    throw std::runtime_error("OSMesa could not create an OpenGL 3.3 context (is libosmesa6 from Mesa >= 12 "
                             "installed? GALLIUM_DRIVER=" +
                             std::string(std::getenv("GALLIUM_DRIVER") ? std::getenv("GALLIUM_DRIVER") : "unset") +
                             ")");
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if ((max_w > 0 && width > max_w) || (max_h > 0 && height > max_h)) {
    std::ostringstream out;
    out << "size " << width << "x" << height << " exceeds OSMesa's maximum " << max_w << "x" << max_h;
    throw InputError(SourceLoc{"off-screen context", 0}, out.str());
  }
  ctx->width_ = width;
  ctx->height_ = height;
  ctx->buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  ctx->makeCurrent();
  ctx->version_ = glString(GL_VERSION);
  ctx->renderer_ = glString(GL_RENDERER);
  int major = 0, minor = 0;
  if (std::sscanf(ctx->version_.c_str(), "%d.%d", &major, &minor) != 2 || major * 10 + minor < 33)
    throw std::runtime_error("OSMesa offers OpenGL '" + ctx->version_ + "' (" + ctx->renderer_ +
                             "); graspsim needs 3.3 or newer");
  return ctx;
}

OffscreenContext::~OffscreenContext() = default;

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(handle_->context, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " buffer");
}

}  // namespace graspsim::render

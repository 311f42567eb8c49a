// Framebuffer objects the renderer draws into: the camera target (colour, metric z, depth test)
// and the key light's shadow map. Internal to the renderer; need its context current.
#pragma once

#include "render/gl_api.h"

namespace graspsim::render {

// Attachment 0: RGBA8 colour. Attachment 1: R32F camera z [m] (0 = nothing drawn). Plus a 24-bit
// depth buffer for the depth test only; metric depth is read from attachment 1, which holds camera
// z in float precision instead of a non-linear 24-bit value.
class CameraTarget {
 public:
  CameraTarget() = default;
  ~CameraTarget();
  CameraTarget(const CameraTarget&) = delete;
  CameraTarget& operator=(const CameraTarget&) = delete;

  // (Re)allocates when the size changes, binds the framebuffer and both colour outputs.
  void bind(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  GLuint fbo_ = 0, color_ = 0, z_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
};

// A depth texture with hardware depth comparison (sampler2DShadow, bilinear PCF).
class ShadowTarget {
 public:
  ShadowTarget() = default;
  ~ShadowTarget();
  ShadowTarget(const ShadowTarget&) = delete;
  ShadowTarget& operator=(const ShadowTarget&) = delete;

  void bind(int size);
  GLuint texture() const { return texture_; }

 private:
  void release();
  GLuint fbo_ = 0, texture_ = 0;
  int size_ = 0;
};

}  // namespace graspsim::render

#include "render/render_targets.h"

#include <stdexcept>
#include <string>

namespace graspsim::render {

namespace {

void checkComplete(const char* what) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error(std::string("OpenGL framebuffer for the ") + what + " is incomplete (status " +
                             std::to_string(status) + ")");
}

GLuint renderbuffer(GLenum format, int width, int height) {
  GLuint rb = 0;
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  return rb;
}

}  // namespace

CameraTarget::~CameraTarget() { release(); }

void CameraTarget::release() {
  glDeleteFramebuffers(1, &fbo_);
  const GLuint rbs[] = {color_, z_, depth_};
  glDeleteRenderbuffers(3, rbs);
  fbo_ = color_ = z_ = depth_ = 0;
  width_ = height_ = 0;
}

void CameraTarget::bind(int width, int height) {
  if (width != width_ || height != height_) {
    release();
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    color_ = renderbuffer(GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    z_ = renderbuffer(GL_R32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, z_);
    depth_ = renderbuffer(GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    // Mark the size only once complete, so a failure is retried rather than reused.
    gl::checkError("allocating the camera framebuffer");
    checkComplete("camera image");
    width_ = width;
    height_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  const GLenum outputs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, outputs);
  glViewport(0, 0, width_, height_);
}

ShadowTarget::~ShadowTarget() { release(); }

void ShadowTarget::release() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteTextures(1, &texture_);
  fbo_ = texture_ = 0;
  size_ = 0;
}

void ShadowTarget::bind(int size) {
  if (size != size_) {
    release();
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size, size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    gl::checkError("allocating the shadow map");
    checkComplete("shadow map");
    size_ = size;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, size_, size_);
}

}  // namespace graspsim::render

#include "render/renderer.h"

#include <algorithm>
#include <sstream>

#include "core/common/error.h"
#include "render/gl_api.h"
#include "render/gpu_mesh_cache.h"
#include "render/osmesa_context.h"
#include "render/render_targets.h"
#include "render/shaders.h"

namespace graspsim::render {

namespace {

Eigen::Matrix4f toGl(const Eigen::Matrix4d& m) { return m.cast<float>(); }

void setMatrix(GLuint program, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());  // both column-major
}
void setMatrix(GLuint program, const char* name, const Eigen::Matrix3f& m) {
  glUniformMatrix3fv(glGetUniformLocation(program, name), 1, GL_FALSE, m.data());
}
void setVec3(GLuint program, const char* name, const Vec3& v) {
  glUniform3f(glGetUniformLocation(program, name), static_cast<float>(v.x()), static_cast<float>(v.y()),
              static_cast<float>(v.z()));
}
void setFloat(GLuint program, const char* name, double v) {
  glUniform1f(glGetUniformLocation(program, name), static_cast<float>(v));
}

// Rotation to the world from the frame key_direction is given in: z up (against gravity), x the
// camera's right and y its viewing direction, both laid flat on the ground plane. Tied to the
// camera so the key light always comes from the viewer's side: front faces lit, shadows behind.
Mat3 keyLightFrame(const Vec3& up_W, const Mat3& R_WC) {
  const Vec3 z = up_W.normalized();
  Vec3 x = R_WC.col(0) - R_WC.col(0).dot(z) * z;
  if (x.norm() < 1e-6) x = -R_WC.col(1) - R_WC.col(1).dot(z) * z;  // camera rolled on its side
  x.normalize();
  Mat3 R;
  R << x, z.cross(x), z;
  return R;
}

// Orthographic clip matrix of a directional light travelling along -toward_light_W, fitted to
// `bounds` (NDC -1..1 on every axis; smaller z is nearer the light).
struct LightProjection {
  Eigen::Matrix4d clip_from_world;
  double texel = 0;  // [m] world size of a shadow-map texel
};
LightProjection fitLight(const Vec3& toward_light_W, const Eigen::AlignedBox3d& bounds, int map_size) {
  const Vec3 z = -toward_light_W.normalized();
  Vec3 x = z.unitOrthogonal();
  const Vec3 y = z.cross(x);
  Mat3 R_LW;
  R_LW << x.transpose(), y.transpose(), z.transpose();
  Eigen::AlignedBox3d box_L;
  for (int i = 0; i < 8; ++i) box_L.extend(R_LW * bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  const Vec3 pad = Vec3::Constant(1e-3) + 0.01 * box_L.sizes();  // nothing sits exactly on the edge
  box_L.min() -= pad;
  box_L.max() += pad;
  const Vec3 size = box_L.sizes(), centre = box_L.center();
  Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 3; ++i) {
    S(i, i) = 2.0 / size[i];
    S(i, 3) = -2.0 * centre[i] / size[i];
  }
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = R_LW;
  return {S * T, std::max(size.x(), size.y()) / map_size};
}

// Box filter of factor k (averages of k x k samples, rounded) from an RGBA buffer, rows top first.
ImageRGB8 downsample(const std::vector<std::uint8_t>& rgba, int width, int height, int k) {
  ImageRGB8 out(width, height);
  const int sw = width * k, n = k * k;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < k; ++dy)
        for (int dx = 0; dx < k; ++dx) {
          const std::uint8_t* p = &rgba[(static_cast<size_t>(v * k + dy) * sw + (u * k + dx)) * 4];
          for (int c = 0; c < 3; ++c) sum[c] += p[c];
        }
      Rgb8& o = out.at(u, v);
      o.r = static_cast<std::uint8_t>((sum[0] + n / 2) / n);
      o.g = static_cast<std::uint8_t>((sum[1] + n / 2) / n);
      o.b = static_cast<std::uint8_t>((sum[2] + n / 2) / n);
    }
  return out;
}

}  // namespace

struct Renderer::Impl {
  // Declared first so it is destroyed last: GL objects below are deleted while it is current.
  std::unique_ptr<OffscreenContext> context;
  GLuint shade_program = 0, shadow_program = 0;
  GpuMeshCache meshes;
  CameraTarget camera_target;
  ShadowTarget shadow_target;
  // Read-back buffers of the supersampled image, kept between renders: re-allocating several MB
  // per render costs page faults and zeroing (a report renders three snapshots of one size).
  std::vector<std::uint8_t> rgba_samples;
  std::vector<float> z_samples;

  Impl() {
    // The renderer draws only into its own framebuffers; the context's buffer just has to exist.
    context = OffscreenContext::create(1, 1);
    shade_program = gl::buildProgram(shaders::kShadeVertex, shaders::kShadeFragment, "shade");
    shadow_program = gl::buildProgram(shaders::kShadowVertex, shaders::kShadowFragment, "shadow");
  }
  ~Impl() {
    context->makeCurrent();
    glDeleteProgram(shade_program);
    glDeleteProgram(shadow_program);
  }

  void drawShadowMap(const RenderScene& scene, const LightProjection& light, int size);
  void drawCamera(const RenderScene& scene, const CameraView& view, const RenderOptions& options,
                  const Vec3& key_dir_W, const LightProjection* light);
  // The drawn camera image, width x height after averaging k x k samples; its depth (centre samples).
  ImageRGB8 readColour(int width, int height, int k);
  ImageDepth readDepth(int width, int height, int k);
};

void Renderer::Impl::drawShadowMap(const RenderScene& scene, const LightProjection& light, int size) {
  shadow_target.bind(size);
  glClear(GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // Slope-scaled offset keeps lit surfaces from shadowing themselves (acne).
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);
  glUseProgram(shadow_program);
  for (const Drawable& d : scene.drawables) {
    const GpuMesh& gpu = meshes.get(d.mesh);
    setMatrix(shadow_program, "u_light_from_geom", toGl(light.clip_from_world * d.X_WG.matrix()));
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  gl::checkError("drawing the shadow map");
}

void Renderer::Impl::drawCamera(const RenderScene& scene, const CameraView& view, const RenderOptions& options,
                                const Vec3& key_dir_W, const LightProjection* light) {
  const CameraIntrinsics& K = view.intrinsics;
  camera_target.bind(K.width, K.height);
  const float background[] = {options.background.r, options.background.g, options.background.b, 1.0f};
  const float no_depth[] = {0, 0, 0, 0};
  const float far_plane = 1.0f;
  glClearBufferfv(GL_COLOR, 0, background);
  glClearBufferfv(GL_COLOR, 1, no_depth);
  glClearBufferfv(GL_DEPTH, 0, &far_plane);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);  // open meshes show their inside; the y flip reverses winding anyway
  glDisable(GL_BLEND);

  const GLuint p = shade_program;
  glUseProgram(p);
  const Eigen::Matrix4d X_CW = view.X_WC.inverse().matrix();
  setMatrix(p, "u_clip_from_world", toGl(clipFromCamera(K) * X_CW));
  setMatrix(p, "u_camera_from_world", toGl(X_CW));
  setMatrix(p, "u_world_rot_camera", Eigen::Matrix3f(view.X_WC.linear().cast<float>()));
  setVec3(p, "u_headlight_dir_W", -view.X_WC.linear().col(2));
  setVec3(p, "u_key_dir_W", key_dir_W);
  setFloat(p, "u_ambient", options.ambient);
  setFloat(p, "u_headlight", options.headlight);
  setFloat(p, "u_key", options.key_light);
  glUniform1i(glGetUniformLocation(p, "u_shadows"), light ? 1 : 0);
  glUniform1i(glGetUniformLocation(p, "u_shadow_map"), 0);
  glActiveTexture(GL_TEXTURE0);
  if (light) {
    glBindTexture(GL_TEXTURE_2D, shadow_target.texture());
    setMatrix(p, "u_light_from_world", toGl(light->clip_from_world));
    setFloat(p, "u_shadow_texel", 1.0 / options.shadow_map_size);
    setFloat(p, "u_normal_offset", 1.5 * light->texel);
  } else {
    setMatrix(p, "u_light_from_world", Eigen::Matrix4f(Eigen::Matrix4f::Identity()));
    setFloat(p, "u_shadow_texel", 0);
    setFloat(p, "u_normal_offset", 0);
  }
  for (const Drawable& d : scene.drawables) {
    const GpuMesh& gpu = meshes.get(d.mesh);
    setMatrix(p, "u_world_from_geom", toGl(d.X_WG.matrix()));
    setMatrix(p, "u_world_rot_geom", Eigen::Matrix3f(d.X_WG.linear().cast<float>()));
    glUniform3f(glGetUniformLocation(p, "u_color"), d.color.r, d.color.g, d.color.b);
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  gl::checkError("drawing the camera image");
}

// Rows come back top first: clipFromCamera maps image row v to window row v.
ImageRGB8 Renderer::Impl::readColour(int width, int height, int k) {
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  if (k == 1) {
    ImageRGB8 rgb(width, height);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data.data());
    return rgb;
  }
  rgba_samples.resize(static_cast<size_t>(width) * k * height * k * 4);
  glReadPixels(0, 0, width * k, height * k, GL_RGBA, GL_UNSIGNED_BYTE, rgba_samples.data());
  return downsample(rgba_samples, width, height, k);
}

// Depth from each pixel's centre sample only: it lies exactly on the pixel centre (k odd), and
// averaging depths across an edge would invent surfaces that are not there.
ImageDepth Renderer::Impl::readDepth(int width, int height, int k) {
  const int sw = width * k, sh = height * k;
  z_samples.resize(static_cast<size_t>(sw) * sh);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, sw, sh, GL_RED, GL_FLOAT, z_samples.data());
  ImageDepth depth(width, height);
  const int c = k / 2;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const float d = z_samples[static_cast<size_t>(v * k + c) * sw + (u * k + c)];
      depth.at(u, v) = d > 0 ? d : kNoDepth;  // 0 is the clear value: near > 0 for any surface
    }
  return depth;
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() = default;

std::string Renderer::glInfo() const {
  return impl_->context->glVersion() + " / " + impl_->context->glRenderer();
}

RenderedImages Renderer::render(const RenderScene& scene, const CameraView& view, const RenderOptions& options) {
  options.validate();
  const CameraIntrinsics& K = view.intrinsics;
  K.validate("camera '" + view.name + "'");
  const long long pixels = static_cast<long long>(K.width) * K.height;
  if (pixels > kMaxImagePixels) {
    std::ostringstream out;
    out << "image " << K.width << "x" << K.height << " has more than " << kMaxImagePixels << " pixels";
    throw InputError(SourceLoc{"camera '" + view.name + "'", 0}, out.str());
  }
  int k = options.supersampling;
  while (k > 1 && (K.width * k > kMaxImageSide || K.height * k > kMaxImageSide || pixels * k * k > kMaxImagePixels))
    k = std::max(1, k - 2);  // keeps k odd when it was (depth needs a centre sample)

  impl_->context->makeCurrent();
  impl_->meshes.purgeExpired();

  const Vec3 key_dir_W = (keyLightFrame(scene.up_W, view.X_WC.linear()) * options.key_direction).normalized();
  LightProjection light;
  const bool shadows = options.shadows && options.key_light > 0 && !scene.drawables.empty();
  if (shadows) {
    light = fitLight(key_dir_W, scene.bounds_W, options.shadow_map_size);
    impl_->drawShadowMap(scene, light, options.shadow_map_size);
  }

  CameraView sampled = view;
  sampled.intrinsics = K.scaledTo(K.width * k, K.height * k);
  impl_->drawCamera(scene, sampled, options, key_dir_W, shadows ? &light : nullptr);

  RenderedImages out;
  out.supersampling = k;
  out.rgb = impl_->readColour(K.width, K.height, k);
  if (options.read_depth) out.depth = impl_->readDepth(K.width, K.height, k);
  gl::checkError("reading the camera image");
  return out;
}

}  // namespace graspsim::render

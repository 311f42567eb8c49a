#include "render/render_scene.h"

#include <map>
#include <tuple>
#include <type_traits>

#include "core/common/error.h"

namespace graspsim::render {

namespace {

// Key identifying a shape's tessellation: kind, sizes, and the mesh object for meshes.
using ShapeKey = std::tuple<int, double, double, double, const void*>;

ShapeKey shapeKey(const Shape& shape) {
  return std::visit(
      [&](const auto& s) -> ShapeKey {
        using T = std::decay_t<decltype(s)>;
        const int kind = static_cast<int>(shape.index());
        if constexpr (std::is_same_v<T, BoxShape>) return {kind, s.size.x(), s.size.y(), s.size.z(), nullptr};
        else if constexpr (std::is_same_v<T, SphereShape>) return {kind, s.radius, 0, 0, nullptr};
        else if constexpr (std::is_same_v<T, CylinderShape> || std::is_same_v<T, CapsuleShape>)
          return {kind, s.radius, s.length, 0, nullptr};
        else return {kind, 0, 0, 0, s.mesh.get()};
      },
      shape);
}

}  // namespace

RenderModel::RenderModel(const SceneModel& model, const TessellationOptions& options)
    : num_frames_(model.frames.size()) {
  std::map<ShapeKey, std::shared_ptr<const RenderMesh>> cache;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    for (size_t g = 0; g < body.geometries.size(); ++g) {
      const Geometry& geom = body.geometries[g];
      auto& mesh = cache[shapeKey(geom.shape)];
      if (!mesh) mesh = std::make_shared<const RenderMesh>(tessellate(geom.shape, options));
      items_.push_back({static_cast<int>(b), static_cast<int>(g), body.frame, mesh, geom.X_BG, geom.color});
    }
  }
}

Eigen::AlignedBox3d boundsInWorld(const RenderMesh& mesh, const Pose& X_WG) {
  Eigen::AlignedBox3d box;
  for (const auto& p : mesh.positions) box.extend(X_WG * p.cast<double>());
  return box;
}

RenderScene makeRenderScene(const RenderModel& render_model, const SceneModel& model, const SimState& state) {
  GRASPSIM_CHECK(render_model.numFrames() == model.frames.size(), "RenderModel was built from another SceneModel");
  GRASPSIM_CHECK(state.X_WF.size() == model.frames.size(), "state.X_WF not computed (run forwardKinematics)");
  RenderScene scene;
  if (model.gravity.norm() > 0) scene.up_W = -model.gravity.normalized();
  scene.drawables.reserve(render_model.items().size());
  for (const auto& item : render_model.items()) {
    Drawable d;
    d.mesh = item.mesh;
    d.X_WG = state.X_WF[item.frame] * item.X_BG;
    d.color = item.color;
    d.body = item.body;
    d.geometry = item.geometry;
    scene.bounds_W.extend(boundsInWorld(*d.mesh, d.X_WG));
    scene.drawables.push_back(std::move(d));
  }
  return scene;
}

RenderScene makeRenderScene(const SceneModel& model, const SimState& state) {
  return makeRenderScene(RenderModel(model), model, state);
}

}  // namespace graspsim::render

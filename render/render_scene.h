// The flat scene the renderer draws: one drawable per geometry, with its world pose and colour.
// Split in two like SceneModel/SimState: a RenderModel tessellates a SceneModel's geometry once
// (shared, immutable, safe to use from many threads), and a RenderScene places it at one SimState,
// which is cheap enough to redo every frame.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "core/common/math.h"
#include "core/scene/geometry.h"
#include "core/scene/model.h"
#include "core/scene/state.h"
#include "render/render_mesh.h"

namespace graspsim::render {

class RenderModel {
 public:
  struct Item {
    int body = -1, geometry = -1;  // indices into model.bodies and body.geometries
    int frame = -1;                // the body's frame, whose world pose places the item
    std::shared_ptr<const RenderMesh> mesh;  // in the geometry frame; shared by equal shapes
    Pose X_BG = Pose::Identity();
    Rgba color;
  };

  // Tessellates every geometry of every body. Equal primitives (same kind and sizes) and geometries
  // using the same mesh object share one RenderMesh, so the renderer uploads each once.
  explicit RenderModel(const SceneModel& model, const TessellationOptions& options = {});

  const std::vector<Item>& items() const { return items_; }
  size_t numFrames() const { return num_frames_; }

 private:
  std::vector<Item> items_;
  size_t num_frames_ = 0;  // of the SceneModel it was built from, to catch mismatched states
};

struct Drawable {
  std::shared_ptr<const RenderMesh> mesh;
  Pose X_WG = Pose::Identity();  // pose of the mesh's frame in the world
  Rgba color;                    // alpha is ignored for now: everything is drawn opaque
  int body = -1, geometry = -1;  // where it came from (-1: not from the scene, e.g. a marker)
};

struct RenderScene {
  std::vector<Drawable> drawables;
  Vec3 up_W = Vec3::UnitZ();   // "up" for lights: against gravity, or world z without gravity
  Eigen::AlignedBox3d bounds_W;  // of all drawables' vertices (fits the shadow map)
};

// Places the model's items at the state's frame poses (state.X_WF must be current).
RenderScene makeRenderScene(const RenderModel& render_model, const SceneModel& model, const SimState& state);
// Convenience for one-off images: tessellates anew on every call.
RenderScene makeRenderScene(const SceneModel& model, const SimState& state);

// World-frame bounds of a mesh placed at X_WG.
Eigen::AlignedBox3d boundsInWorld(const RenderMesh& mesh, const Pose& X_WG);

}  // namespace graspsim::render

// What the robot sees before planning: the overhead camera image of the scene, the same view of
// the empty workspace (which it knows), and the object blob extracted from the two.
#pragma once

#include <memory>
#include <string>

#include "grasp/planning/approach_planner.h"
#include "grasp/vision/object_blob.h"
#include "render/render_scene.h"
#include "render/renderer.h"

namespace graspsim {

struct Perception {
  render::CameraView camera;
  render::ImageRGB8 image, background;
  render::ImageDepth depth;  // camera z [m] of `image` (the depth planner mode reads it)
  ObjectBlob blob;
  MeasuredHeights heights;   // the object's top from `depth` over the blob
};

// Renders camera `camera_name` in `state` with and without `object_body` and extracts the blob.
Perception perceive(render::Renderer& renderer, const render::RenderModel& render_model, const SceneModel& model,
                    const SimState& state, int object_body, const std::string& camera_name = "overhead",
                    const BlobOptions& options = {});

}  // namespace graspsim

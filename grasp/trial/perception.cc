#include "grasp/trial/perception.h"

#include <algorithm>

#include "grasp/vision/depth_heights.h"

namespace graspsim {

Perception perceive(render::Renderer& renderer, const render::RenderModel& render_model, const SceneModel& model,
                    const SimState& state, int object_body, const std::string& camera_name, const BlobOptions& options) {
  Perception p;
  p.camera = render::cameraViewFromSensor(model, state, camera_name);
  render::RenderScene with = render::makeRenderScene(render_model, model, state);
  render::RenderScene without = with;
  without.drawables.erase(std::remove_if(without.drawables.begin(), without.drawables.end(),
                                         [&](const render::Drawable& d) { return d.body == object_body; }),
                          without.drawables.end());
  render::RenderedImages seen = renderer.render(with, p.camera);
  p.image = std::move(seen.rgb);
  p.depth = std::move(seen.depth);
  p.background = renderer.render(without, p.camera).rgb;
  p.blob = extractObjectBlob(p.image, p.background, p.camera, options);
  p.heights = measureObjectHeights(p.depth, p.blob, p.camera, options.table_height);
  return p;
}

}  // namespace graspsim

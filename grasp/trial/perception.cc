#include "grasp/trial/perception.h"

#include <algorithm>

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
  p.image = renderer.render(with, p.camera).rgb;
  p.background = renderer.render(without, p.camera).rgb;
  p.blob = extractObjectBlob(p.image, p.background, p.camera, options);
  return p;
}

}  // namespace graspsim

#include "grasp/trial/support_modes.h"

#include "grasp/support/support_modes_file.h"

namespace graspsim {

double objectHeight(const SceneModel& model, int body, const Pose& X_WB) { return bodyTopHeight(model, body, X_WB); }

ObjectModes objectSupportModes(const ObjectScene& scene) {
  const SceneModel& m = *scene.model;
  ObjectModes out;
  if (!scene.support_file.empty()) {
    const std::string& path = scene.support_file;
    const auto stored = readSupportModesFile(path);
    if (stored && stored->geometry_key == supportGeometryKey(m, scene.object_body)) {
      out.modes = *stored;
      out.source = SupportModesSource::File;
      return out;
    }
    out.note = stored ? path + " is stale (the object changed): run `graspsim support --write`" : "no " + path;
  } else {
    out.note = "a --mesh object: computed for this trial";
  }
  out.modes = computeObjectSupportModes(scene.model, scene.object_body);
  return out;
}

std::vector<SupportMode> supportModes(const ObjectScene& scene) {
  return objectSupportModes(scene).modes.modes;
}

SupportMode supportModeOrThrow(const ObjectScene& scene, int support, const std::string& option) {
  const std::vector<SupportMode> modes = supportModes(scene);
  if (support < 0 || support >= static_cast<int>(modes.size()))
    throw InputError(SourceLoc{option, 0}, "object '" + scene.source.label() + "' has " + std::to_string(modes.size()) +
                                               " distinct support mode(s) (0.." + std::to_string(modes.size() - 1) +
                                               "); support " + std::to_string(support) + " is not a distinct mode");
  return modes[support];
}

}  // namespace graspsim

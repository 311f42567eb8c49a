// The object's support modes for trials and plans (docs/support-poses.md): the same for every
// engine. A database or foreign object's come from its committed file (scene.support_file) when
// that is current for its geometry; otherwise (a --mesh object, a new or changed object) they are
// computed here with the same function that writes the files, so a trial's
// modes never depend on whether the file was there.
#pragma once

#include <string>
#include <vector>

#include "grasp/support/object_support_modes.h"
#include "grasp/trial/object_scene.h"

namespace graspsim {

// Where a trial's modes came from.
enum class SupportModesSource { File, Computed };

struct ObjectModes {
  ObjectSupportModes modes;
  SupportModesSource source = SupportModesSource::Computed;
  std::string note;  // why they were computed ("no file", "file is stale"); empty from a file
};

ObjectModes objectSupportModes(const ObjectScene& scene);

// The modes only (objectSupportModes(...).modes.modes).
std::vector<SupportMode> supportModes(const ObjectScene& scene);

// The mode `support` of the object; InputError naming `option` when it has no such distinct mode.
SupportMode supportModeOrThrow(const ObjectScene& scene, int support, const std::string& option);

// Height of the object's highest point in a pose.
double objectHeight(const SceneModel& model, int body, const Pose& X_WB);

}  // namespace graspsim

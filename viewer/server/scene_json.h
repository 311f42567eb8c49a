// The viewer's scene and frame JSON (docs/http-api.md): geometry sent once, frames many times.
// Recorded and live frames go through the same frameToJson, so they have one shape.
#pragma once

#include <nlohmann/json.hpp>

#include "core/scene/model.h"
#include "core/sim/recording.h"

namespace graspsim::viewer {

// The scene's bodies in the recording header's body order (bodies the header does not name are
// left out), its joints, tactile pads (pad pose in its body) and the frame count / end time.
nlohmann::json sceneToJson(const SceneModel& model, const Recording& recording);

nlohmann::json frameToJson(const RecordedFrame& frame);

}  // namespace graspsim::viewer

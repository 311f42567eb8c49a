// graspsim.Scene: an immutable, validated scene (core/scene/model.h) shared by the simulators made
// from it.
#pragma once

#include "core/scene/model.h"

namespace graspsim::python {

struct Scene {
  SceneModelPtr model;
};

}  // namespace graspsim::python

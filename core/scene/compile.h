// SceneSpec -> SceneModel: resolve names, check every value, compute what was left implicit
// (mass properties from geometry, frame order, device membership). All problems are collected
// and thrown together as one InputError.
#pragma once

#include "core/scene/model.h"
#include "core/scene/spec.h"

namespace graspsim {

SceneModelPtr compileScene(const SceneSpec& spec);

}  // namespace graspsim

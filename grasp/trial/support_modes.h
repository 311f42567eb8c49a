// The object's support modes for trials (docs/method.md "Evaluation": each object's three most
// probable resting poses, checked by letting it settle in the physics engine).
#pragma once

#include <string>
#include <vector>

#include "core/physics/physics_config.h"
#include "grasp/trial/object_scene.h"

namespace graspsim {

struct SupportMode {
  int rank = 0;              // 0 = most probable
  Pose X_WB = Pose::Identity();  // object pose on the table centre
  double probability = 0;
  double height = 0;         // [m] of the object's top above the table in this pose
  bool verified = false;     // it stayed put when released in the engine
  double settle_rotation = 0;  // [rad] how much it turned while settling
  double settle_shift = 0;     // [m] how far it moved
};

// Up to `count` modes, most probable first. With `engine` non-empty, each candidate pose is
// released in that engine for `settle_time`; poses that tip over are dropped (the next probable
// one takes their place) and the settled pose is what the trial uses.
std::vector<SupportMode> supportModes(const ObjectScene& scene, int count, const std::string& engine = "",
                                      double settle_time = 1.0);

// Height of the object's highest point in a pose.
double objectHeight(const SceneModel& model, int body, const Pose& X_WB);

}  // namespace graspsim

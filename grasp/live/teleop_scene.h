// What a teleoperated simulation runs on: a scene with the LWA3 arm and the SDH hand, optionally an
// object to grasp, and the start state (the hand above the object, open). Built from a database or
// mesh object as a trial builds its scene, or from any scene file that has the arm and the hand.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/scene/model.h"
#include "core/scene/state.h"
#include "grasp/planning/hand_model.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {

struct TeleopScene {
  SceneModelPtr model;
  std::string scene_file;  // the scene XML (recordings copy it beside their frames)
  int object = -1;         // the body to grasp, -1: none
  int arm = -1;            // the arm's device
  int flange = -1;         // the arm's flange frame (IK target)
  HandModel hand;
  SimState start;          // robot and object at the start (and after a reset)
};

// The trial's object scene for cfg.object in its support mode (scene.xml written into out_dir),
// the hand open in the parallel pre-shape above the object, pointing down, its fingers' planned touch
// points `clearance` [m] above the object's top.
TeleopScene teleopSceneForObject(const TrialConfig& cfg, const std::string& asset_dir, const std::string& out_dir,
                                 double clearance = 0.05);
// Any scene file with the planner's arm and flange and the SDH (InputError naming what is missing);
// the arm in the planner's home pose, every other joint and body as the scene declares; the object
// is the scene's one free rigid body (none when it has several).
TeleopScene teleopSceneFromFile(SceneModelPtr model, const std::string& scene_file, const PlannerConfig& planner);

}  // namespace graspsim

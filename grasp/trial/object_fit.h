// What a user bringing a mesh should hear before the trial: what the import repaired, where the
// object's inertia comes from, and whether its size is within what the SDH can grasp.
#pragma once

#include <string>
#include <vector>

#include "grasp/planning/hand_model.h"
#include "grasp/trial/object_scene.h"

namespace graspsim {

// The hand's reach across an object, from its kinematics (HandModel), with all fingers on the
// planned closing motion (ClosingConfig) seen from above: `open` is the largest distance between
// two planned touch points in the pre-shape over the knuckle range, `closed` the smallest largest
// distance between them while closing (the fingertips cannot hold anything narrower).
struct HandSpan {
  double open = 0;    // [m]
  double closed = 0;  // [m]
};
HandSpan handSpan(const HandModel& hand);

// Lines for --mesh objects ("note: ..." or "warning: ..."): the repair, the inertia note, and a
// warning when the object is outside the span (its smallest bounding-box extent wider than
// `open`, or its largest narrower than `closed`). Empty for database objects.
std::vector<std::string> meshObjectNotes(const ObjectScene& scene, const HandSpan& span);

}  // namespace graspsim

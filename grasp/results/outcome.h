// How a trial ended: the outcome taxonomy (RobWorkSim's, extended), one enum with one string table.
// The strings are the JSON values of result.json's "outcome" (docs/results-format.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace graspsim {

enum class Outcome {
  Success,             // lifted and held with slip under the threshold
  ObjectSlipped,       // held, but it moved more than the slip threshold in the hand
  ObjectDropped,       // not held after the lift and hold
  ObjectMissed,        // no hand contact when closing ended
  LiftUnreachable,     // grasped, but the arm's IK cannot raise the flange half the lift height
  NoApproach,          // the camera saw no object, or the planner found no approach
  Unreachable,         // every verified candidate was out of the arm's reach
  CollisionInitially,  // the hand touches the object at the start of the approach
  SimulationFailure,   // the engine blew up (NaN, explosion, deep penetration)
  Timeout,             // the wall-clock limit was reached
  Crashed,             // an unexpected error ended the trial
  Invalid,             // the trial's configuration or object was refused
};

// "success", "object_slipped", ...
const char* outcomeName(Outcome outcome);
// The enum for a name, or nothing for an unknown one.
std::optional<Outcome> parseOutcome(const std::string& name);
// Every outcome, in declaration order.
const std::vector<Outcome>& allOutcomes();

}  // namespace graspsim

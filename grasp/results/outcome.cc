#include "grasp/results/outcome.h"

#include <utility>

namespace graspsim {

namespace {

const std::pair<Outcome, const char*> kNames[] = {
    {Outcome::Success, "success"},
    {Outcome::ObjectSlipped, "object_slipped"},
    {Outcome::ObjectDropped, "object_dropped"},
    {Outcome::ObjectMissed, "object_missed"},
    {Outcome::LiftUnreachable, "lift_unreachable"},
    {Outcome::NoApproach, "no_approach"},
    {Outcome::Unreachable, "unreachable"},
    {Outcome::CollisionInitially, "collision_initially"},
    {Outcome::SimulationFailure, "simulation_failure"},
    {Outcome::Timeout, "timeout"},
    {Outcome::Crashed, "crashed"},
    {Outcome::Invalid, "invalid"},
};

}  // namespace

const char* outcomeName(Outcome outcome) {
  for (const auto& [o, name] : kNames)
    if (o == outcome) return name;
  return "crashed";  // unreachable: every enumerator is in the table
}

std::optional<Outcome> parseOutcome(const std::string& name) {
  for (const auto& [o, n] : kNames)
    if (name == n) return o;
  return std::nullopt;
}

const std::vector<Outcome>& allOutcomes() {
  static const std::vector<Outcome> all = [] {
    std::vector<Outcome> v;
    for (const auto& entry : kNames) v.push_back(entry.first);
    return v;
  }();
  return all;
}

}  // namespace graspsim

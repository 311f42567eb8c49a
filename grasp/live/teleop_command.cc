#include "grasp/live/teleop_command.h"

#include <array>
#include <utility>

#include "core/io/strict_json.h"

namespace graspsim {

namespace {

constexpr double kMaxStep = 0.2;      // [m] one move at most (keys and sticks send small steps)
constexpr double kMaxYawStep = 1.0;   // [rad]
constexpr double kMaxLift = 0.3;      // [m]

const std::array<std::pair<TeleopVerb, const char*>, 8>& verbNames() {
  static const std::array<std::pair<TeleopVerb, const char*>, 8> names = {{{TeleopVerb::Move, "move"},
                                                                            {TeleopVerb::Preshape, "preshape"},
                                                                            {TeleopVerb::Open, "open"},
                                                                            {TeleopVerb::Close, "close"},
                                                                            {TeleopVerb::Tactile, "tactile"},
                                                                            {TeleopVerb::Lift, "lift"},
                                                                            {TeleopVerb::Reset, "reset"},
                                                                            {TeleopVerb::Record, "record"}}};
  return names;
}

}  // namespace

const char* teleopVerbName(TeleopVerb v) {
  for (const auto& [verb, name] : verbNames())
    if (verb == v) return name;
  return "?";
}

TeleopCommand parseTeleopCommand(const nlohmann::json& body) {
  FieldReader r(body, FieldPath("command"));
  std::vector<std::string> choices;
  for (const auto& entry : verbNames()) choices.push_back(entry.second);
  const std::string name = r.choice("cmd", choices, "");
  if (name.empty()) r.error("cmd", "required (one of move, preshape, open, close, tactile, lift, reset, record)");
  TeleopCommand c;
  for (const auto& [verb, verb_name] : verbNames())
    if (name == verb_name) c.verb = verb;
  const NumberRange step{-kMaxStep, kMaxStep}, yaw{-kMaxYawStep, kMaxYawStep};
  switch (c.verb) {
    case TeleopVerb::Move:
      c.dx = r.number("dx", 0.0, step);
      c.dy = r.number("dy", 0.0, step);
      c.dz = r.number("dz", 0.0, step);
      c.dyaw = r.number("dyaw", 0.0, yaw);
      break;
    case TeleopVerb::Preshape: c.phi = r.number("phi", NumberRange{-3.2, 3.2}); break;
    case TeleopVerb::Lift: c.height = r.number("height", 0.10, NumberRange{0, kMaxLift, true, false}); break;
    case TeleopVerb::Tactile:
    case TeleopVerb::Record: c.on = r.boolean("on", true); break;
    default: break;
  }
  r.finish();
  return c;
}

}  // namespace graspsim

// The commands of a teleoperated (live) simulation (`graspsim live`, docs/http-api.md "Live
// control"): one typed definition, read from the JSON body of POST /api/live/command in one place.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace graspsim {

enum class TeleopVerb {
  Move,      // the palm by (dx, dy, dz) [m] in the world and dyaw [rad] about the world vertical, by arm IK
  Preshape,  // the knuckle angle phi [rad] (0: parallel fingers, pi/3: the three fingers evenly spread)
  Open,      // the fingers back to the open pre-shape; stops any grasp controller
  Close,     // the closing motion without tactile data (the method's case 1), gripping once it stops
  Tactile,   // on: the tactile grasp controller (case 2, eq. 5) from the hand as it is; off: it stops and the hand holds
  Lift,      // the palm straight up by `height` [m] (default 0.10) at the trial's lift speed
  Reset,     // the scene back to its start: robot at home, hand open, object where it stood
  Record,    // on: a new recording (its own trial directory); off: it is closed
};

struct TeleopCommand {
  TeleopVerb verb = TeleopVerb::Move;
  double dx = 0, dy = 0, dz = 0;  // [m] Move
  double dyaw = 0;                // [rad] Move
  double phi = 0;                 // [rad] Preshape
  double height = 0.10;           // [m] Lift
  bool on = true;                 // Tactile, Record
};

const char* teleopVerbName(TeleopVerb v);

// {"cmd": "move", "dx": 0.01} etc. Unknown commands or fields, wrong types and values out of range
// (a move of more than 0.2 m or 1 rad at once, a lift outside (0, 0.3] m) are InputErrors naming the field.
TeleopCommand parseTeleopCommand(const nlohmann::json& body);

}  // namespace graspsim

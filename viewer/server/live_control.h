// A live simulation that the browser drives (`graspsim live`, docs/http-api.md "Live control"):
// what the server needs of it, without knowing what it simulates. Commands come in as JSON through
// the CommandGate (token, Origin, rate); the answers are the simulation's.
#pragma once

#include <functional>
#include <utility>

#include <nlohmann/json.hpp>

#include "viewer/server/command_gate.h"

namespace graspsim::viewer {

struct LiveControl {
  CommandPolicy policy;
  // One command's JSON body -> the HTTP status and the answer: 200 done, 422 the simulation cannot
  // execute it (the answer says why), 400 malformed. Called on a request worker; may block until
  // the simulation reaches its next step.
  std::function<std::pair<int, nlohmann::json>(const nlohmann::json& command)> execute;
  nlohmann::json scene;                    // GET /api/live/scene: the scene JSON of docs/http-api.md
  std::function<nlohmann::json()> status;  // GET /api/live/status: the simulation's status now
};

}  // namespace graspsim::viewer

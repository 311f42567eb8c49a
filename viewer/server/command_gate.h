// Who may command a live simulation (POST /api/live/command, `graspsim live`; docs/http-api.md
// "Live control"): the per-run token printed in the URL at start (header X-Graspsim-Token or query
// token=), compared in constant time; an Origin, when the client sends one, exactly the server's
// own (http:// and the Host the request names, which the request policy has checked is loopback);
// a JSON body of bounded size; and at most so many commands per second. Checked on the request head,
// before any body is read.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "viewer/server/request_head.h"

namespace graspsim::viewer {

struct CommandPolicy {
  std::string token;             // per run; empty: every command is refused
  double max_per_second = 50;    // [1/s] sustained command rate; 429 beyond
  double burst = 50;             // commands that may arrive at once after a quiet second
  std::size_t max_body = 4096;   // [bytes] a command's JSON; 413 beyond
};

// Equal strings, in time that depends only on their lengths (a wrong token's prefix is not timed).
bool constantTimeEquals(std::string_view a, std::string_view b);

class CommandGate {
 public:
  explicit CommandGate(CommandPolicy policy);
  const CommandPolicy& policy() const { return policy_; }
  // nullopt: admit. 401 without the token or with a wrong one, 403 for a foreign Origin (or a
  // browser saying the request is cross-site), 415 for a body that is not declared JSON, 429 beyond
  // the rate (only admitted commands count: refused ones cannot use up the owner's rate).
  std::optional<HeadError> admit(const RequestHead& head);

 private:
  bool takeFromBucket();
  CommandPolicy policy_;
  std::mutex mutex_;
  double tokens_;  // commands that may go now
  std::chrono::steady_clock::time_point last_refill_;
};

}  // namespace graspsim::viewer

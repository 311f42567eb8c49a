// graspsim's rules for a request head before anything serves it (docs/http-api.md): GET and HEAD
// only, no body, one Host that names loopback when the server is bound there, at most one byte
// range. Refused requests are answered here and their connection closed: a body left unread on a
// kept-alive connection would otherwise be read as the next request.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "viewer/server/command_gate.h"
#include "viewer/server/request_head.h"

namespace graspsim::viewer {

// The one path that takes a POST, when the server runs a live simulation (`commands` given).
constexpr const char* kCommandPath = "/api/live/command";

// Checks `head` and rewrites it for the router: drops fields the router must not trust or act on
// (Content-Length: 0, Expect, REMOTE_ADDR-style names the router sets itself) and a Range header
// that is not exactly one byte range (the full answer is sent instead, once). nullopt: serve it.
// With `commands`, a POST to kCommandPath with a Content-Length body of at most its max_body is
// admitted when the gate admits it (its Content-Length is kept: the front reads that many bytes).
std::optional<HeadError> admitRequest(RequestHead& head, bool loopback_only, CommandGate* commands = nullptr);
// [bytes] the body an admitted request carries (its Content-Length; 0 for GET and HEAD).
std::size_t admittedBodyLength(const RequestHead& head);

// Headers on every answer: no sniffing, no embedding by other sites, no caching.
const std::vector<std::pair<std::string, std::string>>& securityHeaders();

// A whole HTTP/1.1 answer refusing a request: status, `Connection: close`, the security headers
// (and `Allow` for 405), body {"error": message}.
std::string refusalAnswer(const HeadError& refusal);

}  // namespace graspsim::viewer

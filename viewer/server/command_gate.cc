#include "viewer/server/command_gate.h"

#include <algorithm>
#include <cctype>

namespace graspsim::viewer {

namespace {

// The value of `key` in the target's query (no decoding: tokens are hex), or nullopt.
std::optional<std::string> queryValue(const std::string& target, const std::string& key) {
  const size_t q = target.find('?');
  if (q == std::string::npos) return std::nullopt;
  std::string_view rest = std::string_view(target).substr(q + 1);
  while (!rest.empty()) {
    const size_t amp = rest.find('&');
    const std::string_view pair = rest.substr(0, amp);
    if (pair.substr(0, key.size() + 1) == key + "=") return std::string(pair.substr(key.size() + 1));
    if (amp == std::string_view::npos) break;
    rest.remove_prefix(amp + 1);
  }
  return std::nullopt;
}

std::string lower(std::string a) {
  std::transform(a.begin(), a.end(), a.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return a;
}

}  // namespace

bool constantTimeEquals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

CommandGate::CommandGate(CommandPolicy policy)
    : policy_(std::move(policy)), tokens_(policy_.burst), last_refill_(std::chrono::steady_clock::now()) {}

bool CommandGate::takeFromBucket() {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  tokens_ = std::min(policy_.burst, tokens_ + policy_.max_per_second * std::chrono::duration<double>(now - last_refill_).count());
  last_refill_ = now;
  if (tokens_ < 1) return false;
  tokens_ -= 1;
  return true;
}

std::optional<HeadError> CommandGate::admit(const RequestHead& head) {
  const auto header_tokens = head.values("X-Graspsim-Token");
  const std::optional<std::string> token = header_tokens.size() == 1 ? header_tokens.front() : queryValue(head.target, "token");
  if (policy_.token.empty() || !token || !constantTimeEquals(*token, policy_.token))
    return HeadError{401, "a live command needs this run's token (the one in the URL graspsim live printed)"};
  // A browser always sends Origin with a POST: it must be this server's own page. Clients that are
  // no browser (curl, scripts) send none and are trusted with the token alone.
  const auto origins = head.values("Origin");
  const auto hosts = head.values("Host");
  if (origins.size() > 1 || (origins.size() == 1 && (hosts.size() != 1 || lower(origins.front()) != lower("http://" + hosts.front()))))
    return HeadError{403, "live commands are accepted only from this server's own page"};
  const auto site = head.values("Sec-Fetch-Site");
  if (!site.empty() && site.front() != "same-origin") return HeadError{403, "live commands are accepted only from this server's own page"};
  const auto types = head.values("Content-Type");
  if (types.size() != 1 || types.front().rfind("application/json", 0) != 0)
    return HeadError{415, "a live command is a JSON body (Content-Type: application/json)"};
  if (!takeFromBucket())
    return HeadError{429, "more than " + std::to_string(static_cast<int>(policy_.max_per_second)) + " commands per second; slow down"};
  return std::nullopt;
}

}  // namespace graspsim::viewer

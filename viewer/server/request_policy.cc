#include "viewer/server/request_policy.h"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "viewer/server/loopback.h"

namespace graspsim::viewer {

namespace {

bool isDigits(const std::string& s) {
  return !s.empty() && s.size() <= 15 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// bytes=a-b, bytes=a- or bytes=-n: one range, numbers of at most 15 digits, a <= b.
bool isSingleByteRange(const std::string& v) {
  if (v.rfind("bytes=", 0) != 0) return false;
  const std::string spec = v.substr(6);
  const size_t dash = spec.find('-');
  if (dash == std::string::npos) return false;
  const std::string first = spec.substr(0, dash), last = spec.substr(dash + 1);
  if (first.empty()) return isDigits(last);
  if (!isDigits(first) || !(last.empty() || isDigits(last))) return false;
  return last.empty() || std::stoll(first) <= std::stoll(last);
}

std::optional<HeadError> checkBody(const RequestHead& head) {
  const auto lengths = head.values("Content-Length");
  const bool body = !head.values("Transfer-Encoding").empty() ||
                    std::any_of(lengths.begin(), lengths.end(), [](const std::string& l) { return l != "0"; });
  if (body) return HeadError{413, "requests carry no body here"};
  return std::nullopt;
}

std::optional<HeadError> checkHost(const RequestHead& head, bool loopback_only) {
  const auto hosts = head.values("Host");
  if (hosts.size() != 1) return HeadError{400, "a request names its Host once"};
  // Bound to loopback, only loopback names are valid hosts: a page elsewhere cannot reach the
  // server through DNS rebinding (its requests carry its own domain name).
  if (loopback_only && !isLoopbackHost(hosts.front()))
    return HeadError{403, "this server answers only to localhost, 127.0.0.0/8 and [::1]"};
  return std::nullopt;
}

std::string pathOf(const std::string& target) { return target.substr(0, target.find('?')); }

// A command's body: exactly one Content-Length, no Transfer-Encoding, at most `max_body` bytes.
std::optional<HeadError> checkCommandBody(const RequestHead& head, std::size_t max_body) {
  const auto lengths = head.values("Content-Length");
  if (!head.values("Transfer-Encoding").empty() || lengths.size() != 1 || !isDigits(lengths.front()))
    return HeadError{411, "a live command is sent with one Content-Length (no Transfer-Encoding)"};
  if (std::stoull(lengths.front()) > max_body)
    return HeadError{413, "a live command is at most " + std::to_string(max_body) + " bytes"};
  return std::nullopt;
}

std::optional<HeadError> admitCommand(RequestHead& head, bool loopback_only, CommandGate& commands) {
  if (auto e = checkHost(head, loopback_only)) return e;
  if (auto e = checkCommandBody(head, commands.policy().max_body)) return e;
  if (auto e = commands.admit(head)) return e;
  for (const char* name : {"Expect", "Range", "REMOTE_ADDR", "REMOTE_PORT", "LOCAL_ADDR", "LOCAL_PORT"}) head.remove(name);
  return std::nullopt;
}

const char* reason(int status) {
  static const std::map<int, const char*> reasons = {
      {400, "Bad Request"},      {401, "Unauthorized"},      {403, "Forbidden"},  {405, "Method Not Allowed"},
      {411, "Length Required"},  {415, "Unsupported Media Type"}, {429, "Too Many Requests"},
      {408, "Request Timeout"},  {413, "Content Too Large"}, {414, "URI Too Long"},
      {431, "Request Header Fields Too Large"}, {503, "Service Unavailable"}, {505, "HTTP Version Not Supported"}};
  const auto it = reasons.find(status);
  return it == reasons.end() ? "Error" : it->second;
}

}  // namespace

std::optional<HeadError> admitRequest(RequestHead& head, bool loopback_only, CommandGate* commands) {
  if (commands && head.method == "POST" && pathOf(head.target) == kCommandPath) return admitCommand(head, loopback_only, *commands);
  if (head.method != "GET" && head.method != "HEAD")
    return HeadError{405, commands ? "only GET and HEAD are served, and POST to " + std::string(kCommandPath) : "only GET and HEAD are served"};
  if (auto e = checkBody(head)) return e;
  if (auto e = checkHost(head, loopback_only)) return e;
  for (const char* name : {"Content-Length", "Expect", "REMOTE_ADDR", "REMOTE_PORT", "LOCAL_ADDR", "LOCAL_PORT"}) head.remove(name);
  const auto ranges = head.values("Range");
  if (ranges.size() != 1 || !isSingleByteRange(ranges.front())) head.remove("Range");
  return std::nullopt;
}

std::size_t admittedBodyLength(const RequestHead& head) {
  const auto lengths = head.values("Content-Length");
  return head.method == "POST" && lengths.size() == 1 && isDigits(lengths.front()) ? std::stoull(lengths.front()) : 0;
}

const std::vector<std::pair<std::string, std::string>>& securityHeaders() {
  static const std::vector<std::pair<std::string, std::string>> headers = {
      {"X-Content-Type-Options", "nosniff"},
      {"Cross-Origin-Resource-Policy", "same-origin"},  // other sites' pages cannot embed or probe our files
      {"Cache-Control", "no-store"}};
  return headers;
}

std::string refusalAnswer(const HeadError& refusal) {
  const std::string body = nlohmann::json{{"error", refusal.message}}.dump();
  std::string out = "HTTP/1.1 " + std::to_string(refusal.status) + " " + reason(refusal.status) + "\r\n";
  out += "Content-Type: application/json; charset=utf-8\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  out += "Connection: close\r\n";
  if (refusal.status == 405) out += "Allow: GET, HEAD\r\n";
  if (refusal.status == 429) out += "Retry-After: 1\r\n";
  for (const auto& [name, value] : securityHeaders()) out += name + ": " + value + "\r\n";
  return out + "\r\n" + body;
}

}  // namespace graspsim::viewer

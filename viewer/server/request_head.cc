#include "viewer/server/request_head.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace graspsim::viewer {

namespace {

bool isTokenChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("!#$%&'*+-.^_`|~", c) != nullptr;
}

bool isToken(std::string_view s) { return !s.empty() && std::all_of(s.begin(), s.end(), isTokenChar); }

// Field values: visible ASCII, spaces, tabs and obs-text (bytes >= 0x80); no other control bytes.
bool isFieldValue(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u == '\t' || (u >= 0x20 && u != 0x7f);
  });
}

bool sameName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool parseRequestLine(std::string_view line, RequestHead& h, HeadError& error) {
  const size_t a = line.find(' '), b = a == std::string_view::npos ? a : line.find(' ', a + 1);
  if (b == std::string_view::npos || line.find(' ', b + 1) != std::string_view::npos) {
    error = {400, "the request line is not 'METHOD target HTTP/1.1'"};
    return false;
  }
  h.method = line.substr(0, a);
  h.target = line.substr(a + 1, b - a - 1);
  h.version = line.substr(b + 1);
  const bool visible = std::all_of(h.target.begin(), h.target.end(), [](char c) { return c > 0x20 && c < 0x7f; });
  if (!isToken(h.method) || h.target.empty() || h.target.front() != '/' || !visible) {
    error = {400, "the request line's method or target is malformed (the target is a path: /...)"};
    return false;
  }
  if (h.version != "HTTP/1.1" && h.version != "HTTP/1.0") {
    error = h.version.rfind("HTTP/", 0) == 0 ? HeadError{505, "only HTTP/1.0 and HTTP/1.1 are served"}
                                             : HeadError{400, "the request line has no HTTP version"};
    return false;
  }
  return true;
}

bool parseField(std::string_view line, RequestHead& h, HeadError& error) {
  const size_t colon = line.find(':');
  const std::string_view name = line.substr(0, colon), value = colon == std::string_view::npos ? "" : trim(line.substr(colon + 1));
  if (colon == std::string_view::npos || !isToken(name) || !isFieldValue(value)) {
    error = {400, "a header field is malformed (not 'Name: value', a folded line, or control bytes)"};
    return false;
  }
  h.fields.emplace_back(name, value);
  return true;
}

}  // namespace

std::optional<HeadError> HeadScanner::checkLine(std::size_t length) const {
  if (lines_ == 0 && length > limits_.max_request_line)
    return HeadError{414, "the request line is longer than " + std::to_string(limits_.max_request_line) + " bytes"};
  if (lines_ > 0 && length > limits_.max_field_line)
    return HeadError{431, "a header field is longer than " + std::to_string(limits_.max_field_line) + " bytes"};
  return std::nullopt;
}

std::size_t HeadScanner::scan(std::string_view bytes, std::optional<HeadError>& error) {
  for (; scanned_ < bytes.size(); ++scanned_) {
    if (scanned_ >= limits_.max_head) {
      error = HeadError{431, "the request head is longer than " + std::to_string(limits_.max_head) + " bytes"};
      return 0;
    }
    if (bytes[scanned_] != '\n') continue;
    if (scanned_ == line_start_ || bytes[scanned_ - 1] != '\r') {
      error = HeadError{400, "request lines end with CRLF"};
      return 0;
    }
    const std::size_t length = scanned_ + 1 - line_start_;
    if (length == 2) {
      if (lines_ > 0) return scanned_ + 1;
      error = HeadError{400, "the request line is missing"};
      return 0;
    }
    if ((error = checkLine(length))) return 0;
    if (++lines_ > 1 + limits_.max_fields) {
      error = HeadError{431, "more than " + std::to_string(limits_.max_fields) + " header fields"};
      return 0;
    }
    line_start_ = scanned_ + 1;
  }
  error = checkLine(bytes.size() - line_start_);
  return 0;
}

std::vector<std::string> RequestHead::values(std::string_view name) const {
  std::vector<std::string> out;
  for (const auto& [n, v] : fields)
    if (sameName(n, name)) out.push_back(v);
  return out;
}

void RequestHead::remove(std::string_view name) {
  fields.erase(std::remove_if(fields.begin(), fields.end(), [&](const auto& f) { return sameName(f.first, name); }), fields.end());
}

std::string RequestHead::serialize() const {
  std::string out = method + " " + target + " " + version + "\r\n";
  for (const auto& [n, v] : fields) out += n + ": " + v + "\r\n";
  return out + "\r\n";
}

std::optional<RequestHead> parseHead(std::string_view head, HeadError& error) {
  RequestHead h;
  size_t end = head.find("\r\n");
  if (end == std::string_view::npos || !parseRequestLine(head.substr(0, end), h, error)) return std::nullopt;
  for (size_t pos = end + 2; pos < head.size(); pos = end + 2) {
    end = head.find("\r\n", pos);
    if (end == std::string_view::npos) {
      error = {400, "the request head does not end with a blank line"};
      return std::nullopt;
    }
    if (end == pos) return h;  // the blank line
    if (!parseField(head.substr(pos, end - pos), h, error)) return std::nullopt;
  }
  error = {400, "the request head does not end with a blank line"};
  return std::nullopt;
}

}  // namespace graspsim::viewer

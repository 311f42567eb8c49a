// An HTTP/1.1 request head (request line and header fields) read and checked by graspsim itself,
// with its size and field count bounded while the bytes arrive: cpp-httplib 0.11 buffers a whole
// header line, however long, before it looks at it, so the server hands it only heads that passed
// here (viewer/server/connection_front.h), re-written from the parsed fields.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace graspsim::viewer {

struct HeadLimits {
  // cpp-httplib's compiled-in limits for the request line and a field line are 8192 bytes too.
  std::size_t max_request_line = 8192;  // [bytes] with its CRLF; 414 beyond
  std::size_t max_field_line = 8192;    // [bytes] one header field line; 431 beyond
  std::size_t max_head = 32768;         // [bytes] request line + fields + blank line (room for big localhost cookies); 431 beyond
  std::size_t max_fields = 64;          // header fields; 431 beyond
};

// Why a head is refused: the status to answer with and a message for the JSON error body.
struct HeadError {
  int status = 400;
  std::string message;
};

// Finds where a head ends in a connection's received bytes, looking at each byte once however the
// bytes are split across reads, and stops as soon as a limit is passed (before the rest arrives).
class HeadScanner {
 public:
  explicit HeadScanner(HeadLimits limits) : limits_(limits) {}
  // `bytes`: everything received since the head began (the same buffer, grown). The head's length
  // (through its blank line) once complete, 0 while incomplete; `error` set when it is refused.
  std::size_t scan(std::string_view bytes, std::optional<HeadError>& error);
  void reset() { *this = HeadScanner(limits_); }

 private:
  std::optional<HeadError> checkLine(std::size_t length) const;  // the current line, `length` bytes so far
  HeadLimits limits_;
  std::size_t scanned_ = 0;     // bytes looked at
  std::size_t line_start_ = 0;  // where the current line begins
  std::size_t lines_ = 0;       // complete lines so far (request line + fields)
};

struct RequestHead {
  std::string method;
  std::string target;   // origin-form: /path?query
  std::string version;  // HTTP/1.0 or HTTP/1.1
  std::vector<std::pair<std::string, std::string>> fields;  // as sent, in order; values trimmed

  // Fields named `name` (case-insensitive).
  std::vector<std::string> values(std::string_view name) const;
  void remove(std::string_view name);
  // The head as bytes again: request line, fields, blank line.
  std::string serialize() const;
};

// Parses a complete head (as HeadScanner delimited it): one request line of three parts, fields of
// `token: value` without control characters or folded lines. Fails with 400 (505 for a version
// other than HTTP/1.0 and 1.1).
std::optional<RequestHead> parseHead(std::string_view head, HeadError& error);

}  // namespace graspsim::viewer

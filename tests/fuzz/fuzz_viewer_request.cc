// The viewer's request handling before any route (viewer/server/request_head, request_policy), as
// the connection front runs it: bytes arrive in reads of a size the first byte picks, the head
// scanner delimits and bounds the head, the parser reads it, the policy admits or refuses it.
// Checked besides "no crash": the scanner never claims more bytes than it was given, a parsed head
// re-serialized parses to the same head, and every refusal can be answered.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "viewer/server/request_head.h"
#include "viewer/server/request_policy.h"

namespace viewer = graspsim::viewer;

namespace {
// The head's length once the scanner finds it in `bytes`, fed `step` bytes more per read.
size_t scanInReads(std::string_view bytes, size_t step, std::optional<viewer::HeadError>& error) {
  viewer::HeadScanner scanner(viewer::HeadLimits{});
  for (size_t have = std::min(step, bytes.size());; have = std::min(have + step, bytes.size())) {
    const size_t length = scanner.scan(bytes.substr(0, have), error);
    if (length > have) __builtin_trap();
    if (length > 0 || error || have == bytes.size()) return length;
  }
}

void checkRoundTrip(const viewer::RequestHead& head) {
  viewer::HeadError error;
  const auto again = viewer::parseHead(head.serialize(), error);
  if (!again || again->method != head.method || again->target != head.target || again->fields != head.fields)
    __builtin_trap();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const size_t step = 1 + data[0] % 64;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  std::optional<viewer::HeadError> refused;
  const size_t length = scanInReads(bytes, step, refused);
  viewer::HeadError error;
  std::optional<viewer::RequestHead> head;
  if (!refused && length > 0) head = viewer::parseHead(bytes.substr(0, length), error);
  if (head) {
    checkRoundTrip(*head);
    refused = viewer::admitRequest(*head, (data[0] & 64) != 0);
    if (!refused) checkRoundTrip(*head);
  } else if (!refused && length > 0) {
    refused = error;
  }
  if (refused) viewer::refusalAnswer(*refused);
  return 0;
}

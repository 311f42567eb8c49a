#include "core/io/utf8.h"

#include <cstdio>

namespace graspsim {

namespace {

bool continuation(unsigned char c) { return (c & 0xC0) == 0x80; }

// The length of the well-formed sequence starting at text[i], or 0 (RFC 3629, table 3-7 of
// the Unicode standard: the second byte's range depends on the first).
size_t sequenceLength(std::string_view text, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(text[i + k]); };
  const unsigned char c = b(0);
  if (c >= 0x01 && c <= 0x7F) return 1;
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) n = 2;
  else if (c >= 0xE0 && c <= 0xEF) n = 3, lo = c == 0xE0 ? 0xA0 : 0x80, hi = c == 0xED ? 0x9F : 0xBF;
  else if (c >= 0xF0 && c <= 0xF4) n = 4, lo = c == 0xF0 ? 0x90 : 0x80, hi = c == 0xF4 ? 0x8F : 0xBF;
  else return 0;
  if (i + n > text.size() || b(1) < lo || b(1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (!continuation(b(k))) return 0;
  return n;
}

}  // namespace

size_t findInvalidUtf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    const size_t n = sequenceLength(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::string_view::npos;
}

std::string describeInvalidUtf8(std::string_view text, size_t offset) {
  const size_t line_start = offset == 0 ? 0 : text.rfind('\n', offset - 1) + 1;  // npos + 1 == 0
  const auto byte = static_cast<unsigned char>(text[offset]);
  char what[32];
  std::snprintf(what, sizeof what, byte == 0 ? "a NUL byte" : "invalid UTF-8 (byte 0x%02X)", byte);
  return std::string(what) + " at column " + std::to_string(offset - line_start + 1) + "; scene files must be UTF-8 text";
}

}  // namespace graspsim

#include "core/io/text_parse.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace graspsim {

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::string quoted(const std::string& s) {
  std::string q = s.size() > 40 ? s.substr(0, 40) + "..." : s;
  return "'" + q + "'";
}

// Parses one token [begin, end) fully as a finite double.
std::string parseToken(const char* begin, const char* end, double& out) {
  const char* p = begin;
  if (p != end && *p == '+') ++p;  // from_chars rejects a leading '+'; people write it
  auto [ptr, ec] = std::from_chars(p, end, out, std::chars_format::general);
  const std::string token(begin, end);
  if (ec == std::errc::result_out_of_range) return "number " + quoted(token) + " is out of range";
  if (ec != std::errc() || ptr != end) return "expected a number, got " + quoted(token);
  if (!std::isfinite(out)) return "number must be finite, got " + quoted(token);
  return {};
}
}  // namespace

std::string parseDoubles(const std::string& text, std::vector<double>& out, int count) {
  out.clear();
  const char* p = text.data();
  const char* end = p + text.size();
  while (p != end) {
    while (p != end && isSpace(*p)) ++p;
    if (p == end) break;
    const char* tok = p;
    while (p != end && !isSpace(*p)) ++p;
    double v = 0;
    if (auto err = parseToken(tok, p, v); !err.empty()) return err;
    out.push_back(v);
  }
  if (out.empty()) return "expected a number, got " + quoted(text);
  if (count >= 0 && static_cast<int>(out.size()) != count) {
    std::ostringstream msg;
    msg << "expected " << count << " number" << (count == 1 ? "" : "s") << ", got " << out.size() << " in " << quoted(text);
    return msg.str();
  }
  return {};
}

std::string parseDouble(const std::string& text, double& out) {
  std::vector<double> v;
  if (auto err = parseDoubles(text, v, 1); !err.empty()) return err;
  out = v[0];
  return {};
}

std::string parseInt(const std::string& text, int& out) {
  const char* b = text.data();
  const char* e = b + text.size();
  while (b != e && isSpace(*b)) ++b;
  while (e != b && isSpace(*(e - 1))) --e;
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, out);
  if (ec == std::errc::result_out_of_range) return "integer " + quoted(text) + " is out of range";
  if (b == e || ec != std::errc() || ptr != e) return "expected an integer, got " + quoted(text);
  return {};
}

}  // namespace graspsim

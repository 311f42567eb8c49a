#include "assets/generator/number_format.h"

#include <charconv>

#include "core/common/error.h"

namespace graspsim::objectgen {

std::string formatFixed(double value, int decimals) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  GRASPSIM_CHECK(result.ec == std::errc(), "number does not fit the format buffer");
  std::string text(buffer, result.ptr);
  // Tiny negatives (e.g. -1e-19 left by a centring shift) would print as "-0.000000"; a reader
  // does not care, but a diff would flicker between runs that differ only in that noise.
  if (text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string formatShort(double value, int max_decimals) {
  std::string text = formatFixed(value, max_decimals);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  return text;
}

double snapToPrinted(double value, int decimals) {
  const std::string text = formatFixed(value, decimals);
  double parsed = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), parsed);
  GRASPSIM_CHECK(result.ec == std::errc(), "could not parse a number we printed");
  return parsed;
}

}  // namespace graspsim::objectgen

// Strict, locale-independent parsing of numbers and vectors from text (XML attributes, CLI).
// "1,2", "1.5x", "nan", "inf" and empty strings are errors, not zero.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace graspsim {

// Returns an error message, or empty on success.
std::string parseDouble(const std::string& text, double& out);
std::string parseInt(const std::string& text, int& out);
// Whitespace-separated list of finite doubles; `count` < 0 accepts any count >= 1.
std::string parseDoubles(const std::string& text, std::vector<double>& out, int count = -1);

}  // namespace graspsim

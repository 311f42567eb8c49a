// Number-to-text for generated assets. Uses std::to_chars, which ignores the C locale, so the
// committed files come out byte-identical whatever LC_NUMERIC the generator runs under.
#pragma once

#include <string>

namespace graspsim::objectgen {

// Digits after the point for mesh coordinates in metres: 1 micrometre, far below any feature.
constexpr int kMeshDecimals = 6;

// Fixed notation with exactly `decimals` digits after the point; never prints "-0.000".
std::string formatFixed(double value, int decimals);

// Fixed notation with at most `max_decimals` digits, trailing zeros (and a bare point) trimmed:
// 0.9, 312.5, 900.
std::string formatShort(double value, int max_decimals);

// The value a reader parses back from formatFixed(value, decimals). Snapping meshes to this makes
// the volumes and masses we report the ones a loader of our files will compute.
double snapToPrinted(double value, int decimals);

}  // namespace graspsim::objectgen

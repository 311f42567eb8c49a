// One XML element seen through strict eyes: typed attribute access that records what was read, so
// that any attribute nobody asked for is reported as unknown. Errors go to a shared Diagnostics.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "core/common/error.h"
#include "core/common/math.h"
#include "core/scene/geometry.h"

namespace graspsim {

// Maps byte offsets of a file's text to line numbers.
class LineIndex {
 public:
  explicit LineIndex(const std::string& text);
  int lineOf(ptrdiff_t offset) const;

 private:
  std::vector<size_t> newlines_;
};

class XmlElement {
 public:
  XmlElement(pugi::xml_node node, const std::string& file, const LineIndex& lines, Diagnostics& diag);
  ~XmlElement() = default;

  const char* tag() const { return node_.name(); }
  SourceLoc loc() const { return loc_; }
  pugi::xml_node node() const { return node_; }
  bool has(const char* name) const { return bool(node_.attribute(name)); }
  void error(const std::string& message) const { diag_.error(loc_, message); }
  void attrError(const char* name, const std::string& message) const;

  std::optional<std::string> text(const char* name);
  std::string requiredText(const char* name);
  std::optional<double> number(const char* name);
  double number(const char* name, double fallback);
  double requiredNumber(const char* name);
  std::optional<int> integer(const char* name);
  int integer(const char* name, int fallback);
  std::optional<std::vector<double>> numbers(const char* name, int count);  // count < 0: any
  Vec3 vec3(const char* name, const Vec3& fallback);
  std::optional<Vec3> vec3(const char* name);
  // "pos" and one of "rpy" (radians) / "rpy_deg" (degrees).
  Pose pose();
  std::optional<Rgba> color(const char* name);
  // One of the allowed words; reports the allowed ones otherwise.
  std::optional<std::string> choice(const char* name, const std::vector<std::string>& allowed);

  // Reports every attribute not read so far as unknown, and any stray text content.
  void finish();

 private:
  pugi::xml_node node_;
  std::string file_;
  const LineIndex& lines_;
  Diagnostics& diag_;
  SourceLoc loc_;
  std::set<std::string> used_;
};

}  // namespace graspsim

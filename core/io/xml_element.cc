#include "core/io/xml_element.h"

#include <algorithm>
#include <cstdio>

#include "core/io/text_parse.h"

namespace graspsim {

LineIndex::LineIndex(const std::string& text) {
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') newlines_.push_back(i);
}

int LineIndex::lineOf(ptrdiff_t offset) const {
  if (offset < 0) return 0;
  return static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), static_cast<size_t>(offset)) -
                          newlines_.begin()) + 1;
}

XmlElement::XmlElement(pugi::xml_node node, const std::string& file, const LineIndex& lines, Diagnostics& diag)
    : node_(node), file_(file), lines_(lines), diag_(diag), loc_{file, lines.lineOf(node.offset_debug())} {}

void XmlElement::attrError(const char* name, const std::string& message) const {
  diag_.error(loc_, std::string("<") + tag() + "> attribute '" + name + "': " + message);
}

std::optional<std::string> XmlElement::text(const char* name) {
  used_.insert(name);
  const pugi::xml_attribute a = node_.attribute(name);
  if (!a) return std::nullopt;
  return std::string(a.value());
}

std::string XmlElement::requiredText(const char* name) {
  auto t = text(name);
  if (!t || t->empty()) {
    diag_.error(loc_, std::string("<") + tag() + "> needs attribute '" + name + "'");
    return {};
  }
  return *t;
}

std::optional<std::vector<double>> XmlElement::numbers(const char* name, int count) {
  auto t = text(name);
  if (!t) return std::nullopt;
  std::vector<double> v;
  if (auto err = parseDoubles(*t, v, count); !err.empty()) {
    attrError(name, err);
    return std::nullopt;
  }
  return v;
}

std::optional<double> XmlElement::number(const char* name) {
  auto v = numbers(name, 1);
  if (!v) return std::nullopt;
  return (*v)[0];
}

double XmlElement::number(const char* name, double fallback) { return number(name).value_or(fallback); }

double XmlElement::requiredNumber(const char* name) {
  if (!has(name)) {
    used_.insert(name);
    diag_.error(loc_, std::string("<") + tag() + "> needs attribute '" + name + "'");
    return 0;
  }
  return number(name, 0);
}

std::optional<int> XmlElement::integer(const char* name) {
  auto t = text(name);
  if (!t) return std::nullopt;
  int v = 0;
  if (auto err = parseInt(*t, v); !err.empty()) {
    attrError(name, err);
    return std::nullopt;
  }
  return v;
}

int XmlElement::integer(const char* name, int fallback) { return integer(name).value_or(fallback); }

std::optional<Vec3> XmlElement::vec3(const char* name) {
  auto v = numbers(name, 3);
  if (!v) return std::nullopt;
  return Vec3((*v)[0], (*v)[1], (*v)[2]);
}

Vec3 XmlElement::vec3(const char* name, const Vec3& fallback) { return vec3(name).value_or(fallback); }

Pose XmlElement::pose() {
  const Vec3 p = vec3("pos", Vec3::Zero());
  Vec3 rpy = Vec3::Zero();
  if (has("rpy") && has("rpy_deg")) error("give either 'rpy' (radians) or 'rpy_deg' (degrees), not both");
  if (auto r = vec3("rpy")) rpy = *r;
  if (auto r = vec3("rpy_deg")) rpy = *r * (kPi / 180.0);
  return makePose(p, rpy);
}

std::optional<Rgba> XmlElement::color(const char* name) {
  auto t = text(name);
  if (!t) return std::nullopt;
  Rgba c;
  if (!t->empty() && (*t)[0] == '#') {
    unsigned r, g, b;
    char tail;
    if (t->size() != 7 || std::sscanf(t->c_str() + 1, "%2x%2x%2x%c", &r, &g, &b, &tail) != 3) {
      attrError(name, "expected '#rrggbb' or 'r g b [a]' in [0, 1], got '" + *t + "'");
      return std::nullopt;
    }
    c.r = r / 255.0f, c.g = g / 255.0f, c.b = b / 255.0f;
    return c;
  }
  std::vector<double> v;
  if (auto err = parseDoubles(*t, v); !err.empty() || (v.size() != 3 && v.size() != 4)) {
    attrError(name, err.empty() ? "expected 3 or 4 numbers (r g b [a]) in [0, 1]" : err);
    return std::nullopt;
  }
  for (double x : v)
    if (x < 0 || x > 1) {
      attrError(name, "components must be in [0, 1]");
      return std::nullopt;
    }
  c.r = float(v[0]), c.g = float(v[1]), c.b = float(v[2]), c.a = v.size() == 4 ? float(v[3]) : 1.0f;
  return c;
}

std::optional<std::string> XmlElement::choice(const char* name, const std::vector<std::string>& allowed) {
  auto t = text(name);
  if (!t) return std::nullopt;
  if (std::find(allowed.begin(), allowed.end(), *t) != allowed.end()) return t;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  attrError(name, "'" + *t + "' is not one of: " + list);
  return std::nullopt;
}

void XmlElement::finish() {
  for (pugi::xml_attribute a = node_.first_attribute(); a; a = a.next_attribute())
    if (!used_.count(a.name())) diag_.error(loc_, std::string("<") + tag() + ">: unknown attribute '" + a.name() + "'");
  for (pugi::xml_node c = node_.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      const std::string s = c.value();
      if (s.find_first_not_of(" \t\r\n") != std::string::npos)
        diag_.error(loc_, std::string("<") + tag() + ">: unexpected text content");
    }
  }
}

}  // namespace graspsim

#include "core/io/config_file.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "core/common/error.h"

namespace graspsim {

namespace {

using json = nlohmann::json;

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// YAML 1.2 core schema for plain (unquoted) scalars.
json plainScalar(const std::string& v) {
  static const std::regex null_re("~|null|Null|NULL|");
  static const std::regex true_re("true|True|TRUE");
  static const std::regex false_re("false|False|FALSE");
  static const std::regex int_re("[-+]?[0-9]+");
  static const std::regex float_re("[-+]?(\\.[0-9]+|[0-9]+(\\.[0-9]*)?)([eE][-+]?[0-9]+)?");
  if (std::regex_match(v, null_re)) return nullptr;
  if (std::regex_match(v, true_re)) return true;
  if (std::regex_match(v, false_re)) return false;
  // Out of range (an integer beyond 64 bits, 1e999, 1e-400) is an error, not a silent infinity or 0.
  try {
    if (std::regex_match(v, int_re)) {
      try {
        return v[0] == '-' ? json(std::stoll(v)) : json(std::stoull(v[0] == '+' ? v.substr(1) : v));
      } catch (const std::out_of_range&) {
        return std::stod(v);
      }
    }
    if (std::regex_match(v, float_re)) return std::stod(v);
  } catch (const std::out_of_range&) {
    throw std::range_error("number out of range: " + v);
  }
  // Everything else is a string, .inf and .nan included: they are not JSON numbers, and a field
  // expecting a number then rejects them by name instead of taking a silent conversion.
  return v;
}

// Limits against hostile files: an alias can refer to itself (infinite recursion) or be used to
// expand a small file into an exponentially large value ("billion laughs").
constexpr int kMaxDepth = 64;
constexpr size_t kMaxNodes = 200000;

json convert(const YAML::Node& node, const std::string& source, int depth, size_t& nodes) {
  auto where = [&](const YAML::Node& n) { return SourceLoc{source, n.Mark().line + 1}; };
  if (depth > kMaxDepth) throw InputError(where(node), "nested more than " + std::to_string(kMaxDepth) + " levels (a self-referencing alias?)");
  if (++nodes > kMaxNodes) throw InputError(where(node), "more than " + std::to_string(kMaxNodes) + " values (aliases expanding without bound?)");
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar:
      if (node.Tag() == "!") return json(node.Scalar());  // quoted
      try {
        return plainScalar(node.Scalar());
      } catch (const std::range_error& e) {
        throw InputError(where(node), e.what());
      }
    case YAML::NodeType::Sequence: {
      json a = json::array();
      for (const auto& item : node) a.push_back(convert(item, source, depth + 1, nodes));
      return a;
    }
    case YAML::NodeType::Map: {
      json o = json::object();
      for (const auto& kv : node) {
        if (!kv.first.IsScalar()) throw InputError(where(kv.first), "mapping keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (o.contains(key)) throw InputError(where(kv.first), "duplicate key '" + key + "'");
        o[key] = convert(kv.second, source, depth + 1, nodes);
      }
      return o;
    }
  }
  return nullptr;
}

}  // namespace

// YAML allows no C0 control byte but tab, line feed and carriage return (YAML 1.2, 5.1); yaml-cpp
// 0.7 does not check, and a 151-byte file with NUL and SOH bytes in a flow sequence keeps it
// parsing for minutes (found by tests/fuzz/fuzz_contacts). Refused here, with the line.
static void refuseControlBytes(const std::string& text, const std::string& source) {
  const auto bad = std::find_if(text.begin(), text.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return (u < 0x20 && u != '\t' && u != '\n' && u != '\r') || u == 0x7f;
  });
  if (bad == text.end()) return;
  const int line = 1 + static_cast<int>(std::count(text.begin(), bad, '\n'));
  throw InputError(SourceLoc{source, line}, "malformed YAML: a control character (not allowed in YAML)");
}

json yamlToJson(const std::string& text, const std::string& source) {
  refuseControlBytes(text, source);
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.size() > 1) throw InputError(SourceLoc{source, 0}, "expected one YAML document, found " + std::to_string(docs.size()));
    size_t nodes = 0;
    return docs.empty() ? json(nullptr) : convert(docs.front(), source, 0, nodes);
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLoc{source, e.mark.line + 1}, "malformed YAML: " + e.msg);
  }
}

json readConfigFile(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open " + what);
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().size() > (16u << 20)) throw InputError(SourceLoc{path, 0}, "larger than 16 MiB; not a configuration file");
  if (endsWith(path, ".yaml") || endsWith(path, ".yml")) return yamlToJson(text.str(), path);
  try {
    return json::parse(text.str());
  } catch (const json::parse_error& e) {
    // nlohmann reports a byte offset; turn it into a line for the message.
    const std::string& s = text.str();
    const size_t upto = std::min<size_t>(e.byte, s.size());
    const int line = 1 + static_cast<int>(std::count(s.begin(), s.begin() + static_cast<long>(upto), '\n'));
    throw InputError(SourceLoc{path, line}, std::string("malformed JSON: ") + e.what());
  } catch (const json::exception& e) {  // e.g. a number out of range (1e999)
    throw InputError(SourceLoc{path, 0}, std::string("unreadable JSON: ") + e.what());
  }
}

}  // namespace graspsim

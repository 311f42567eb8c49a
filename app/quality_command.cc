// graspsim quality CONTACTS.json: grasp quality of a contact set (docs/quality.md), JSON on stdout.
// Input is checked strictly: every problem is reported as "file: field: message", exit 2.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/common/error.h"
#include "grasp/quality/wrench_space.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {

using nlohmann::json;

// A unit normal may be off by round-off from whatever wrote the file; more than this is a mistake
// in the input, not noise, and normalising it silently would hide it.
constexpr double kUnitTolerance = 1e-6;

class ContactsReader {
 public:
  explicit ContactsReader(std::string path) : where_{std::move(path), 0} {}

  void read(const json& doc, std::vector<grasp::GraspContact>& contacts, Vec3& com, grasp::QualityOptions& options) {
    if (!doc.is_object()) {
      error("", "expected a JSON object");
      diagnostics_.throwIfAny();
    }
    allowOnly(doc, "", {"contacts", "com", "rho", "edges"});
    if (!doc.contains("contacts")) error("contacts", "required");
    else if (!doc["contacts"].is_array()) error("contacts", "expected an array");
    else
      for (size_t i = 0; i < doc["contacts"].size(); ++i) contacts.push_back(contact(doc["contacts"][i], i));
    com = vec3(doc, "com", "com");
    options.rho = number(doc, "rho", "rho");
    if (doc.contains("rho") && doc["rho"].is_number() && !(options.rho > 0)) error("rho", "must be > 0");
    if (doc.contains("edges")) {
      const json& e = doc["edges"];
      if (!e.is_number_integer() || e.get<long long>() < 3 || e.get<long long>() > 64)
        error("edges", "must be an integer in 3..64");
      else
        options.edges = e.get<int>();
    }
    diagnostics_.throwIfAny();
  }

 private:
  void error(const std::string& field, const std::string& message) {
    diagnostics_.error(where_, field.empty() ? message : field + ": " + message);
  }

  void allowOnly(const json& obj, const std::string& at, std::initializer_list<const char*> keys) {
    for (const auto& [key, value] : obj.items()) {
      bool known = false;
      for (const char* k : keys) known = known || key == k;
      if (!known) error(at, "unknown field '" + key + "'");
    }
  }

  double number(const json& obj, const char* key, const std::string& field) {
    const json* v = obj.contains(key) ? &obj[key] : nullptr;
    if (!v) error(field, "required");
    else if (!v->is_number()) error(field, "expected a number");
    else if (!std::isfinite(v->get<double>())) error(field, "must be finite");
    else return v->get<double>();
    return 0.0;
  }

  Vec3 vec3(const json& obj, const char* key, const std::string& field) {
    if (!obj.contains(key)) {
      error(field, "required");
      return Vec3::Zero();
    }
    const json& v = obj[key];
    bool ok = v.is_array() && v.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) ok = v[i].is_number();
    if (!ok) {
      error(field, "expected 3 numbers");
      return Vec3::Zero();
    }
    const Vec3 out(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    if (!out.allFinite()) error(field, "must be finite");
    return out;
  }

  grasp::GraspContact contact(const json& c, size_t i) {
    const std::string at = "contacts[" + std::to_string(i) + "]";
    grasp::GraspContact out;
    if (!c.is_object()) {
      error(at, "expected an object with p, n, mu");
      return out;
    }
    allowOnly(c, at, {"p", "n", "mu"});
    out.p = vec3(c, "p", at + ".p");
    const size_t before = diagnostics_.size();
    out.n = vec3(c, "n", at + ".n");
    if (diagnostics_.size() == before && std::abs(out.n.norm() - 1) > kUnitTolerance) {
      std::ostringstream msg;
      msg << "not a unit vector (|n| = " << out.n.norm() << ")";
      error(at + ".n", msg.str());
    }
    out.mu = number(c, "mu", at + ".mu");
    if (out.mu < 0) error(at + ".mu", "must be >= 0");
    return out;
  }

  SourceLoc where_;
  Diagnostics diagnostics_;
};

json parseFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open contacts file");
  std::stringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const size_t upto = std::min<size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(upto), '\n'));
    throw InputError(SourceLoc{path, line}, "malformed JSON (" + std::string(e.what()) + ")");
  }
}

}  // namespace

Runner addQualityCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "quality",
      "Grasp quality of a contact set (docs/quality.md). CONTACTS.json holds {\"contacts\": [{\"p\": [x,y,z], "
      "\"n\": [x,y,z] (unit, into the object), \"mu\": 0.5}, ...], \"com\": [x,y,z], \"rho\": 0.05, "
      "\"edges\": 8 (optional)}; prints {\"force_closure\", \"epsilon\", \"f\", \"t\", \"volume\", ...} as JSON.");
  auto path = std::make_shared<std::string>();
  cmd->add_option("CONTACTS", *path, "Contact set as JSON (see docs/quality.md)")->required();
  return [path]() {
    std::vector<grasp::GraspContact> contacts;
    Vec3 com;
    grasp::QualityOptions options;
    ContactsReader(*path).read(parseFile(*path), contacts, com, options);
    const grasp::GraspQuality q = grasp::evaluateGrasp(contacts, com, options);
    nlohmann::ordered_json out;
    out["force_closure"] = q.force_closure;
    out["epsilon"] = q.epsilon;
    out["f"] = q.f;
    out["t"] = q.t;
    out["volume"] = q.volume;
    out["wrenches"] = q.wrenches;
    out["rank"] = q.rank;
    out["note"] = q.note;
    std::cout << out.dump() << "\n";
    return 0;
  };
}

}  // namespace graspsim::cli

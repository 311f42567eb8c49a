#include "grasp/quality/contacts_file.h"

#include <cmath>
#include <sstream>

#include "core/io/config_file.h"
#include "core/io/strict_json.h"

namespace graspsim {

using json = nlohmann::json;

namespace {

// A unit normal may be off by round-off from whatever wrote the file; more than this is a mistake
// in the input, not noise, and normalising it silently would hide it.
constexpr double kUnitTolerance = 1e-6;

Vec3 vec3(FieldReader& r, const std::string& key) {
  const std::vector<double> v = r.numbers(key, Length::exactly(3));
  return Vec3(v[0], v[1], v[2]);
}

json vec3Json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

GraspContact readContact(FieldReader& r, const Diagnostics& problems) {
  GraspContact c;
  c.p = vec3(r, "p");
  const size_t before = problems.size();
  c.n = vec3(r, "n");
  // Only a normal read without a problem is worth measuring.
  if (r.has("n") && problems.size() == before && std::abs(c.n.norm() - 1) > kUnitTolerance) {
    std::ostringstream msg;
    msg << "not a unit vector (|n| = " << c.n.norm() << ")";
    r.error("n", msg.str());
  }
  c.mu = r.number("mu", NumberRange::atLeast(0));
  r.finish();
  return c;
}

}  // namespace

ContactsFile contactsFromJson(const json& j, const std::string& where) {
  Diagnostics problems;
  FieldReader r(j, where, &problems);
  ContactsFile file;
  for (FieldReader& c : r.objects("contacts")) file.contacts.push_back(readContact(c, problems));
  file.com = vec3(r, "com");
  file.options.rho = r.number("rho", NumberRange::above(0));
  file.options.edges = r.integer("edges", file.options.edges, IntRange{3, 64});
  r.finish();
  problems.throwIfAny();
  return file;
}

ContactsFile readContactsFile(const std::string& path) {
  return contactsFromJson(readConfigFile(path, "contacts file"), path);
}

json contactsToJson(const ContactsFile& file) {
  json contacts = json::array();
  for (const GraspContact& c : file.contacts) contacts.push_back({{"p", vec3Json(c.p)}, {"n", vec3Json(c.n)}, {"mu", c.mu}});
  return {{"contacts", contacts}, {"com", vec3Json(file.com)}, {"rho", file.options.rho}, {"edges", file.options.edges}};
}

nlohmann::ordered_json graspQualityToJson(const GraspQuality& q) {
  nlohmann::ordered_json out;
  out["force_closure"] = q.force_closure;
  out["epsilon"] = q.epsilon;
  out["f"] = q.f;
  out["t"] = q.t;
  out["volume"] = q.volume;
  out["wrenches"] = q.wrenches;
  out["rank"] = q.rank;
  out["note"] = q.note;
  return out;
}

}  // namespace graspsim

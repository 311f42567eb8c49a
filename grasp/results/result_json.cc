#include "grasp/results/result_json.h"

#include <limits>

#include "core/common/error.h"
#include "grasp/control/control_json.h"

namespace graspsim {

using json = nlohmann::json;

namespace {

json qualityToJson(const std::optional<QualityRecord>& q) {
  if (!q) return nullptr;
  return {{"force_closure", q->force_closure}, {"epsilon", q->epsilon}, {"f", q->f}, {"t", q->t},
          {"volume", q->volume}, {"contacts", q->contacts}, {"note", q->note}};
}

}  // namespace

const std::vector<std::pair<const char*, double PhaseTimes::*>>& phaseFields() {
  static const std::vector<std::pair<const char*, double PhaseTimes::*>> fields = {
      {"setup", &PhaseTimes::setup},       {"perceive", &PhaseTimes::perceive}, {"plan", &PhaseTimes::plan},
      {"place", &PhaseTimes::place},       {"approach", &PhaseTimes::approach}, {"close", &PhaseTimes::close},
      {"lift", &PhaseTimes::lift},         {"hold", &PhaseTimes::hold},         {"evaluate", &PhaseTimes::evaluate},
      {"report", &PhaseTimes::report}};
  return fields;
}

json resultToJson(const TrialResult& r) {
  json metrics{{"f2d", r.f2d}, {"slip", r.slip}, {"lift", r.lift}};
  const json quality = qualityToJson(r.quality);
  if (r.quality)  // the after-hold quality, repeated among the metrics for tables and plots
    for (const char* k : {"force_closure", "epsilon", "f", "t", "volume"}) metrics[k] = quality[k];
  json j{{"format_version", kResultFormatVersion},
         {"trial", r.trial},
         {"object", r.object},
         {"support", r.support},
         {"case", r.case_id},
         {"control", controlParamsToJson(r.control)},
         {"engine", r.engine},
         {"seed", r.seed},
         {"placement", {{"x", r.placement.x}, {"y", r.placement.y}, {"yaw", r.placement.yaw}, {"index", r.placement.index}}},
         {"outcome", outcomeName(r.outcome)},
         {"detail", r.detail},
         {"metrics", metrics},
         {"quality_before_lift", qualityToJson(r.quality_before_lift)},
         {"quality", quality},
         {"instants", {{"first_touch", r.instants.first_touch}, {"grasp", r.instants.grasp},
                       {"after_lift", r.instants.after_lift}}},
         {"simulated_time", r.simulated_time},
         {"wall_seconds", r.wall_seconds}};
  json phases = json::object();
  for (const auto& [name, field] : phaseFields()) phases[name] = r.phase_seconds.*field;
  j["phase_seconds"] = phases;
  if (r.friction) j["friction"] = *r.friction;
  if (r.grip_friction) j["grip_friction"] = *r.grip_friction;
  if (!r.object_inertia.empty()) j["object_inertia"] = r.object_inertia;
  return j;
}

json resultToJsonWithoutWallClock(const TrialResult& r) {
  json j = resultToJson(r);
  j.erase("wall_seconds");
  j.erase("phase_seconds");
  return j;
}

namespace {

// Field access for one JSON object: a missing field keeps the default, a present one must have
// the right type (null stands for a number JSON cannot hold: NaN or an infinity).
class FieldSource {
 public:
  FieldSource(const json& j, std::string where) : j_(j), where_(std::move(where)) {}

  const json* find(const char* key) const {
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(SourceLoc{where_, 0}, "'" + field + "' " + what);
  }
  void number(const char* key, double& out) const {
    const json* v = find(key);
    if (!v) return;
    if (v->is_null()) out = std::numeric_limits<double>::quiet_NaN();
    else if (v->is_number()) out = v->get<double>();
    else fail(key, "must be a number");
  }
  template <class Int>
  void integer(const char* key, Int& out) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_number_integer()) fail(key, "must be an integer");
    out = v->get<Int>();
  }
  void text(const char* key, std::string& out) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_string()) fail(key, "must be a string");
    out = v->get<std::string>();
  }
  void boolean(const char* key, bool& out) const {
    const json* v = find(key);
    if (!v) return;
    if (!v->is_boolean()) fail(key, "must be true or false");
    out = v->get<bool>();
  }
  // A nested object as its own source (fields named "parent.key"), or nothing when absent/null.
  std::optional<FieldSource> object(const char* key) const {
    const json* v = find(key);
    if (!v || v->is_null()) return std::nullopt;
    if (!v->is_object()) fail(key, "must be an object");
    return FieldSource(*v, where_ + ": " + key);
  }

 private:
  const json& j_;
  std::string where_;
};

std::optional<QualityRecord> qualityFromJson(const FieldSource& parent, const char* key) {
  const auto s = parent.object(key);
  if (!s) return std::nullopt;
  QualityRecord q;
  s->boolean("force_closure", q.force_closure);
  s->number("epsilon", q.epsilon);
  s->number("f", q.f);
  s->number("t", q.t);
  s->number("volume", q.volume);
  s->integer("contacts", q.contacts);
  s->text("note", q.note);
  return q;
}

std::optional<double> optionalNumber(const FieldSource& s, const char* key) {
  if (!s.find(key)) return std::nullopt;
  double v = 0;
  s.number(key, v);
  return v;
}

void readIdentity(const FieldSource& s, const std::string& where, TrialResult& r) {
  s.text("trial", r.trial);
  if (r.trial.empty()) s.fail("trial", "is missing (every result names its trial)");
  s.text("object", r.object);
  s.integer("support", r.support);
  s.integer("case", r.case_id);
  s.text("engine", r.engine);
  s.integer("seed", r.seed);
  if (const json* c = s.find("control")) controlParamsFromJson(*c, r.control, where + ": control");
  r.friction = optionalNumber(s, "friction");
  r.grip_friction = optionalNumber(s, "grip_friction");
  s.text("object_inertia", r.object_inertia);
  if (const auto p = s.object("placement")) {  // absent in results written before placements: the centre
    p->number("x", r.placement.x);
    p->number("y", r.placement.y);
    p->number("yaw", r.placement.yaw);
    p->integer("index", r.placement.index);
  }
}

void readOutcome(const FieldSource& s, TrialResult& r) {
  std::string name;
  s.text("outcome", name);
  const auto outcome = parseOutcome(name);
  if (!outcome) s.fail("outcome", "is not a known outcome: '" + name + "' (docs/results-format.md lists them)");
  r.outcome = *outcome;
  s.text("detail", r.detail);
}

}  // namespace

TrialResult resultFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(SourceLoc{where, 0}, "a trial result must be a JSON object");
  const FieldSource s(j, where);
  int version = kResultFormatVersion;
  s.integer("format_version", version);
  if (version > kResultFormatVersion)
    s.fail("format_version", std::to_string(version) + " is newer than this graspsim reads (" +
                                 std::to_string(kResultFormatVersion) + ")");
  TrialResult r;
  readIdentity(s, where, r);
  readOutcome(s, r);
  if (const auto m = s.object("metrics")) {
    m->number("f2d", r.f2d);
    m->number("slip", r.slip);
    m->number("lift", r.lift);
  }
  r.quality_before_lift = qualityFromJson(s, "quality_before_lift");
  r.quality = qualityFromJson(s, "quality");
  if (const auto i = s.object("instants")) {
    i->number("first_touch", r.instants.first_touch);
    i->number("grasp", r.instants.grasp);
    i->number("after_lift", r.instants.after_lift);
  }
  s.number("simulated_time", r.simulated_time);
  s.number("wall_seconds", r.wall_seconds);
  if (const auto p = s.object("phase_seconds"))
    for (const auto& [name, field] : phaseFields()) p->number(name, r.phase_seconds.*field);
  return r;
}

}  // namespace graspsim

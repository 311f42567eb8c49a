#include "grasp/control/control_json.h"

#include "core/common/error.h"
#include "core/io/strict_json.h"

namespace graspsim {

namespace {
using Field = double TactileControlParams::*;
const std::vector<std::pair<std::string, Field>>& fields() {
  static const std::vector<std::pair<std::string, Field>> f = {
      {"b1", &TactileControlParams::b1},
      {"b2", &TactileControlParams::b2},
      {"b3", &TactileControlParams::b3},
      {"closing_speed", &TactileControlParams::closing_speed},
      {"distal_ratio", &TactileControlParams::distal_ratio},
      {"touch_force", &TactileControlParams::touch_force},
      {"squeeze_lead", &TactileControlParams::squeeze_lead},
      {"grip_effort", &TactileControlParams::grip_effort},
      {"step_size", &TactileControlParams::step_size},
      {"max_alpha_rate", &TactileControlParams::max_alpha_rate},
      {"stopped_speed", &TactileControlParams::stopped_speed},
      {"stopped_time", &TactileControlParams::stopped_time},
      {"timeout", &TactileControlParams::timeout}};
  return f;
}
}  // namespace

const std::vector<std::string>& controlParamNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, field] : fields()) n.push_back(name);
    return n;
  }();
  return names;
}

double& controlParam(TactileControlParams& p, const std::string& name, const std::string& where) {
  for (const auto& [n, field] : fields())
    if (n == name) return p.*field;
  std::string list;
  for (const auto& n : controlParamNames()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(SourceLoc{where, 0}, "unknown control parameter '" + name + "' (known: " + list + ")");
}

nlohmann::json controlParamsToJson(const TactileControlParams& p) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, field] : fields()) j[name] = p.*field;
  return j;
}

void controlParamsFromJson(const nlohmann::json& j, TactileControlParams& p, const FieldPath& where) {
  FieldReader r(j, where);
  for (const auto& [name, field] : fields()) p.*field = r.number(name, p.*field);
  r.finish("control parameter");
}

}  // namespace graspsim

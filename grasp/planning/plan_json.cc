#include "grasp/planning/plan_json.h"

#include <set>

namespace graspsim {

using json = nlohmann::json;

namespace {
json vec2(const Vec2& v) { return json::array({v.x(), v.y()}); }
}  // namespace

json contourToJson(const Contour2D& c) {
  json out = json::array();
  for (const auto& p : c.points) out.push_back(vec2(p));
  return out;
}

json approachToJson(const Approach& a) {
  json j;
  j["x"] = a.x;
  j["y"] = a.y;
  j["theta"] = a.theta;
  j["phi"] = a.phi;
  j["z"] = a.z;
  j["score"] = a.score;
  j["status"] = candidateStatusName(a.status);
  if (!a.detail.empty()) j["detail"] = a.detail;
  const ApproachTerms& t = a.objective.terms;
  j["f2d"] = t.f2d;
  j["terms"] = {{"orth", t.orth}, {"force", t.force}, {"torque", t.torque}, {"simultaneous", t.simultaneous},
                {"torque_signed", t.torque_signed}};
  j["fingers"] = json::array();
  for (size_t i = 0; i < a.objective.touches.size(); ++i) {
    const FingerTouch& f = a.objective.touches[i];
    json fj{{"open_point", vec2(f.open_point)}, {"direction", vec2(f.direction)}, {"touch_point", vec2(f.point)},
            {"normal", vec2(f.normal)}, {"travel", f.travel}};
    if (i < a.closing.size()) fj["closing"] = a.closing[i];
    j["fingers"].push_back(fj);
  }
  if (!a.arm_q.empty()) j["arm_q"] = a.arm_q;
  return j;
}

json plannerConfigToJson(const PlannerConfig& c) {
  return {{"volume", boundingVolumeKindName(c.volume)},
          {"zmax", c.zmax},
          {"zmin", c.zmin},
          {"h_touch", c.h_touch},
          {"weights", {{"orth", c.weights.orth}, {"force", c.weights.force}, {"torque", c.weights.torque},
                       {"simultaneous", c.weights.simultaneous}}},
          {"closing", {{"b_open", c.closing.b_open}, {"distal_ratio", c.closing.distal_ratio}, {"s_max", c.closing.s_max},
                       {"touch_along_pad", c.closing.touch_along_pad}}},
          {"global_samples", c.global_samples},
          {"xy_radius", c.xy_radius},
          {"phi_max", c.phi_max},
          {"max_verified", c.max_verified},
          {"keep", c.keep},
          {"refine_iterations", c.refine_iterations},
          {"descent_clearance", c.descent_clearance},
          {"descent_step", c.descent_step},
          {"closing_steps", c.closing_steps},
          {"touch_backoff", c.touch_backoff},
          {"arm_home", c.arm_home},
          {"a1", c.a1},
          {"a2", c.a2},
          {"seed", c.seed},
          {"threads", c.threads}};
}

void plannerConfigFromJson(const json& j, PlannerConfig& c, const std::string& where) {
  if (!j.is_object()) throw InputError(SourceLoc{where, 0}, "planner config must be a JSON object");
  const std::set<std::string> known = {"volume", "zmax", "zmin", "h_touch", "weights", "closing", "global_samples",
                                       "xy_radius", "phi_max", "max_verified", "keep", "refine_iterations",
                                       "descent_clearance", "descent_step", "closing_steps", "touch_backoff", "arm_home",
                                       "a1", "a2", "seed", "threads"};
  for (const auto& [key, value] : j.items())
    if (!known.count(key)) throw InputError(SourceLoc{where, 0}, "planner: unknown field '" + key + "'");
  auto num = [&](const char* key, double& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number()) throw InputError(SourceLoc{where, 0}, std::string("planner.") + key + ": expected a number");
    out = j[key].get<double>();
  };
  auto integer = [&](const char* key, auto& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number_integer()) throw InputError(SourceLoc{where, 0}, std::string("planner.") + key + ": expected an integer");
    out = j[key].get<std::decay_t<decltype(out)>>();
  };
  if (j.contains("volume")) {
    const std::string v = j["volume"].is_string() ? j["volume"].get<std::string>() : "";
    if (v == "prism") c.volume = BoundingVolumeKind::Prism;
    else if (v == "view_cone") c.volume = BoundingVolumeKind::ViewCone;
    else throw InputError(SourceLoc{where, 0}, "planner.volume: expected \"prism\" or \"view_cone\"");
  }
  num("zmax", c.zmax);
  num("zmin", c.zmin);
  num("h_touch", c.h_touch);
  if (j.contains("weights")) {
    const json& w = j["weights"];
    for (auto [key, ref] : {std::pair<const char*, double*>{"orth", &c.weights.orth}, {"force", &c.weights.force},
                            {"torque", &c.weights.torque}, {"simultaneous", &c.weights.simultaneous}})
      if (w.contains(key)) {
        if (!w[key].is_number()) throw InputError(SourceLoc{where, 0}, std::string("planner.weights.") + key + ": expected a number");
        *ref = w[key].get<double>();
      }
  }
  if (j.contains("closing")) {
    const json& w = j["closing"];
    for (auto [key, ref] : {std::pair<const char*, double*>{"b_open", &c.closing.b_open}, {"distal_ratio", &c.closing.distal_ratio},
                            {"s_max", &c.closing.s_max}, {"touch_along_pad", &c.closing.touch_along_pad}})
      if (w.contains(key)) {
        if (!w[key].is_number()) throw InputError(SourceLoc{where, 0}, std::string("planner.closing.") + key + ": expected a number");
        *ref = w[key].get<double>();
      }
  }
  integer("global_samples", c.global_samples);
  num("xy_radius", c.xy_radius);
  num("phi_max", c.phi_max);
  integer("max_verified", c.max_verified);
  integer("keep", c.keep);
  integer("refine_iterations", c.refine_iterations);
  num("descent_clearance", c.descent_clearance);
  num("descent_step", c.descent_step);
  integer("closing_steps", c.closing_steps);
  num("touch_backoff", c.touch_backoff);
  if (j.contains("arm_home")) c.arm_home = j["arm_home"].get<std::vector<double>>();
  num("a1", c.a1);
  num("a2", c.a2);
  integer("seed", c.seed);
  integer("threads", c.threads);
  c.validate();
}

json planToJson(const PlanResult& plan, const PlannerConfig& config) {
  json j;
  j["found"] = plan.found();
  j["bounding_volume"] = {{"kind", boundingVolumeKindName(plan.volume.kind)},
                          {"zmax", plan.volume.zmax},
                          {"contour", contourToJson(plan.volume.contour)},
                          {"camera", {plan.volume.camera_W.x(), plan.volume.camera_W.y(), plan.volume.camera_W.z()}}};
  j["counts"] = {{"evaluated", plan.evaluated},
                 {"missed_boundary", plan.missed_boundary},
                 {"verified", plan.verified},
                 {"rejected_collision", plan.rejected_collision},
                 {"rejected_unreachable", plan.rejected_unreachable},
                 {"accepted", plan.ranked.size()}};
  j["seconds"] = plan.seconds;
  j["verified_per_second"] = plan.seconds > 0 ? plan.verified / plan.seconds : 0.0;
  if (plan.found()) j["chosen"] = approachToJson(plan.chosen());
  j["ranked"] = json::array();
  for (const auto& a : plan.ranked) j["ranked"].push_back(approachToJson(a));
  j["best_rejected"] = json::array();
  for (const auto& a : plan.best_rejected) j["best_rejected"].push_back(approachToJson(a));
  j["arm_path"] = plan.arm_path;
  j["config"] = plannerConfigToJson(config);
  return j;
}

}  // namespace graspsim

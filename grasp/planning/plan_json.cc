#include "grasp/planning/plan_json.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/io/config_file.h"

namespace graspsim {

using json = nlohmann::json;

namespace {
json vec2(const Vec2& v) { return json::array({v.x(), v.y()}); }
json vec3(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

// A body frame in the world as recordings' frames write it: [x, y, z, qw, qx, qy, qz].
json pose7(const Pose& X) {
  const Quat q(X.linear());
  const Vec3 p = X.translation();
  return json::array({p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
}

json rejectionToJson(const Rejection& r) {
  json j{{"phase", r.phase}};
  if (std::isfinite(r.palm_z)) j["palm_z"] = r.palm_z;
  if (r.phase == "closing") j["closing_step"] = r.closing_step;
  j["hits"] = json::array();
  for (const CollisionHit& h : r.hits)
    j["hits"].push_back({{"link", h.link}, {"obstacle", h.obstacle}, {"point", vec3(h.point_W)}});
  return j;
}

json handPosesToJson(const std::vector<HandPose>& poses) {
  json out = json::array();
  for (const HandPose& p : poses) {
    json bodies = json::object();
    for (const auto& [name, X] : p.bodies) bodies[name] = pose7(X);
    out.push_back({{"label", p.label}, {"palm", vec3(p.palm_W)}, {"bodies", std::move(bodies)}});
  }
  return out;
}

// Every verified candidate, best score first (ties in the order verified), ranked from 1.
json candidatesToJson(const std::vector<Approach>& verified) {
  std::vector<const Approach*> order;
  for (const Approach& a : verified) order.push_back(&a);
  std::stable_sort(order.begin(), order.end(), [](const Approach* a, const Approach* b) { return a->score < b->score; });
  json out = json::array();
  for (size_t k = 0; k < order.size(); ++k) {
    json j = approachToJson(*order[k]);
    // Of the fingers, what is drawn: hundreds of candidates would otherwise triple plan.json.
    for (json& f : j["fingers"]) f = {{"open_point", f["open_point"]}, {"touch_point", f["touch_point"]}};
    j["rank"] = static_cast<int>(k) + 1;
    j["stage"] = order[k]->refinement ? "refinement" : "global";
    out.push_back(std::move(j));
  }
  return out;
}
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
  j["h"] = a.h;
  j["z"] = a.z;
  j["score"] = a.score;
  j["status"] = candidateStatusName(a.status);
  if (!a.detail.empty()) j["detail"] = a.detail;
  if (!a.rejection.phase.empty()) j["rejection"] = rejectionToJson(a.rejection);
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

namespace {
// A blind height limit: a number, or "database" while it is still to come from the database.
json heightOrDatabase(double z) { return std::isnan(z) ? json("database") : json(z); }

double readHeightOrDatabase(FieldReader& r, const std::string& key, double fallback) {
  if (r.value().is_object() && r.value().contains(key) && r.value().at(key).is_string()) {
    r.choice(key, {"database"}, "database");
    return std::numeric_limits<double>::quiet_NaN();
  }
  return r.number(key, fallback);
}
}  // namespace

json plannerConfigToJson(const PlannerConfig& c) {
  return {{"volume", boundingVolumeKindName(c.volume)},
          {"height_source", heightSourceName(c.height_source)},
          {"zmax", heightOrDatabase(c.zmax)},
          {"zmin", heightOrDatabase(c.zmin)},
          {"h_touch", c.h_touch},
          {"top_clearance", c.top_clearance},
          {"touch_below_top", c.touch_below_top},
          {"touch_band_depth", c.touch_band_depth},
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

namespace {
BoundingVolumeKind volumeKind(const std::string& name) {
  return name == "view_cone" ? BoundingVolumeKind::ViewCone : BoundingVolumeKind::Prism;
}

void readWeights(FieldReader r, ObjectiveWeights& w) {
  r.numberFields({{"orth", &w.orth}, {"force", &w.force}, {"torque", &w.torque}, {"simultaneous", &w.simultaneous}});
  r.finish();
}

void readClosing(FieldReader r, ClosingConfig& c) {
  r.numberFields({{"b_open", &c.b_open}, {"distal_ratio", &c.distal_ratio}, {"s_max", &c.s_max},
                  {"touch_along_pad", &c.touch_along_pad}});
  r.finish();
}
}  // namespace

void plannerConfigFromJson(const json& j, PlannerConfig& c, const FieldPath& where) {
  FieldReader r(j, where);
  c.volume = volumeKind(r.choice("volume", {"prism", "view_cone"}, boundingVolumeKindName(c.volume)));
  c.height_source = r.choice("height_source", {"blind", "depth"}, heightSourceName(c.height_source)) == "depth"
                        ? HeightSource::Depth
                        : HeightSource::Blind;
  c.zmax = readHeightOrDatabase(r, "zmax", c.zmax);
  c.zmin = readHeightOrDatabase(r, "zmin", c.zmin);
  c.h_touch = r.number("h_touch", c.h_touch);
  c.top_clearance = r.number("top_clearance", c.top_clearance);
  c.touch_below_top = r.number("touch_below_top", c.touch_below_top);
  c.touch_band_depth = r.number("touch_band_depth", c.touch_band_depth);
  readWeights(r.object("weights"), c.weights);
  readClosing(r.object("closing"), c.closing);
  c.global_samples = r.integer("global_samples", c.global_samples);
  c.xy_radius = r.number("xy_radius", c.xy_radius);
  c.phi_max = r.number("phi_max", c.phi_max);
  c.max_verified = r.integer("max_verified", c.max_verified);
  c.keep = r.integer("keep", c.keep);
  c.refine_iterations = r.integer("refine_iterations", c.refine_iterations);
  c.descent_clearance = r.number("descent_clearance", c.descent_clearance);
  c.descent_step = r.number("descent_step", c.descent_step);
  c.closing_steps = r.integer("closing_steps", c.closing_steps);
  c.touch_backoff = r.number("touch_backoff", c.touch_backoff);
  c.arm_home = r.numbers("arm_home", c.arm_home);
  c.a1 = r.number("a1", c.a1);
  c.a2 = r.number("a2", c.a2);
  c.seed = r.integer("seed", c.seed);
  c.threads = r.integer("threads", c.threads);
  r.finish();
  validateAt(where, [&] { c.validate(); });
}

json planToJson(const PlanResult& plan, const PlannerConfig& config) {
  json j;
  j["found"] = plan.found();
  j["bounding_volume"] = {{"kind", boundingVolumeKindName(plan.volume.kind)},
                          {"zmax", plan.volume.zmax},
                          {"contour", contourToJson(plan.volume.contour)},
                          {"top", contourToJson(plan.volume.crossSection(plan.volume.zmax))},
                          {"camera", {plan.volume.camera_W.x(), plan.volume.camera_W.y(), plan.volume.camera_W.z()}}};
  const PlanHeights& h = plan.heights;
  j["heights"] = {{"source", heightSourceName(h.source)}, {"zmax", h.zmax}, {"touch_band", {h.touch_low, h.touch_high}}};
  if (!std::isnan(h.measured_top)) j["heights"]["measured_top"] = h.measured_top;
  j["counts"] = {{"evaluated", plan.evaluated},
                 {"missed_boundary", plan.missed_boundary},
                 {"verified", plan.verified},
                 {"rejected_collision", plan.rejected_collision},
                 {"rejected_unreachable", plan.rejected_unreachable},
                 {"accepted", plan.ranked.size()}};
  j["seconds"] = plan.seconds;
  j["verified_per_second"] = plan.seconds > 0 ? plan.verified / plan.seconds : 0.0;
  if (plan.found()) {
    j["chosen"] = approachToJson(plan.chosen());
    j["chosen"]["poses"] = handPosesToJson(plan.chosen_poses);
  }
  j["ranked"] = json::array();
  for (const auto& a : plan.ranked) j["ranked"].push_back(approachToJson(a));
  j["best_rejected"] = json::array();
  for (const auto& a : plan.best_rejected) j["best_rejected"].push_back(approachToJson(a));
  j["candidates"] = candidatesToJson(plan.verified_candidates);
  j["arm_path"] = plan.arm_path;
  j["config"] = plannerConfigToJson(config);
  return j;
}

void readPlannerConfigFile(const std::string& path, PlannerConfig& config) {
  plannerConfigFromJson(readConfigFile(path, "planner config"), config, path);
}

}  // namespace graspsim

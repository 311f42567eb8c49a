#include "viewer/server/scene_json.h"

#include "core/kinematics/forward.h"
#include "core/scene/state.h"

namespace graspsim::viewer {

using json = nlohmann::json;

namespace {

json poseJson(const Pose& X) {
  const Quat q(X.linear());
  const Vec3 p = X.translation();
  return {{"p", {p.x(), p.y(), p.z()}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

json geometryJson(const Geometry& g) {
  json j{{"name", g.name}, {"type", shapeName(g.shape)}, {"pose", poseJson(g.X_BG)}, {"color", {g.color.r, g.color.g, g.color.b, g.color.a}}};
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BoxShape>) {
          j["size"] = {s.size.x(), s.size.y(), s.size.z()};
        } else if constexpr (std::is_same_v<S, SphereShape>) {
          j["radius"] = s.radius;
        } else if constexpr (std::is_same_v<S, CylinderShape> || std::is_same_v<S, CapsuleShape>) {
          j["radius"] = s.radius;
          j["length"] = s.length;
        } else {
          std::vector<double> v;
          v.reserve(s.mesh->vertices.size() * 3);
          for (const Vec3& p : s.mesh->vertices) v.insert(v.end(), {p.x(), p.y(), p.z()});
          std::vector<int> t;
          t.reserve(s.mesh->triangles.size() * 3);
          for (const auto& tri : s.mesh->triangles) t.insert(t.end(), {int(tri[0]), int(tri[1]), int(tri[2])});
          j["vertices"] = std::move(v);
          j["triangles"] = std::move(t);
        }
      },
      g.shape);
  return j;
}

std::vector<double> flat(const VecX& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// The pad's sensing surface, from the scene (the recording's header says only rows, cols, pitch).
void addPadSurface(const TactileParams& p, json& pad) {
  pad["curvature_radius"] = p.curvature_radius;
  pad["curvature_axis"] = p.curvature_axis == TactileParams::Axis::X ? "x" : "y";
}

}  // namespace

json sceneToJson(const SceneModel& m, const Recording& rec) {
  const json& header = *rec.header;
  json out{{"name", header.value("scene", m.name)}, {"engine", header.value("engine", "")}, {"dt", header.value("dt", 0.0)}};
  json bodies = json::array();
  std::vector<int> order;  // model body index per recorded body (-1: unknown to the model)
  for (const json& b : header.value("bodies", json::array())) {
    const int i = m.findBody(b.value("name", ""));
    order.push_back(i);
    json bj{{"name", b.value("name", "")}, {"kind", b.value("kind", "")}, {"geoms", json::array()}};
    if (i >= 0)
      for (const Geometry& g : m.bodies[i].geometries) bj["geoms"].push_back(geometryJson(g));
    bodies.push_back(std::move(bj));
  }
  out["bodies"] = std::move(bodies);
  // The grasped object: the body named after the trial's object (trial recordings say which in
  // their meta; --mesh objects are the body "object"), -1 when the recording is not a trial's.
  const json meta = header.value("meta", json::object());
  const std::string object_name = meta.contains("object") && meta["object"].is_object() ? meta["object"].value("name", "") : "";
  int object = -1;
  for (size_t k = 0; k < order.size(); ++k) {
    const std::string name = out["bodies"][k]["name"];
    if (name == object_name || (object < 0 && name == "object" && !object_name.empty())) object = static_cast<int>(k);
  }
  out["object"] = object;
  out["joints"] = header.value("joints", json::array());

  // Pads: their pose in their body is constant (they are welded to it), so take it at q = 0.
  SimState state = makeInitialState(m);
  forwardKinematics(m, state);
  json pads = json::array();
  for (const json& p : header.value("tactile", json::array())) {
    const int s = m.findSensor(p.value("name", ""));
    json pj{{"name", p.value("name", "")}, {"rows", p.value("rows", 0)}, {"cols", p.value("cols", 0)},
            {"pitch", p.value("pitch", json::array())}, {"body", -1}, {"pose", nullptr}};
    if (s >= 0 && m.sensors[s].body >= 0) {
      const Sensor& sensor = m.sensors[s];
      const Pose X_WB = state.X_WF[m.bodies[sensor.body].frame];
      const Pose X_BS = X_WB.inverse() * state.X_WF[sensor.frame] * sensor.X_FS;
      const auto it = std::find(order.begin(), order.end(), sensor.body);
      pj["body"] = it == order.end() ? -1 : static_cast<int>(it - order.begin());
      pj["pose"] = poseJson(X_BS);
      addPadSurface(std::get<TactileParams>(sensor.params), pj);
    }
    pads.push_back(std::move(pj));
  }
  out["pads"] = std::move(pads);
  out["sensors"] = header.value("sensors", json::array());  // the sampled sensors, recording order
  out["frames"] = {{"count", rec.frames.size()}, {"t_end", rec.frames.empty() ? 0.0 : rec.frames.back().time},
                   {"truncated", rec.truncated}};
  return out;
}

namespace {
// A sensor sample as the viewer draws it: pose [x y z qw qx qy qz] and the kind's payload.
json sensorSampleJson(const SensorSample& s) {
  const Quat q(s.X_WS.linear());
  const Vec3 p = s.X_WS.translation();
  json j{{"t", s.time}, {"sensor", s.sensor}, {"kind", sensorKindName(s.kind)}, {"pose", {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}}};
  switch (s.kind) {
    case SensorKind::Range1D: j["range"] = std::isnan(s.range) ? json(nullptr) : json(s.range); break;
    case SensorKind::LineScanner: j["ranges"] = s.ranges; break;  // NaN (no hit) becomes null
    case SensorKind::Scanner3D: j["points"] = s.points; break;
    case SensorKind::Switch: j["on"] = s.on; break;
    default: break;
  }
  return j;
}
json sensorSamples(const std::vector<SensorSample>& samples) {
  json out = json::array();
  for (const SensorSample& s : samples) out.push_back(sensorSampleJson(s));
  return out;
}
}  // namespace

json frameToJson(const RecordedFrame& f) {
  json poses = json::array();
  for (const Pose& X : f.X_WB) {
    const Quat q(X.linear());
    const Vec3 p = X.translation();
    poses.push_back({p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
  }
  json contacts = json::array();
  for (const Contact& c : f.contacts)
    contacts.push_back({{"a", c.body_a},
                        {"b", c.body_b},
                        {"p", {c.p_W.x(), c.p_W.y(), c.p_W.z()}},
                        {"n", {c.n_W.x(), c.n_W.y(), c.n_W.z()}},
                        {"depth", c.depth},
                        {"fn", c.normal_force},
                        {"ft", {c.friction_W.x(), c.friction_W.y(), c.friction_W.z()}}});
  return {{"t", f.time},          {"poses", std::move(poses)}, {"q", flat(f.q)},
          {"qd", flat(f.qd)},     {"tau", flat(f.tau)},         {"contacts", std::move(contacts)},
          {"tactile", f.tactile}, {"tactile_force", f.tactile_force}, {"sensors", sensorSamples(f.sensors)}};
}

}  // namespace graspsim::viewer

#include "core/scene/compile.h"

#include <cmath>
#include <functional>
#include <set>
#include <sstream>

namespace graspsim {

namespace {

std::string fmt(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

bool positiveFinite(double v) { return std::isfinite(v) && v > 0; }

}  // namespace

// One pass of checks and index building; the order of the steps is the order of dependencies.
class SceneCompiler {
 public:
  explicit SceneCompiler(const SceneSpec& spec) : spec_(spec), model_(std::make_shared<SceneModel>()) {}

  SceneModelPtr run() {
    model_->name = spec_.name;
    model_->source = spec_.source;
    model_->gravity = spec_.gravity;
    if (!spec_.gravity.allFinite()) diag_.error(spec_.gravity_loc, "gravity must be finite");
    compileMaterials();
    compileDevices();
    compileFrames();
    compileBodies();
    compileJoints();
    finishDevices();
    compileSensors();
    diag_.throwIfAny();
    return model_;
  }

 private:
  SceneModel& m() { return *model_; }
  std::map<std::string, int>& frameIndex() { return m().frame_index_; }

  void compileMaterials() {
    m().materials.push_back({"default", 0.0, {}});
    m().material_index_["default"] = 0;
    for (const auto& ms : spec_.materials) {
      if (ms.name.empty()) {
        diag_.error(ms.loc, "material needs a name");
        continue;
      }
      if (m().material_index_.count(ms.name)) {
        // Later definitions refine earlier ones (a scene may override a built-in density).
        auto& existing = m().materials[m().material_index_[ms.name]];
        if (ms.density) existing.density = *ms.density;
        existing.loc = ms.loc;
      } else {
        m().material_index_[ms.name] = static_cast<int>(m().materials.size());
        m().materials.push_back({ms.name, ms.density.value_or(0.0), ms.loc});
      }
      if (ms.density && !positiveFinite(*ms.density))
        diag_.error(ms.loc, "material '" + ms.name + "': density must be > 0, got " + fmt(*ms.density));
    }
    for (const auto& cp : spec_.contact_pairs) {
      ContactProperties props{cp.friction, cp.restitution};
      if (!std::isfinite(cp.friction) || cp.friction < 0)
        diag_.error(cp.loc, "friction must be >= 0, got " + fmt(cp.friction));
      if (!std::isfinite(cp.restitution) || cp.restitution < 0 || cp.restitution > 1)
        diag_.error(cp.loc, "restitution must be in [0, 1], got " + fmt(cp.restitution));
      if (cp.a == "*" && cp.b == "*") {
        m().default_contact = props;
        continue;
      }
      const int a = m().findMaterial(cp.a), b = m().findMaterial(cp.b);
      if (a < 0) diag_.error(cp.loc, "unknown material '" + cp.a + "'");
      if (b < 0) diag_.error(cp.loc, "unknown material '" + cp.b + "'");
      if (a >= 0 && b >= 0) m().contact_pairs[{std::min(a, b), std::max(a, b)}] = props;
    }
  }

  void compileDevices() {
    for (const auto& ds : spec_.devices) {
      if (ds.name.empty()) diag_.error(ds.loc, "device needs a name");
      if (m().device_index_.count(ds.name)) {
        diag_.error(ds.loc, "duplicate device name '" + ds.name + "' (first at " +
                                m().devices[m().device_index_[ds.name]].loc.str() + ")");
        continue;
      }
      m().device_index_[ds.name] = static_cast<int>(m().devices.size());
      Device d;
      d.name = ds.name;
      d.loc = ds.loc;
      m().devices.push_back(d);
    }
  }

  // A node of the frame graph before ordering: a body's frame or a named extra frame.
  struct Node {
    std::string name, parent;
    Pose pose;
    int body_spec = -1;  // index into spec_.bodies, or -1 for a FrameSpec
    SourceLoc loc;
  };

  void compileFrames() {
    std::vector<Node> nodes;
    std::map<std::string, SourceLoc> seen{{"world", {}}};
    auto add = [&](Node n) {
      if (n.name.empty()) {
        diag_.error(n.loc, "every body and frame needs a name");
        return;
      }
      auto [it, fresh] = seen.emplace(n.name, n.loc);
      if (!fresh) {
        diag_.error(n.loc, "duplicate frame/body name '" + n.name + "'" +
                               (n.name == "world" ? " ('world' is reserved)" : " (first at " + it->second.str() + ")"));
        return;
      }
      nodes.push_back(std::move(n));
    };
    for (size_t i = 0; i < spec_.bodies.size(); ++i) {
      const auto& b = spec_.bodies[i];
      add({b.name, b.parent, b.pose, static_cast<int>(i), b.loc});
    }
    for (const auto& f : spec_.frames) add({f.name, f.parent, f.pose, -1, f.loc});

    // Order parents before children: depth first from the world, children in declaration order,
    // so a chain reads base to tip (palm, finger 1 links, finger 2 links, ...).
    std::map<std::string, std::vector<int>> children;
    for (size_t i = 0; i < nodes.size(); ++i) {
      const std::string parent = nodes[i].parent.empty() ? "world" : nodes[i].parent;
      if (!seen.count(parent)) diag_.error(nodes[i].loc, "'" + nodes[i].name + "': unknown parent '" + parent + "'");
      children[parent].push_back(static_cast<int>(i));
    }
    m().frames.push_back(Frame{"world", -1, Pose::Identity(), FrameMotion::Welded, -1, -1, -1, {}});
    frameIndex()["world"] = 0;
    std::vector<int> stack;  // node indices still to visit, top is next
    auto pushChildren = [&](const std::string& name) {
      const auto& c = children[name];
      for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
    };
    pushChildren("world");
    while (!stack.empty()) {
      const Node& n = nodes[stack.back()];
      stack.pop_back();
      Frame f;
      f.name = n.name;
      f.parent = frameIndex()[n.parent.empty() ? "world" : n.parent];
      f.X_PF = n.pose;
      f.loc = n.loc;
      if (!n.pose.matrix().allFinite()) diag_.error(n.loc, "'" + n.name + "': pose is not finite");
      frameIndex()[n.name] = static_cast<int>(m().frames.size());
      frame_body_spec_.push_back(n.body_spec);
      m().frames.push_back(f);
      pushChildren(n.name);
    }
    frame_body_spec_.insert(frame_body_spec_.begin(), -1);  // the world
    if (m().frames.size() != nodes.size() + 1) {
      for (const auto& n : nodes)
        if (!frameIndex().count(n.name) && seen.count(n.parent.empty() ? "world" : n.parent))
          diag_.error(n.loc, "'" + n.name + "' is part of a parent cycle");
    }
  }

  double bodyDensity(const BodySpec& bs, int material) {
    if (bs.density) return *bs.density;
    return m().materials[material].density;
  }

  int resolveMaterial(const std::string& name, int fallback, const SourceLoc& loc) {
    if (name.empty()) return fallback;
    const int i = m().findMaterial(name);
    if (i < 0) diag_.error(loc, "unknown material '" + name + "'");
    return i < 0 ? fallback : i;
  }

  void checkShape(const Shape& shape, const SourceLoc& loc) {
    auto bad = [&](const std::string& what) { diag_.error(loc, std::string(shapeName(shape)) + ": " + what); };
    if (auto* b = std::get_if<BoxShape>(&shape)) {
      if (!(b->size.allFinite() && b->size.minCoeff() > 0)) bad("size must be > 0 in every axis");
    } else if (auto* s = std::get_if<SphereShape>(&shape)) {
      if (!positiveFinite(s->radius)) bad("radius must be > 0, got " + fmt(s->radius));
    } else if (auto* c = std::get_if<CylinderShape>(&shape)) {
      if (!positiveFinite(c->radius) || !positiveFinite(c->length)) bad("radius and length must be > 0");
    } else if (auto* c = std::get_if<CapsuleShape>(&shape)) {
      if (!positiveFinite(c->radius) || !std::isfinite(c->length) || c->length < 0)
        bad("radius must be > 0 and length >= 0");
    } else if (auto* mesh = std::get_if<MeshShape>(&shape)) {
      if (!mesh->mesh) bad("no mesh data");
      else if (auto defect = findMeshDefect(*mesh->mesh); !defect.empty()) bad(mesh->source + ": " + defect);
    }
  }

  void compileBodies() {
    for (size_t fi = 1; fi < m().frames.size(); ++fi) {
      const int bsi = frame_body_spec_[fi];
      if (bsi < 0) continue;
      const BodySpec& bs = spec_.bodies[bsi];
      Frame& frame = m().frames[fi];
      Body body;
      body.name = bs.name;
      body.kind = bs.kind;
      body.frame = static_cast<int>(fi);
      body.loc = bs.loc;
      body.material = resolveMaterial(bs.material, 0, bs.loc);
      if (!bs.device.empty()) {
        body.device = m().findDevice(bs.device);
        if (body.device < 0) diag_.error(bs.loc, "unknown device '" + bs.device + "'");
      }
      frame.body = static_cast<int>(m().bodies.size());
      m().body_index_[bs.name] = frame.body;

      // How the body's frame moves.
      if (bs.joint) {
        frame.motion = FrameMotion::Joint;
        if (bs.kind == BodyKind::Fixed) diag_.error(bs.loc, "fixed body '" + bs.name + "' cannot have a joint");
      } else if (frame.parent == 0 && bs.kind != BodyKind::Fixed) {
        frame.motion = FrameMotion::Floating;
        frame.floating = m().num_floating++;
      }
      if (bs.kind == BodyKind::Fixed && movesRelativeToWorld(frame.parent))
        diag_.error(bs.loc, "fixed body '" + bs.name + "' is attached to a moving frame");

      compileGeometries(bs, body);
      compileMass(bs, body);
      m().bodies.push_back(std::move(body));
    }
    // Extra frames that hang off a body belong to it for lookups (bodyOfFrame walks welds).
  }

  bool movesRelativeToWorld(int f) const {
    for (; f > 0; f = model_->frames[f].parent)
      if (model_->frames[f].motion != FrameMotion::Welded) return true;
    return false;
  }

  void compileGeometries(const BodySpec& bs, Body& body) {
    std::set<std::string> names;
    for (size_t gi = 0; gi < bs.geometries.size(); ++gi) {
      const auto& gs = bs.geometries[gi];
      Geometry g;
      g.name = gs.name.empty() ? bs.name + "/" + std::to_string(gi) : gs.name;
      if (!names.insert(g.name).second) diag_.error(gs.loc, "duplicate geometry name '" + g.name + "' in body '" + bs.name + "'");
      g.shape = gs.shape;
      g.X_BG = gs.pose;
      g.loc = gs.loc;
      g.material = resolveMaterial(gs.material, body.material, gs.loc);
      if (gs.color) {
        g.color = *gs.color;
        const Eigen::Vector4f c(g.color.r, g.color.g, g.color.b, g.color.a);
        if (!c.allFinite() || c.minCoeff() < 0 || c.maxCoeff() > 1) diag_.error(gs.loc, "color components must be in [0, 1]");
      }
      if (!gs.pose.matrix().allFinite()) diag_.error(gs.loc, "geometry pose is not finite");
      checkShape(g.shape, gs.loc);
      body.geometries.push_back(std::move(g));
    }
  }

  void compileMass(const BodySpec& bs, Body& body) {
    const bool needs_mass = bs.kind == BodyKind::Rigid;
    if (bs.kind == BodyKind::Fixed) {
      // Fixed bodies never move, so they carry no mass; say so rather than silently ignore it.
      if (bs.inertial || bs.mass) diag_.error(bs.loc, "fixed body '" + bs.name + "' cannot have a mass or <inertial>");
      return;
    }
    if (bs.inertial) {
      const auto& in = *bs.inertial;
      body.mass = {in.mass, in.com, in.inertia};
      if (!positiveFinite(in.mass)) diag_.error(in.loc, "mass must be > 0, got " + fmt(in.mass));
      std::string why;
      if (!isPhysicalInertia(in.inertia, &why)) diag_.error(in.loc, why);
      if (!in.com.allFinite()) diag_.error(in.loc, "com is not finite");
      return;
    }
    // Computed from geometry: per-geometry density is the geometry material's, else the body's.
    const double body_density = bodyDensity(bs, body.material);
    if (bs.density && !positiveFinite(*bs.density)) {
      diag_.error(bs.loc, "density must be > 0, got " + fmt(*bs.density));
      return;
    }
    bool have_density = true;
    bool geometry_failed = false;  // a geometry's own error said why: no second line about the body
    MassProperties total = geometryMass(bs, body, body_density, have_density, geometry_failed);
    if (bs.mass) {
      if (!positiveFinite(*bs.mass)) {
        diag_.error(bs.loc, "mass must be > 0, got " + fmt(*bs.mass));
        return;
      }
      if (total.mass > 0) {
        const double s = *bs.mass / total.mass;
        total.mass = *bs.mass;
        total.inertia *= s;
      } else if (needs_mass) {
        diag_.error(bs.loc, "body '" + bs.name + "': mass given but no geometry volume to distribute it over");
      }
    }
    body.mass = total;
    if (needs_mass) {
      if (!have_density && !bs.mass)
        diag_.error(bs.loc, "rigid body '" + bs.name + "' needs <inertial>, a density, or a material with a density");
      else if (!(total.mass > 0) && !geometry_failed)
        diag_.error(bs.loc, "rigid body '" + bs.name + "' has no mass (no geometry?)");
      else if (std::string why; !isPhysicalInertia(total.inertia, &why))
        diag_.error(bs.loc, "rigid body '" + bs.name + "': computed " + why);
    }
  }

  // The sum of the geometries' mass properties at their densities; clears `have_density` when one
  // has none, sets `geometry_failed` when one's own error was reported.
  MassProperties geometryMass(const BodySpec& bs, Body& body, double body_density, bool& have_density,
                              bool& geometry_failed) {
    const bool needs_mass = bs.kind == BodyKind::Rigid;
    MassProperties total;
    for (const auto& g : body.geometries) {
      double rho = bs.density ? body_density
                              : (m().materials[g.material].density > 0 ? m().materials[g.material].density : body_density);
      if (!(rho > 0)) {
        have_density = false;
        continue;
      }
      if (auto* mesh = std::get_if<MeshShape>(&g.shape); mesh && mesh->mesh && needs_mass) {
        if (!checkMeshSolid(g, *mesh, body)) {
          geometry_failed = true;
          continue;
        }
      }
      MassProperties mp = shapeMassProperties(g.shape, rho, g.X_BG);
      if (mp.mass < 0) {
        diag_.error(g.loc, "geometry '" + g.name + "' has negative volume (inside-out mesh?)");
        geometry_failed = true;
        continue;
      }
      total = combine(total, mp);
    }
    return total;
  }

  // A mesh's mass comes from a closed solid: the mesh itself, or the solid the import made of its
  // closed parts and the hull of the open ones (noted on the body). False after an error.
  bool checkMeshSolid(const Geometry& g, const MeshShape& mesh, Body& body) {
    const std::string name = "mesh '" + mesh.source + "'";
    const double volume = solidProperties(*mesh.solid()).volume;
    if (mesh.repair.mass_from_hull && !(mesh.mass_solid && std::abs(volume) > 0)) {
      diag_.error(g.loc, name + " is not closed (" + std::to_string(mesh.repair.boundary_edges_after) +
                             " boundary edges after repair) and its convex hull is flat: it bounds no volume, so its "
                             "inertia cannot be computed; give <inertial>");
      return false;
    }
    const MeshTopology topo = analyzeTopology(*mesh.solid());
    if (!topo.closed()) {
      diag_.error(g.loc, name + " is not closed (" + std::to_string(topo.boundary_edges) + " boundary, " +
                             std::to_string(topo.nonmanifold_edges) +
                             " non-manifold edges): its inertia cannot be computed; give <inertial>");
      return false;
    }
    if (!(std::abs(volume) > 0)) {
      diag_.error(g.loc, name + " bounds no volume: its inertia cannot be computed; give <inertial>");
      return false;
    }
    if (const std::string note = inertiaNote(mesh.repair); !note.empty()) body.mass_notes.push_back(g.name + ": " + note);
    return true;
  }

  void compileJoints() {
    // Joints in frame order (parents first), so a device's joint list reads from base to tip.
    for (size_t fi = 1; fi < m().frames.size(); ++fi) {
      const int bsi = frame_body_spec_[fi];
      if (bsi < 0 || !spec_.bodies[bsi].joint) continue;
      const BodySpec& bs = spec_.bodies[bsi];
      const JointSpec& js = *bs.joint;
      Joint j;
      j.name = js.name.empty() ? bs.name + "_joint" : js.name;
      j.type = js.type;
      j.frame = static_cast<int>(fi);
      j.limits = js.limits;
      j.damping = js.damping;
      j.gain = js.gain;
      j.offset = js.offset;
      j.loc = js.loc;
      j.device = m().bodies[m().frames[fi].body].device;
      const double n = js.axis.norm();
      if (!std::isfinite(n) || n < 1e-9) diag_.error(js.loc, "joint '" + j.name + "': axis must be a non-zero vector");
      else j.axis = js.axis / n;
      const auto& L = js.limits;
      if (!std::isfinite(L.lower) || !std::isfinite(L.upper) || L.lower > L.upper)
        diag_.error(js.loc, "joint '" + j.name + "': need finite lower <= upper, got [" + fmt(L.lower) + ", " + fmt(L.upper) + "]");
      if (!positiveFinite(L.velocity)) diag_.error(js.loc, "joint '" + j.name + "': velocity limit must be > 0");
      if (!positiveFinite(L.acceleration)) diag_.error(js.loc, "joint '" + j.name + "': acceleration limit must be > 0");
      if (!positiveFinite(L.effort)) diag_.error(js.loc, "joint '" + j.name + "': effort limit must be > 0");
      if (!std::isfinite(js.damping) || js.damping < 0) diag_.error(js.loc, "joint '" + j.name + "': damping must be >= 0");
      if (!std::isfinite(js.gain) || !std::isfinite(js.offset)) diag_.error(js.loc, "joint '" + j.name + "': gain/offset must be finite");
      if (m().joint_index_.count(j.name)) {
        diag_.error(js.loc, "duplicate joint name '" + j.name + "'");
        continue;
      }
      m().frames[fi].joint = static_cast<int>(m().joints.size());
      m().joint_index_[j.name] = m().frames[fi].joint;
      m().joints.push_back(j);
      mimic_names_.push_back(js.mimic);
    }
    for (size_t ji = 0; ji < m().joints.size(); ++ji) {
      if (mimic_names_[ji].empty()) continue;
      Joint& j = m().joints[ji];
      const int target = m().findJoint(mimic_names_[ji]);
      if (target < 0) diag_.error(j.loc, "joint '" + j.name + "': mimics unknown joint '" + mimic_names_[ji] + "'");
      else if (target == static_cast<int>(ji)) diag_.error(j.loc, "joint '" + j.name + "' cannot mimic itself");
      else if (!mimic_names_[target].empty())
        diag_.error(j.loc, "joint '" + j.name + "' mimics '" + mimic_names_[ji] + "', which is itself coupled; couple to the driving joint");
      else if (m().joints[target].type != j.type)
        diag_.error(j.loc, "joint '" + j.name + "' and the joint it mimics must be of the same type");
      else j.mimic = target;
    }
  }

  void finishDevices() {
    for (size_t bi = 0; bi < m().bodies.size(); ++bi) {
      const Body& b = m().bodies[bi];
      if (b.device < 0) continue;
      Device& d = m().devices[b.device];
      d.bodies.push_back(static_cast<int>(bi));
      const int j = m().frames[b.frame].joint;
      if (j >= 0) {
        d.joints.push_back(j);
        if (m().joints[j].mimic < 0) d.dofs.push_back(j);
      }
      // The base is where the first body outside the device hangs off.
      const int parent = m().parentBody(static_cast<int>(bi));
      if (parent < 0 || m().bodies[parent].device != b.device) {
        if (d.base_frame >= 0 && d.base_frame != m().frames[b.frame].parent)
          diag_.error(b.loc, "device '" + d.name + "' has more than one root (body '" + b.name + "')");
        d.base_frame = m().frames[b.frame].parent;
      }
    }
    for (size_t ji = 0; ji < m().joints.size(); ++ji) {
      const Joint& j = m().joints[ji];
      if (j.mimic >= 0 && j.device != m().joints[j.mimic].device)
        diag_.error(j.loc, "joint '" + j.name + "' mimics a joint of another device");
    }
    for (const auto& d : m().devices)
      if (d.bodies.empty()) diag_.error(d.loc, "device '" + d.name + "' has no bodies");
  }

  void compileSensors() {
    for (const auto& ss : spec_.sensors) {
      if (ss.name.empty()) {
        diag_.error(ss.loc, "sensor needs a name");
        continue;
      }
      if (m().sensor_index_.count(ss.name)) {
        diag_.error(ss.loc, "duplicate sensor name '" + ss.name + "'");
        continue;
      }
      Sensor s;
      s.name = ss.name;
      s.kind = ss.kind;
      s.X_FS = ss.pose;
      s.params = ss.params;
      s.loc = ss.loc;
      const std::string parent = ss.parent.empty() ? "world" : ss.parent;
      s.frame = m().findFrame(parent);
      if (s.frame < 0) {
        diag_.error(ss.loc, "sensor '" + ss.name + "': unknown frame '" + parent + "'");
        continue;
      }
      s.body = m().bodyOfFrame(s.frame);
      if (!ss.pose.matrix().allFinite()) diag_.error(ss.loc, "sensor '" + ss.name + "': pose is not finite");
      checkSensorParams(s);
      m().sensor_index_[s.name] = static_cast<int>(m().sensors.size());
      m().sensors.push_back(std::move(s));
    }
  }

  void checkSensorParams(const Sensor& s) {
    auto bad = [&](const std::string& what) { diag_.error(s.loc, "sensor '" + s.name + "': " + what); };
    auto range = [&](double lo, double hi) {
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo < 0 || hi <= lo) bad("need 0 <= min_range < max_range");
    };
    auto rate = [&](double hz) {
      if (!positiveFinite(hz)) bad("rate must be finite and > 0 [Hz]");
    };
    if (auto* c = std::get_if<CameraParams>(&s.params)) {
      if (c->width < 1 || c->height < 1 || c->width > 16384 || c->height > 16384) bad("width and height must be in 1..16384");
      if (!positiveFinite(c->fx) || !positiveFinite(c->fy)) bad("focal lengths must be > 0");
      if (!std::isfinite(c->cx) || !std::isfinite(c->cy)) bad("principal point must be finite");
      if (!positiveFinite(c->near) || !std::isfinite(c->far) || c->far <= c->near) bad("need 0 < near < far");
    } else if (auto* p = std::get_if<Scanner3DParams>(&s.params)) {
      if (p->width < 1 || p->height < 1 || p->width > 4096 || p->height > 4096) bad("width and height must be in 1..4096");
      if (!positiveFinite(p->fov_x) || !positiveFinite(p->fov_y) || p->fov_x >= kPi || p->fov_y >= kPi) bad("fields of view must be in (0, pi)");
      range(p->min_range, p->max_range);
      rate(p->rate);
    } else if (auto* p = std::get_if<LineScannerParams>(&s.params)) {
      if (p->rays < 1 || p->rays > 100000) bad("rays must be in 1..100000");
      if (!positiveFinite(p->fov) || p->fov > 2 * kPi) bad("fov must be in (0, 2 pi]");
      range(p->min_range, p->max_range);
      rate(p->rate);
    } else if (auto* p = std::get_if<Range1DParams>(&s.params)) {
      range(p->min_range, p->max_range);
      rate(p->rate);
    } else if (auto* p = std::get_if<SwitchParams>(&s.params)) {
      if (s.body < 0) bad("a switch must be mounted on a body");
      if (!p->target.empty() && m().findBody(p->target) < 0) bad("unknown target body '" + p->target + "'");
      if (!std::isfinite(p->threshold) || p->threshold < 0) bad("threshold must be >= 0");
      rate(p->rate);
    } else if (auto* p = std::get_if<TactileParams>(&s.params)) {
      if (s.body < 0) bad("a tactile array must be mounted on a body");
      if (p->rows < 1 || p->cols < 1 || p->rows > 1024 || p->cols > 1024) bad("rows and cols must be in 1..1024");
      if (!positiveFinite(p->pitch_x) || !positiveFinite(p->pitch_y)) bad("pitch must be > 0");
      if (!positiveFinite(p->max_pressure)) bad("max_pressure must be > 0");
      if (!std::isfinite(p->tau) || p->tau < 0) bad("tau must be >= 0");
      if (!std::isfinite(p->frame_rate) || p->frame_rate < 0) bad("frame_rate must be >= 0");
      if (!std::isfinite(p->spread) || p->spread < 0) bad("spread must be >= 0");
      if (!positiveFinite(p->depth)) bad("depth must be > 0");
      checkTactileVariant(*p, bad);
    }
  }

  // The readings' imperfections and the curved pad (docs/scene-format.md, the tactile row).
  template <class Bad>
  static void checkTactileVariant(const TactileParams& p, const Bad& bad) {
    if (!std::isfinite(p.noise) || p.noise < 0) bad("noise must be >= 0 Pa");
    if (!std::isfinite(p.offset) || p.offset < 0) bad("offset must be >= 0 Pa");
    if (!(p.dead_fraction >= 0 && p.dead_fraction <= 1)) bad("dead_fraction must be in [0, 1]");
    if (p.bits < 0 || p.bits > 24) bad("bits must be in 0..24 (0: not quantised)");
    if (!std::isfinite(p.threshold) || p.threshold < 0 || p.threshold >= p.max_pressure)
      bad("threshold must be in [0, max_pressure)");
    if (!std::isfinite(p.curvature_radius) || p.curvature_radius < 0) bad("curvature_radius must be >= 0 m (0: flat)");
    // The cells must stay on the near half of the cylinder: the arc spans at most half a turn.
    const double arc = p.curvature_axis == TactileParams::Axis::Y ? p.rows * p.pitch_x : p.cols * p.pitch_y;
    if (p.curvature_radius > 0 && arc > kPi * p.curvature_radius)
      bad("curvature_radius too small: the pad's arc (" + std::to_string(arc) + " m) exceeds half the cylinder's circumference");
  }

  const SceneSpec& spec_;
  std::shared_ptr<SceneModel> model_;
  Diagnostics diag_;
  std::vector<int> frame_body_spec_;      // per frame: index into spec_.bodies, -1 for extra frames
  std::vector<std::string> mimic_names_;  // per joint
};

SceneModelPtr compileScene(const SceneSpec& spec) { return SceneCompiler(spec).run(); }

}  // namespace graspsim

#include "core/physics/mjcf_writer.h"

#include <algorithm>
#include <cmath>
#include <locale>
#include <regex>
#include <sstream>

#include "core/io/export_files.h"

namespace graspsim {

namespace {

// A revolute limit at +-pi or beyond is no stop on that side (as in the other backends); MuJoCo's
// hinge angle is unbounded, so that side's bound moves out of reach.
constexpr double kNoStop = 1e6;  // [rad]

// Joint limits: as stiff as MuJoCo's integrator safety allows (time constant 2 dt, critically
// damped), and like the contacts nearly rigid (impedance 0.99).
constexpr double kLimitImpedance = 0.99;
// Mimic couplings (q = gain q[mimic] + offset) are gears in the hand: rigid like the limits,
// the same time constant 2 dt, critically damped, impedance 0.99 (README.md, "Coupled joints").
constexpr double kCouplingImpedance = kLimitImpedance;
// Contacts: MuJoCo's soft-constraint impedance d as a function of the penetration. Nearly rigid
// (0.99) at the surface, where the constraint tracks the spring's reference dynamics and friction
// sticks; softening to 0.5 at 1 mm and deeper, so that a deep overlap (a hand placed into an
// object) is pushed out with bounded forces instead of the near-rigid solve's wedge forces.
constexpr double kSurfaceImpedance = 0.99, kDeepImpedance = 0.5;
constexpr double kImpedanceWidth = 0.001;  // [m]
// Elliptic (circular) friction cones: MuJoCo's pyramid is the inscribed one, μN along its two
// tangent axes but μN/√2 along the diagonals (README.md: a block on a diagonal slope slid at
// tan θ = μ − 0.05 with it).
constexpr const char* kFrictionCone = "elliptic";

std::string geomLabel(const Body& body, int k) {
  const std::string& name = body.geometries[k].name;
  return "geometry " + (name.empty() ? std::to_string(k) : "'" + name + "'") + " of body '" + body.name + "'";
}

bool finitePositive(double v) { return std::isfinite(v) && v > 0; }

// MuJoCo's size attribute of a primitive (half extents, radius, half length), after checking it.
std::string primitiveSize(const Body& body, int k, const Shape& shape) {
  std::ostringstream s;
  s.precision(17);
  s.imbue(std::locale::classic());
  bool ok = true;
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    ok = box->size.allFinite() && box->size.minCoeff() > 0;
    s << 0.5 * box->size.x() << " " << 0.5 * box->size.y() << " " << 0.5 * box->size.z();
  } else if (const auto* sphere = std::get_if<SphereShape>(&shape)) {
    ok = finitePositive(sphere->radius);
    s << sphere->radius;
  } else if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
    ok = finitePositive(cyl->radius) && finitePositive(cyl->length);
    s << cyl->radius << " " << 0.5 * cyl->length;
  } else if (const auto* cap = std::get_if<CapsuleShape>(&shape)) {
    ok = finitePositive(cap->radius) && std::isfinite(cap->length) && cap->length >= 0;
    s << cap->radius << " " << 0.5 * cap->length;
  }
  if (!ok) throw InputError(body.geometries[k].loc, geomLabel(body, k) + ": the " + std::string(shapeName(shape)) +
                                                        " needs finite sizes > 0 for the MuJoCo engine");
  return s.str();
}

class MjcfWriter {
 public:
  MjcfWriter(const SceneModel& model, const PhysicsConfig& config, const MjLayout& layout, MjcfTarget target)
      : model_(model), config_(config), layout_(layout), target_(target) {
    out_.precision(17);
    out_.imbue(std::locale::classic());
  }

  Mjcf write() {
    header();
    assets();
    out_ << "<worldbody>\n";
    for (int b : layout_.roots) body(b);
    out_ << "</worldbody>\n";
    pairs();
    equalities();
    out_ << "</mujoco>\n";
    result_.xml = out_.str();
    return std::move(result_);
  }

 private:
  void header() {
    const double dt = config_.dt;
    // Contacts alive at once: a generous budget per rigid body; beyond it MuJoCo drops contacts
    // and warns (the engine passes the warning on). Pyramid rows: 4 per contact, 1 per limit,
    // 1 per coupling.
    const long rigid = std::count_if(model_.bodies.begin(), model_.bodies.end(),
                                     [](const Body& b) { return b.kind == BodyKind::Rigid; });
    const long coupled = std::count_if(model_.joints.begin(), model_.joints.end(), [](const Joint& j) { return j.mimic >= 0; });
    const long ncon = std::clamp<long>(16 * rigid, 100, 1000);
    const long njmax = 4 * ncon + static_cast<long>(model_.joints.size()) + coupled;
    out_ << "<mujoco model=\"graspsim\">\n"
         << "<compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\" boundmass=\"0\" boundinertia=\"0\"/>\n"
         << "<option timestep=\"" << dt << "\" iterations=\"" << config_.solver_iterations << "\" gravity=\""
         << vec(model_.gravity) << "\" integrator=\"Euler\" solver=\"Newton\" cone=\"" << kFrictionCone << "\" impratio=\"1\">\n"
         << "<flag multiccd=\"enable\"/>\n</option>\n"
         << "<size nconmax=\"" << ncon << "\" njmax=\"" << njmax << "\"/>\n";
  }

  void assets() {
    out_ << "<asset>\n";
    for (size_t b = 0; b < model_.bodies.size(); ++b)
      for (size_t k = 0; k < model_.bodies[b].geometries.size(); ++k) {
        const Geometry& g = model_.bodies[b].geometries[k];
        if (layout_.bodies[b].box_hull[k]) boxHull(static_cast<int>(b), static_cast<int>(k));
        const auto* mesh = std::get_if<MeshShape>(&g.shape);
        if (!mesh) continue;
        const Body& body = model_.bodies[b];
        if (!mesh->mesh || mesh->mesh->triangles.size() < 4)
          throw InputError(g.loc, geomLabel(body, static_cast<int>(k)) + ": the mesh needs at least 4 triangles for the MuJoCo engine");
        const std::string defect = findMeshDefect(*mesh->mesh);
        if (!defect.empty()) throw InputError(g.loc, geomLabel(body, static_cast<int>(k)) + ": " + defect);
        const std::vector<ConvexPiece>& pieces = layout_.bodies[b].pieces[k];
        for (size_t i = 0; i < pieces.size(); ++i) piece(static_cast<int>(b), static_cast<int>(k), static_cast<int>(i));
        if (!pieces.empty()) continue;
        const std::string name = "m" + std::to_string(b) + "_" + std::to_string(k);
        out_ << "<mesh name=\"" << name << "\" file=\"" << name << ".stl\"/>\n";
        result_.meshes.push_back({name + ".stl", binaryStl(*mesh->mesh)});
      }
    out_ << "</asset>\n";
  }

  // A convex piece as an inline mesh of its points: without faces MuJoCo uses their hull.
  void piece(int b, int k, int i) {
    out_ << "<mesh name=\"m" << b << "_" << k << "_" << i << "\" vertex=\"";
    const std::vector<Vec3>& points = layout_.bodies[b].pieces[k][i].points;
    for (size_t n = 0; n < points.size(); ++n) out_ << (n ? " " : "") << vec(points[n]);
    out_ << "\"/>\n";
    ++result_.convex_pieces;
  }

  // A box's hull twin (mjcf_layout.h, box_hull): an inline mesh of its eight corners.
  void boxHull(int b, int k) {
    const Body& body = model_.bodies[b];
    primitiveSize(body, k, body.geometries[k].shape);  // checks the sizes first
    const Vec3 h = 0.5 * std::get<BoxShape>(body.geometries[k].shape).size;
    out_ << "<mesh name=\"" << hullMeshName(b, k) << "\" vertex=\"";
    for (int i = 0; i < 8; ++i) out_ << (i ? " " : "") << vec(Vec3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
    out_ << "\"/>\n";
  }
  static std::string hullMeshName(int b, int k) { return "m" + std::to_string(b) + "_" + std::to_string(k) + "_hull"; }

  void body(int b) {
    const MjBodyPlan& p = layout_.bodies[b];
    out_ << "<body name=\"" << mjBodyName(b) << "\" " << placement(p.X_PC) << (mocap(b) ? " mocap=\"true\"" : "") << ">\n";
    if (p.mount == MjMount::Free && !mocap(b)) out_ << "<freejoint name=\"f" << b << "\"/>\n";
    if (p.mount == MjMount::Joint) joint(b);
    inertial(b);
    for (size_t k = 0; k < model_.bodies[b].geometries.size(); ++k) geom(b, static_cast<int>(k));
    for (int child : p.children) body(child);
    out_ << "</body>\n";
  }

  // The joint at the child's body origin (the joint frame at q = 0), axis_J, both in C.
  void joint(int b) {
    const MjBodyPlan& p = layout_.bodies[b];
    const JointAttachment& a = layout_.articulation.joints[p.attachment];
    const Joint& j = model_.joints[a.joint];
    const Pose X_CB = p.X_BC.inverse();
    const bool revolute = j.type == JointType::Revolute;
    out_ << "<joint name=\"" << mjJointName(a.joint) << "\" type=\"" << (revolute ? "hinge" : "slide") << "\" pos=\""
         << vec(X_CB.translation()) << "\" axis=\"" << vec(X_CB.linear() * a.axis_J) << "\"";
    if (!std::isfinite(j.limits.lower) || !std::isfinite(j.limits.upper) || j.limits.lower > j.limits.upper)
      throw InputError(j.loc, "joint '" + j.name + "' needs finite limits lower <= upper for the MuJoCo engine");
    const bool free_below = revolute && j.limits.lower <= -kPi, free_above = revolute && j.limits.upper >= kPi;
    if (free_below && free_above) {
      out_ << " limited=\"false\"/>\n";
      return;
    }
    out_ << " limited=\"true\" range=\"" << (free_below ? -kNoStop : j.limits.lower) << " "
         << (free_above ? kNoStop : j.limits.upper) << "\" solreflimit=\"" << 2 * config_.dt << " 1\" solimplimit=\""
         << kLimitImpedance << " " << kLimitImpedance << " 0.001\"/>\n";
  }

  // A kinematic body of a file for plain MuJoCo (MjcfTarget).
  bool mocap(int b) const {
    return target_ == MjcfTarget::File && model_.bodies[b].kind == BodyKind::Kinematic && layout_.bodies[b].mount == MjMount::Free;
  }

  // Whether MuJoCo moves body b: it or a body it is nested in has a joint.
  bool carriesDofs(int b) const {
    for (; b >= 0; b = layout_.bodies[b].parent) {
      if (layout_.bodies[b].mount == MjMount::Joint) return true;
      if (layout_.bodies[b].mount == MjMount::Free) return !mocap(b);
    }
    return false;
  }

  void inertial(int b) {
    const Body& body = model_.bodies[b];
    if (body.kind == BodyKind::Fixed || (body.kind == BodyKind::Kinematic && !carriesDofs(b))) return;  // no mass needed
    const bool rigid = body.kind == BodyKind::Rigid;
    const Vec3 moments = rigid ? layout_.bodies[b].moments : Vec3::Constant(kKinematicInertia);
    out_ << "<inertial pos=\"0 0 0\" mass=\"" << (rigid ? body.mass.mass : kKinematicMass) << "\" diaginertia=\""
         << vec(moments) << "\"/>\n";
  }

  void geom(int b, int k) {
    const Body& body = model_.bodies[b];
    const Geometry& g = body.geometries[k];
    if (!g.X_BG.matrix().allFinite())
      throw InputError(g.loc, geomLabel(body, k) + " has a non-finite pose");
    const Pose X_CG = layout_.bodies[b].X_BC.inverse() * g.X_BG;
    const size_t pieces = layout_.bodies[b].pieces[k].size();
    for (size_t i = 0; i < pieces; ++i)
      out_ << "<geom name=\"" << mjGeomName(b, k, static_cast<int>(i)) << "\" " << placement(X_CG)
           << " contype=\"0\" conaffinity=\"0\" type=\"mesh\" mesh=\"m" << b << "_" << k << "_" << i << "\"/>\n";
    if (pieces > 0) return;
    out_ << "<geom name=\"" << mjGeomName(b, k) << "\" " << placement(X_CG);
    if (std::holds_alternative<MeshShape>(g.shape)) {
      // MuJoCo 2.2 builds the hull graph of a mesh with faces only for geoms with a contype or
      // conaffinity; without it every support query scans all vertices (70 % of a soda-can trial).
      // contype 1 with conaffinity 0 everywhere still makes no automatic pair.
      out_ << " contype=\"1\" conaffinity=\"0\" type=\"mesh\" mesh=\"m" << b << "_" << k << "\"/>\n";
      return;
    }
    out_ << " contype=\"0\" conaffinity=\"0\" type=\"" << shapeName(g.shape) << "\" size=\"" << primitiveSize(body, k, g.shape) << "\"/>\n";
    if (layout_.bodies[b].box_hull[k])
      out_ << "<geom name=\"" << mjGeomName(b, k, kBoxHull) << "\" " << placement(X_CG)
           << " contype=\"0\" conaffinity=\"0\" type=\"mesh\" mesh=\"" << hullMeshName(b, k) << "\"/>\n";
  }

  // Every pair graspsim lets collide, with its friction and the contact spring per unit effective
  // mass as MuJoCo's direct reference (solref = -k/m_eff, -c/m_eff). margin = gap: points are
  // made within the margin but are no constraint (and carry no force) until the bodies touch.
  void pairs() {
    out_ << "<contact>\n";
    for (const MjPairPlan& p : layout_.pairs) {
      // MuJoCo divides the direct stiffness by dmax^2 and the damping by dmax (dmax = solimp[1],
      // here the deep value) and multiplies by the impedance d: these factors make the reference
      // at the surface, where d = kSurfaceImpedance, exactly -k/m_eff r - c/m_eff v.
      const double m = p.spring.mass, scale = kDeepImpedance / kSurfaceImpedance;
      out_ << "<pair geom1=\"" << mjGeomName(p.body_a, p.geom_a, p.piece_a) << "\" geom2=\""
           << mjGeomName(p.body_b, p.geom_b, p.piece_b)
           << "\" condim=\"3\" friction=\"" << p.friction << " " << p.friction << " 0 0 0\" solref=\""
           << -p.spring.stiffness / m * scale * scale << " " << -p.spring.damping / m * scale << "\" solimp=\""
           << kSurfaceImpedance << " " << kDeepImpedance << " " << kImpedanceWidth << "\" margin=\"" << config_.contact.margin
           << "\" gap=\"" << config_.contact.margin << "\"/>\n";
    }
    out_ << "</contact>\n";
  }

  // Every coupled joint whose follower and master are both MuJoCo joints (both move rigid bodies)
  // as a joint equality: q_follower = offset + gain q_master (polycoef; both joints' qpos0 is 0).
  // A coupling with a kinematic side is the program's to keep, not the engine's.
  void equalities() {
    const std::vector<int>& attached = layout_.articulation.joint_attachment;
    std::ostringstream rows;
    rows.precision(17);
    rows.imbue(std::locale::classic());
    for (size_t j = 0; j < model_.joints.size(); ++j) {
      const Joint& joint = model_.joints[j];
      if (joint.mimic < 0 || attached[j] < 0 || attached[joint.mimic] < 0) continue;
      if (!std::isfinite(joint.gain) || !std::isfinite(joint.offset))
        throw InputError(joint.loc, "joint '" + joint.name + "' needs a finite mimic gain and offset for the MuJoCo engine");
      rows << "<joint joint1=\"" << mjJointName(static_cast<int>(j)) << "\" joint2=\"" << mjJointName(joint.mimic)
           << "\" polycoef=\"" << joint.offset << " " << joint.gain << " 0 0 0\" solref=\"" << 2 * config_.dt
           << " 1\" solimp=\"" << kCouplingImpedance << " " << kCouplingImpedance << " 0.001\"/>\n";
    }
    if (!rows.str().empty()) out_ << "<equality>\n" << rows.str() << "</equality>\n";
  }

  std::string vec(const Vec3& v) const {
    std::ostringstream s;
    s.precision(17);
    s.imbue(std::locale::classic());
    s << v.x() << " " << v.y() << " " << v.z();
    return s.str();
  }

  std::string placement(const Pose& X) const {
    const Quat q(X.linear());
    std::ostringstream s;
    s.precision(17);
    s.imbue(std::locale::classic());
    s << "pos=\"" << vec(X.translation()) << "\" quat=\"" << q.w() << " " << q.x() << " " << q.y() << " " << q.z() << "\"";
    return s.str();
  }

  const SceneModel& model_;
  const PhysicsConfig& config_;
  const MjLayout& layout_;
  const MjcfTarget target_;
  std::ostringstream out_;
  Mjcf result_;
};

}  // namespace

std::string mjBodyName(int body) { return "b" + std::to_string(body); }
std::string mjGeomName(int body, int geom, int piece) {
  const std::string base = "g" + std::to_string(body) + "_" + std::to_string(geom);
  if (piece == kBoxHull) return base + "_hull";
  return piece < 0 ? base : base + "_" + std::to_string(piece);
}
std::string mjJointName(int joint) { return "j" + std::to_string(joint); }

Mjcf writeMjcf(const SceneModel& model, const PhysicsConfig& config, const MjLayout& layout, MjcfTarget target) {
  return MjcfWriter(model, config, layout, target).write();
}

Mjcf exportMjcf(const SceneModel& model, const PhysicsConfig& config) {
  return writeMjcf(model, config, planMujocoLayout(model, config), MjcfTarget::File);
}

void writeMjcfFiles(const Mjcf& mjcf, const std::string& xml_path) { writeExportFiles(xml_path, mjcf.xml, mjcf.meshes); }

std::string explainMjNames(const SceneModel& model, const std::string& text) {
  static const std::regex name(R"(\b([bgmjf])(\d+)(?:_(\d+))?(?:_\d+)?\b)");  // a piece's index needs no words
  std::string out;
  auto last = text.cbegin();
  for (std::sregex_iterator it(text.begin(), text.end(), name), end; it != end; ++it) {
    const std::smatch& m = *it;
    out.append(last, m[0].first);
    out += m.str();
    const char kind = m.str(1)[0];
    const size_t i = std::stoul(m.str(2));
    const bool sub = m[3].matched;
    if ((kind == 'g' || kind == 'm') && sub && i < model.bodies.size() && std::stoul(m.str(3)) < model.bodies[i].geometries.size())
      out += " (" + geomLabel(model.bodies[i], std::stoi(m.str(3))) + ")";
    else if ((kind == 'b' || kind == 'f') && !sub && i < model.bodies.size())
      out += " (body '" + model.bodies[i].name + "')";
    else if (kind == 'j' && !sub && i < model.joints.size())
      out += " (joint '" + model.joints[i].name + "')";
    last = m[0].second;
  }
  out.append(last, text.cend());
  return out;
}

}  // namespace graspsim

#include "core/io/urdf_export.h"

#include <locale>
#include <sstream>

#include <pugixml.hpp>

#include "core/kinematics/forward.h"
#include "core/scene/state.h"

namespace graspsim {

namespace {

std::string nums(std::initializer_list<double> values) { return exactNumbers(values); }

// The shortest text that reads back as the same float (colours are floats).
std::string floatText(float v) {
  for (int digits = 1;; ++digits) {
    std::ostringstream s;
    s.imbue(std::locale::classic());
    s.precision(digits);
    s << v;
    if (digits >= 9 || std::stof(s.str()) == v) return s.str();
  }
}

void setOrigin(pugi::xml_node parent, const Pose& X) {
  pugi::xml_node o = parent.append_child("origin");
  const Vec3 p = X.translation();
  const Vec3 rpy = rpyFromRotation(X.linear());
  o.append_attribute("xyz") = nums({p.x(), p.y(), p.z()}).c_str();
  o.append_attribute("rpy") = nums({rpy.x(), rpy.y(), rpy.z()}).c_str();
}

class UrdfWriter {
 public:
  explicit UrdfWriter(const SceneModel& model) : m_(model) {
    SimState zero = makeInitialState(m_);
    zero.q.setZero();
    forwardKinematics(m_, zero);
    X_WF_ = zero.X_WF;
  }

  UrdfExport write() {
    pugi::xml_node robot = doc_.append_child("robot");
    robot.append_attribute("name") = (m_.name.empty() ? "graspsim" : m_.name).c_str();
    const int root = rootBody();
    for (size_t b = 0; b < m_.bodies.size(); ++b) link(robot, static_cast<int>(b));
    for (size_t b = 0; b < m_.bodies.size(); ++b)
      if (static_cast<int>(b) != root) joint(robot, static_cast<int>(b));
    for (size_t f = 0; f < m_.frames.size(); ++f) frame(robot, static_cast<int>(f), root);
    if (m_.frames[m_.bodies[root].frame].motion == FrameMotion::Joint) base(robot, root);
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!-- written by graspsim export --urdf (docs/export-import.md) -->\n";
    doc_.save(out, "  ", pugi::format_indent | pugi::format_no_declaration);
    result_.xml = out.str();
    return std::move(result_);
  }

 private:
  int rootBody() const {
    std::vector<std::string> roots;
    int root = -1;
    for (size_t b = 0; b < m_.bodies.size(); ++b)
      if (m_.parentBody(static_cast<int>(b)) < 0) roots.push_back(m_.bodies[root = static_cast<int>(b)].name);
    if (roots.size() != 1) {
      std::string names;
      for (const auto& r : roots) names += (names.empty() ? "'" : ", '") + r + "'";
      throw InputError(SourceLoc{m_.source, 0}, "a URDF robot is one tree of bodies, but the scene has " +
                                                    std::to_string(roots.size()) + " bodies on the world (" + names + ")");
    }
    return root;
  }

  void link(pugi::xml_node robot, int b) {
    const Body& body = m_.bodies[b];
    pugi::xml_node l = robot.append_child("link");
    l.append_attribute("name") = body.name.c_str();
    pugi::xml_node ext = l.append_child("graspsim");
    ext.append_attribute("kind") = bodyKindName(body.kind);
    ext.append_attribute("material") = m_.materials[body.material].name.c_str();
    if (body.mass.mass > 0) inertial(l, body.mass);
    for (size_t k = 0; k < body.geometries.size(); ++k) geometry(l, b, static_cast<int>(k));
  }

  static void inertial(pugi::xml_node l, const MassProperties& mp) {
    pugi::xml_node in = l.append_child("inertial");
    setOrigin(in, Pose(Eigen::Translation3d(mp.com)));
    in.append_child("mass").append_attribute("value") = nums({mp.mass}).c_str();
    pugi::xml_node I = in.append_child("inertia");
    const char* names[6] = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
    const double values[6] = {mp.inertia(0, 0), mp.inertia(0, 1), mp.inertia(0, 2),
                              mp.inertia(1, 1), mp.inertia(1, 2), mp.inertia(2, 2)};
    for (int i = 0; i < 6; ++i) I.append_attribute(names[i]) = nums({values[i]}).c_str();
  }

  // Each geometry as a visual and a collision of the same shape; a capsule as a cylinder and two
  // end spheres (URDF has no capsule).
  void geometry(pugi::xml_node l, int b, int k) {
    const Geometry& g = m_.bodies[b].geometries[k];
    if (const auto* cap = std::get_if<CapsuleShape>(&g.shape)) {
      shape(l, g, g.X_BG, "cylinder", {{"radius", cap->radius}, {"length", cap->length}});
      for (int end = 0; end < 2; ++end) {
        Geometry sphere = g;  // named apart: geometry names are unique within a body
        if (!g.name.empty()) sphere.name = g.name + "_end" + std::to_string(end);
        shape(l, sphere, g.X_BG * Pose(Eigen::Translation3d(0, 0, (end - 0.5) * cap->length)), "sphere", {{"radius", cap->radius}});
      }
    } else if (const auto* box = std::get_if<BoxShape>(&g.shape)) {
      shape(l, g, g.X_BG, "box", {}, nums({box->size.x(), box->size.y(), box->size.z()}));
    } else if (const auto* s = std::get_if<SphereShape>(&g.shape)) {
      shape(l, g, g.X_BG, "sphere", {{"radius", s->radius}});
    } else if (const auto* c = std::get_if<CylinderShape>(&g.shape)) {
      shape(l, g, g.X_BG, "cylinder", {{"radius", c->radius}, {"length", c->length}});
    } else if (const auto* mesh = std::get_if<MeshShape>(&g.shape)) {
      const std::string file = m_.bodies[b].name + "_" + std::to_string(k) + ".stl";
      result_.meshes.push_back({file, binaryStl(*mesh->mesh)});
      shape(l, g, g.X_BG, "mesh", {}, "", file);
    }
  }

  void shape(pugi::xml_node l, const Geometry& g, const Pose& X, const char* type,
             std::initializer_list<std::pair<const char*, double>> sizes, const std::string& box_size = "",
             const std::string& mesh_file = "") {
    for (const char* element : {"visual", "collision"}) {
      pugi::xml_node e = l.append_child(element);
      if (!g.name.empty()) e.append_attribute("name") = g.name.c_str();
      setOrigin(e, X);
      pugi::xml_node s = e.append_child("geometry").append_child(type);
      for (const auto& [name, value] : sizes) s.append_attribute(name) = nums({value}).c_str();
      if (!box_size.empty()) s.append_attribute("size") = box_size.c_str();
      if (!mesh_file.empty()) s.append_attribute("filename") = mesh_file.c_str();
      if (std::string(element) != "visual") continue;
      const std::string rgba = floatText(g.color.r) + " " + floatText(g.color.g) + " " + floatText(g.color.b) + " " +
                               floatText(g.color.a);
      pugi::xml_node mat = e.append_child("material");
      mat.append_attribute("name") = ("rgba " + rgba).c_str();
      mat.append_child("color").append_attribute("rgba") = rgba.c_str();
    }
  }

  // The joint (or fixed joint) hanging body b on its parent body, at the zero configuration.
  void joint(pugi::xml_node robot, int b) {
    const int parent = m_.parentBody(b);
    const Frame& f = m_.frames[m_.bodies[b].frame];
    pugi::xml_node j = robot.append_child("joint");
    const Joint* moving = f.motion == FrameMotion::Joint ? &m_.joints[f.joint] : nullptr;
    j.append_attribute("name") = (moving ? moving->name : m_.bodies[b].name + "_weld").c_str();
    j.append_attribute("type") = !moving ? "fixed" : moving->type == JointType::Prismatic ? "prismatic" : "revolute";
    setOrigin(j, X_WF_[m_.bodies[parent].frame].inverse() * X_WF_[m_.bodies[b].frame]);
    j.append_child("parent").append_attribute("link") = m_.bodies[parent].name.c_str();
    j.append_child("child").append_attribute("link") = m_.bodies[b].name.c_str();
    if (moving) jointDetails(j, *moving);
  }

  void jointDetails(pugi::xml_node j, const Joint& joint) {
    j.append_child("axis").append_attribute("xyz") = nums({joint.axis.x(), joint.axis.y(), joint.axis.z()}).c_str();
    pugi::xml_node lim = j.append_child("limit");
    lim.append_attribute("lower") = nums({joint.limits.lower}).c_str();
    lim.append_attribute("upper") = nums({joint.limits.upper}).c_str();
    lim.append_attribute("effort") = nums({joint.limits.effort}).c_str();
    lim.append_attribute("velocity") = nums({joint.limits.velocity}).c_str();
    if (joint.damping != 0) j.append_child("dynamics").append_attribute("damping") = nums({joint.damping}).c_str();
    if (joint.mimic >= 0) {
      pugi::xml_node mimic = j.append_child("mimic");
      mimic.append_attribute("joint") = m_.joints[joint.mimic].name.c_str();
      mimic.append_attribute("multiplier") = nums({joint.gain}).c_str();
      mimic.append_attribute("offset") = nums({joint.offset}).c_str();
    }
    j.append_child("graspsim").append_attribute("acceleration") = nums({joint.limits.acceleration}).c_str();
  }

  // A root body moving on the world through a joint (the LWA3's first axis) hangs on an empty
  // base link, which the import reads as the world again.
  void base(pugi::xml_node robot, int root) {
    const std::string name = m_.bodies[root].name + "_world";
    robot.prepend_child("link").append_attribute("name") = name.c_str();
    const Joint& joint = m_.joints[m_.frames[m_.bodies[root].frame].joint];
    pugi::xml_node j = robot.append_child("joint");
    j.append_attribute("name") = joint.name.c_str();
    j.append_attribute("type") = joint.type == JointType::Prismatic ? "prismatic" : "revolute";
    setOrigin(j, X_WF_[m_.bodies[root].frame]);
    j.append_child("parent").append_attribute("link") = name.c_str();
    j.append_child("child").append_attribute("link") = m_.bodies[root].name.c_str();
    jointDetails(j, joint);
  }

  // A named frame inside the robot: a massless link on a fixed joint to its parent's link.
  void frame(pugi::xml_node robot, int f, int root) {
    const Frame& fr = m_.frames[f];
    if (fr.body >= 0 || fr.parent < 0 || !insideRobot(f, root)) return;
    robot.append_child("link").append_attribute("name") = fr.name.c_str();
    pugi::xml_node j = robot.append_child("joint");
    j.append_attribute("name") = (fr.name + "_weld").c_str();
    j.append_attribute("type") = "fixed";
    setOrigin(j, fr.X_PF);
    j.append_child("parent").append_attribute("link") = m_.frames[fr.parent].name.c_str();
    j.append_child("child").append_attribute("link") = fr.name.c_str();
  }

  // Whether frame f hangs, through frames, on the root body's frame (or a body below it).
  bool insideRobot(int f, int root) const {
    for (int p = m_.frames[f].parent; p >= 0; p = m_.frames[p].parent)
      if (m_.frames[p].body >= 0) return m_.frames[p].body == root || m_.parentBody(m_.frames[p].body) >= 0;
    return false;
  }

  const SceneModel& m_;
  std::vector<Pose> X_WF_;
  pugi::xml_document doc_;
  UrdfExport result_;
};

}  // namespace

UrdfExport exportUrdf(const SceneModel& model) { return UrdfWriter(model).write(); }

}  // namespace graspsim

#include "core/io/urdf_import.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <locale>
#include <mutex>
#include <set>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "core/common/error.h"
#include "core/common/math.h"
#include "core/io/export_files.h"
#include "core/io/urdf_check.h"
#include "core/io/utf8.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

std::string nums(std::initializer_list<double> values) { return exactNumbers(values); }
std::string num(double v) { return exactNumbers({v}); }

// urdfdom's messages (console_bridge), collected instead of printed while it parses.
class CollectMessages : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) text_ += (text_.empty() ? "" : "; ") + text;
  }
  std::string text_;
};

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string& text, const std::string& path) {
  static std::mutex console_mutex;  // console_bridge has one output handler per process
  const std::lock_guard<std::mutex> lock(console_mutex);
  CollectMessages messages;
  console_bridge::useOutputHandler(&messages);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {
    messages.text_ += e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) throw InputError(SourceLoc{path, 0}, "urdfdom cannot read the URDF: " + messages.text_);
  return model;
}

pugi::xml_document parseDocument(const std::string& text, const std::string& path, const LineIndex& lines) {
  if (const size_t bad = findInvalidUtf8(text); bad != std::string::npos)
    throw InputError(SourceLoc{path, lines.lineOf(static_cast<ptrdiff_t>(bad))}, describeInvalidUtf8(text, bad));
  pugi::xml_document doc;
  const unsigned flags = (pugi::parse_default | pugi::parse_doctype) & ~pugi::parse_pi;
  const pugi::xml_parse_result parsed = doc.load_buffer(text.data(), text.size(), flags, pugi::encoding_utf8);
  if (!parsed) throw InputError(SourceLoc{path, lines.lineOf(parsed.offset)}, std::string("malformed XML: ") + parsed.description());
  for (pugi::xml_node n = doc.first_child(); n; n = n.next_sibling())
    if (n.type() == pugi::node_doctype)
      throw InputError(SourceLoc{path, lines.lineOf(n.offset_debug())}, "DOCTYPE declarations (and entities) are not allowed");
  return doc;
}

Mat3 rotationOf(const urdf::Rotation& r) { return Quat(r.w, r.x, r.y, r.z).normalized().toRotationMatrix(); }

void setPose(pugi::xml_node el, const urdf::Pose& X) {
  double roll = 0, pitch = 0, yaw = 0;
  X.rotation.getRPY(roll, pitch, yaw);
  if (X.position.x != 0 || X.position.y != 0 || X.position.z != 0)
    el.append_attribute("pos") = nums({X.position.x, X.position.y, X.position.z}).c_str();
  if (roll != 0 || pitch != 0 || yaw != 0) el.append_attribute("rpy") = nums({roll, pitch, yaw}).c_str();
}

// The graspsim scene XML of one parsed and checked robot.
class SceneEmitter {
 public:
  SceneEmitter(const urdf::ModelInterface& robot, const UrdfElements& elements, const std::string& path,
               const LineIndex& lines, const std::string& relocate_to)
      : robot_(robot), elements_(elements), path_(path), lines_(lines), relocate_to_(relocate_to) {}

  std::string emit() {
    pugi::xml_node root = doc_.append_child("graspsim");
    root.append_attribute("name") = robot_.getName().c_str();
    pugi::xml_node device = root.append_child("device");
    device.append_attribute("name") = robot_.getName().c_str();
    link(*robot_.getRoot(), device, nullptr, "kinematic");
    diag_.throwIfAny();
    std::ostringstream out;
    out << "<?xml version=\"1.0\"?>\n<!-- converted by graspsim from the URDF " << fs::path(path_).filename().string()
        << " (docs/export-import.md) -->\n";
    doc_.save(out, "  ", pugi::format_indent | pugi::format_no_declaration);
    return out.str();
  }

 private:
  SourceLoc at(pugi::xml_node n) const { return {path_, lines_.lineOf(n.offset_debug())}; }

  // A link without mass, geometry or children, hanging on a fixed joint, is a named frame.
  static bool isFrame(const urdf::Link& l, const urdf::Joint* via) {
    return via && via->type == urdf::Joint::FIXED && !l.inertial && l.collision_array.empty() && l.visual_array.empty() &&
           l.child_joints.empty();
  }

  // graspsim's own attributes of a link or joint: <graspsim .../> inside it (docs/export-import.md).
  static std::string extension(pugi::xml_node n, const char* attribute, const std::string& fallback) {
    const pugi::xml_attribute a = n.child("graspsim").attribute(attribute);
    return a ? a.value() : fallback;
  }
  void checkExtension(pugi::xml_node n, const std::set<std::string>& known) {
    for (pugi::xml_node ext = n.child("graspsim"); ext; ext = ext.next_sibling("graspsim"))
      for (pugi::xml_attribute a = ext.first_attribute(); a; a = a.next_attribute())
        if (!known.count(a.name()))
          diag_.error(at(ext), std::string("<graspsim> attribute '") + a.name() + "' is not known inside <" + n.name() + ">");
  }

  void link(const urdf::Link& l, pugi::xml_node parent, const urdf::Joint* via, const std::string& parent_kind) {
    const pugi::xml_node source = elements_.links.at(l.name);
    if (!via && !l.inertial && l.collision_array.empty() && l.visual_array.empty()) {
      // An empty root link ("world", or a base of nothing) is where the robot is mounted: its
      // children hang on the include's parent, through their joints.
      for (const auto& child_joint : childJointsInFileOrder(l))
        link(*robot_.getLink(child_joint->child_link_name), parent, child_joint.get(), "kinematic");
      return;
    }
    checkExtension(source, {"kind", "material"});
    if (isFrame(l, via)) {
      pugi::xml_node frame = parent.append_child("frame");
      frame.append_attribute("name") = l.name.c_str();
      setPose(frame, via->parent_to_joint_origin_transform);
      return;
    }
    // Kinds: the root is moved by the program (the mount), a link on a fixed joint is welded to
    // its parent and shares its kind, one on a moving joint has full dynamics.
    const bool root = parent.name() == std::string("device");
    const std::string fallback = root && (!via || via->type == urdf::Joint::FIXED) ? "kinematic"
                                 : via->type == urdf::Joint::FIXED                   ? parent_kind
                                                                                     : "rigid";
    const std::string kind = extension(source, "kind", fallback);
    pugi::xml_node body = parent.append_child("body");
    body.append_attribute("name") = l.name.c_str();
    body.append_attribute("kind") = kind.c_str();
    if (const std::string material = extension(source, "material", ""); !material.empty())
      body.append_attribute("material") = material.c_str();
    if (via) {
      setPose(body, via->parent_to_joint_origin_transform);
      joint(*via, body);
    }
    if (l.inertial) inertial(*l.inertial, body);
    geometries(l, body);
    for (const auto& child_joint : childJointsInFileOrder(l))
      link(*robot_.getLink(child_joint->child_link_name), body, child_joint.get(), kind);
  }

  std::vector<urdf::JointSharedPtr> childJointsInFileOrder(const urdf::Link& l) const {
    std::vector<urdf::JointSharedPtr> out = l.child_joints;
    std::sort(out.begin(), out.end(), [&](const auto& a, const auto& b) {
      return elements_.joints.at(a->name).offset_debug() < elements_.joints.at(b->name).offset_debug();
    });
    return out;
  }

  void joint(const urdf::Joint& j, pugi::xml_node body) {
    if (j.type == urdf::Joint::FIXED) return;  // welded: no <joint>
    const pugi::xml_node source = elements_.joints.at(j.name);
    checkExtension(source, {"acceleration"});
    pugi::xml_node el = body.append_child("joint");
    el.append_attribute("name") = j.name.c_str();
    el.append_attribute("type") = j.type == urdf::Joint::PRISMATIC ? "prismatic" : "revolute";
    el.append_attribute("axis") = nums({j.axis.x, j.axis.y, j.axis.z}).c_str();
    const bool continuous = j.type == urdf::Joint::CONTINUOUS;
    // A continuous joint has no stops: graspsim's revolute range of a full turn.
    el.append_attribute("lower") = num(continuous ? -kPi : j.limits->lower).c_str();
    el.append_attribute("upper") = num(continuous ? kPi : j.limits->upper).c_str();
    if (j.limits && j.limits->velocity > 0) el.append_attribute("velocity") = num(j.limits->velocity).c_str();
    if (j.limits && j.limits->effort > 0) el.append_attribute("effort") = num(j.limits->effort).c_str();
    if (const std::string a = extension(source, "acceleration", ""); !a.empty()) el.append_attribute("acceleration") = a.c_str();
    if (j.dynamics && j.dynamics->damping != 0) el.append_attribute("damping") = num(j.dynamics->damping).c_str();
    if (j.mimic) {
      el.append_attribute("mimic") = j.mimic->joint_name.c_str();
      el.append_attribute("gain") = num(j.mimic->multiplier).c_str();
      el.append_attribute("offset") = num(j.mimic->offset).c_str();
    }
  }

  // URDF's inertia is about the COM in the inertial frame; graspsim's in body axes.
  static void inertial(const urdf::Inertial& in, pugi::xml_node body) {
    pugi::xml_node el = body.append_child("inertial");
    Mat3 I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Mat3 R = rotationOf(in.origin.rotation);
    const Mat3 I_B = R * I * R.transpose();
    const urdf::Vector3& c = in.origin.position;
    el.append_attribute("mass") = num(in.mass).c_str();
    el.append_attribute("com") = nums({c.x, c.y, c.z}).c_str();
    el.append_attribute("inertia") =
        nums({I_B(0, 0), I_B(1, 1), I_B(2, 2), I_B(0, 1), I_B(0, 2), I_B(1, 2)}).c_str();
  }

  // Collision geometry becomes graspsim's geometry (which is both), coloured by the link's
  // visual of the same index; a link with visuals only gets them as its geometry.
  void geometries(const urdf::Link& l, pugi::xml_node body) {
    for (size_t k = 0; k < l.collision_array.size(); ++k) {
      const urdf::Collision& c = *l.collision_array[k];
      const urdf::Visual* v = k < l.visual_array.size() ? l.visual_array[k].get() : nullptr;
      geom(l.name, c.name, *c.geometry, c.origin, v ? v->material.get() : nullptr, body);
    }
    if (!l.collision_array.empty()) return;
    for (const auto& v : l.visual_array) geom(l.name, v->name, *v->geometry, v->origin, v->material.get(), body);
  }

  void geom(const std::string& link, const std::string& name, const urdf::Geometry& g, const urdf::Pose& X,
            const urdf::Material* material, pugi::xml_node body) {
    pugi::xml_node el = body.append_child("geom");
    if (!name.empty()) el.append_attribute("name") = name.c_str();
    if (const auto* box = dynamic_cast<const urdf::Box*>(&g)) {
      el.append_attribute("type") = "box";
      el.append_attribute("size") = nums({box->dim.x, box->dim.y, box->dim.z}).c_str();
    } else if (const auto* sphere = dynamic_cast<const urdf::Sphere*>(&g)) {
      el.append_attribute("type") = "sphere";
      el.append_attribute("radius") = num(sphere->radius).c_str();
    } else if (const auto* cyl = dynamic_cast<const urdf::Cylinder*>(&g)) {
      el.append_attribute("type") = "cylinder";
      el.append_attribute("radius") = num(cyl->radius).c_str();
      el.append_attribute("length") = num(cyl->length).c_str();
    } else if (const auto* mesh = dynamic_cast<const urdf::Mesh*>(&g)) {
      el.append_attribute("type") = "mesh";
      el.append_attribute("file") = meshPath(link, mesh->filename).c_str();
      el.append_attribute("scale") = nums({mesh->scale.x, mesh->scale.y, mesh->scale.z}).c_str();
    }
    setPose(el, X);
    if (material && material->color.a > 0) {
      const urdf::Color& c = material->color;
      el.append_attribute("color") = nums({c.r, c.g, c.b, c.a}).c_str();
    }
  }

  // As the scene reader will resolve it (and check it against the allowed directories).
  std::string meshPath(const std::string& link, const std::string& filename) {
    const std::string file_scheme = "file://";
    if (filename.rfind("package://", 0) == 0) {
      diag_.error(at(elements_.links.at(link)), "link '" + link + "': mesh '" + filename +
                                                    "' names a ROS package, which graspsim cannot resolve; give its path "
                                                    "relative to the URDF file");
      return filename;
    }
    const fs::path p = filename.rfind(file_scheme, 0) == 0 ? filename.substr(file_scheme.size()) : filename;
    if (p.is_absolute() || relocate_to_.empty()) return p.string();
    const fs::path from = fs::absolute(fs::path(path_).parent_path()), to = fs::absolute(relocate_to_);
    return (from / p).lexically_normal().lexically_relative(to.lexically_normal()).string();
  }

  const urdf::ModelInterface& robot_;
  const UrdfElements& elements_;
  const std::string& path_;
  const LineIndex& lines_;
  const std::string relocate_to_;
  pugi::xml_document doc_;
  Diagnostics diag_;
};

}  // namespace

bool isUrdfPath(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".urdf";
}

std::string urdfToSceneXml(const std::string& text, const std::string& path, const std::string& relocate_to) {
  const LineIndex lines(text);
  const pugi::xml_document doc = parseDocument(text, path, lines);
  Diagnostics diag;
  const UrdfElements elements = checkUrdfDocument(doc, path, lines, diag);
  diag.throwIfAny();
  const urdf::ModelInterfaceSharedPtr robot = parseWithUrdfdom(text, path);
  return SceneEmitter(*robot, elements, path, lines, relocate_to).emit();
}

}  // namespace graspsim

#include "core/io/scene_xml.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "core/io/mesh_import.h"
#include "core/io/urdf_import.h"
#include "core/io/utf8.h"
#include "core/io/xml_document_checks.h"
#include "core/io/xml_element.h"
#include "core/scene/compile.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

// What an <include> imposes on the top-level items of the included file.
struct IncludeContext {
  std::string parent;            // attach parentless items here ("" = world)
  Pose X = Pose::Identity();     // and premultiply their pose by this
  std::string device;            // device of an enclosing <device>
};

// One open file: its text (kept for line numbers) and where relative paths resolve.
struct OpenFile {
  std::string path;  // as shown in messages
  fs::path dir;
  int base_depth = 0;  // depth of the <include> that brought it in (0: the top-level file)
  std::unique_ptr<LineIndex> lines;
  pugi::xml_document doc;
};

// "64 MiB", or "1000 bytes" for a limit that is no whole number of MiB.
std::string mib(size_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

class SceneXmlReader {
 public:
  // `top_dir`: the directory of the top-level file (or a string's base_dir), always readable.
  SceneXmlReader(const SceneLoadOptions& options, SceneSpec& spec, const std::string& top_dir)
      : options_(options), spec_(spec) {
    dirs_.add(top_dir);
    for (const auto& d : options.allowed_dirs) dirs_.add(d);
  }

  void readTopFile(const std::string& path) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    if (ec) canonical = path;
    readFile(path, canonical.string(), SourceLoc{path, 0}, {}, 0);
  }

  void readText(const std::string& text, const std::string& name, const fs::path& dir, const IncludeContext& ctx,
                int base_depth) {
    auto file = std::make_unique<OpenFile>();
    file->path = name;
    file->dir = dir;
    file->base_depth = base_depth;
    file->lines = std::make_unique<LineIndex>(text);
    if (const size_t bad = findInvalidUtf8(text); bad != std::string::npos) {
      diag_.error({name, file->lines->lineOf(static_cast<ptrdiff_t>(bad))}, describeInvalidUtf8(text, bad));
      return;
    }
    // parse_doctype keeps a DOCTYPE as a node so we can refuse it; pugixml never expands custom
    // entities or fetches external ones, and we reject the document outright anyway.
    const unsigned flags = (pugi::parse_default | pugi::parse_doctype) & ~pugi::parse_pi;
    pugi::xml_parse_result parsed = file->doc.load_buffer(text.data(), text.size(), flags, pugi::encoding_utf8);
    if (!parsed) {
      diag_.error({name, file->lines->lineOf(parsed.offset)}, std::string("malformed XML: ") + parsed.description());
      return;
    }
    for (pugi::xml_node n = file->doc.first_child(); n; n = n.next_sibling()) {
      if (n.type() == pugi::node_doctype) {
        diag_.error({name, file->lines->lineOf(n.offset_debug())}, "DOCTYPE declarations (and entities) are not allowed");
        return;
      }
    }
    pugi::xml_node root = file->doc.document_element();
    if (!checkDocumentShape(root, base_depth, options_.max_element_depth, name, *file->lines, diag_)) return;
    files_.push_back(std::move(file));
    OpenFile& f = *files_.back();
    XmlElement el = element(f, root);
    if (std::string(root.name()) != "graspsim") {
      el.error(std::string("root element must be <graspsim>, got <") + root.name() + ">");
      return;
    }
    if (auto n = el.text("name"); n && spec_.name.empty()) spec_.name = *n;
    if (auto v = el.integer("version"); v && *v != 1) el.attrError("version", "only version 1 is known");
    el.finish();
    readItems(f, root, ctx, /*allow_device=*/true);
  }

 private:
  // `path` names the file in messages and anchors its relative paths; `source` is where it is
  // read from: its canonical path (for includes checked against the allowed directories).
  void readFile(const std::string& path, const std::string& source, const SourceLoc& from, const IncludeContext& ctx,
                int base_depth) {
    for (const auto& open : stack_)
      if (open == source) {
        diag_.error(from, "include cycle: '" + path + "' is already being read");
        return;
      }
    if (static_cast<int>(stack_.size()) >= options_.max_include_depth) {
      diag_.error(from, "includes nested deeper than " + std::to_string(options_.max_include_depth));
      return;
    }
    std::error_code ec;
    if (!fs::is_regular_file(source, ec)) {
      diag_.error(from, "cannot open scene file '" + path + "'");
      return;
    }
    const auto size = fs::file_size(source, ec);
    if (ec || size > options_.max_file_bytes) {
      diag_.error(from, "scene file '" + path + "' is too large (limit " + mib(options_.max_file_bytes) + ")");
      return;
    }
    if ((total_bytes_ += size) > options_.max_total_bytes) {
      diag_.error(from, "reading '" + path + "' takes the scene files of this load past " +
                            mib(options_.max_total_bytes) + " in total (the limit); nothing more is included");
      stopped_ = true;
      return;
    }
    std::ifstream in(source, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string name = path;
    if (isUrdfPath(path) && !convertUrdf(text, path, name)) return;
    stack_.push_back(source);
    readText(text, name, fs::path(path).parent_path(), ctx, base_depth);
    stack_.pop_back();
  }

  // A URDF robot (urdf_import.h) is read as the scene XML it converts to, under the same limits
  // and allowed directories; messages about the converted text name it as such. False (the
  // errors recorded) when the URDF is bad.
  bool convertUrdf(std::string& text, const std::string& path, std::string& name) {
    try {
      text = urdfToSceneXml(text, path);
    } catch (const InputError& e) {
      for (const Diagnostic& d : e.diagnostics()) diag_.error(d.where, d.message);
      return false;
    }
    name = path + " (converted from URDF)";
    return true;
  }

  // "include 'x' resolves to '/y', outside ...": why a path is refused.
  std::string outsideMessage(const char* what, const std::string& path, const std::string& canonical) const {
    return std::string(what) + " '" + path + "' resolves to '" + canonical +
           "', outside the directories this scene may read from (" + dirs_.list() +
           "); allow another with --allow-path DIR";
  }

  XmlElement element(OpenFile& f, pugi::xml_node n) { return XmlElement(n, f.path, *f.lines, diag_); }

  // Children of <graspsim> or <device>.
  void readItems(OpenFile& f, pugi::xml_node parent, const IncludeContext& ctx, bool allow_device) {
    for (pugi::xml_node n = parent.first_child(); n; n = n.next_sibling()) {
      if (n.type() != pugi::node_element) continue;
      const std::string tag = n.name();
      if (tag == "include") readInclude(f, n, ctx);
      else if (tag == "body") readBody(f, n, ctx, "", true);
      else if (tag == "frame") readFrame(f, n, ctx, "", true);
      else if (tag == "sensor") readSensor(f, n, ctx, "", true);
      else if (tag == "device" && allow_device) readDevice(f, n, ctx);
      else if (tag == "material" && allow_device) readMaterial(f, n);
      else if (tag == "contact" && allow_device) readContact(f, n);
      else if (tag == "gravity" && allow_device) readGravity(f, n);
      else unknownElement(f, n, parent.name());
    }
  }

  void unknownElement(OpenFile& f, pugi::xml_node n, const char* where) {
    element(f, n).error(std::string("unknown element <") + n.name() + "> inside <" + where + ">");
  }

  // Pose and parent of an item: explicit parent wins; otherwise the include's attachment applies.
  void place(XmlElement& el, const IncludeContext& ctx, const std::string& nested_parent, bool top_level,
             std::string& parent, Pose& pose) {
    pose = el.pose();
    if (!top_level) {
      parent = nested_parent;
      return;
    }
    auto explicit_parent = el.text("parent");
    if (explicit_parent && !explicit_parent->empty()) {
      parent = *explicit_parent;
    } else {
      parent = ctx.parent;
      pose = ctx.X * pose;
    }
  }

  void readInclude(OpenFile& f, pugi::xml_node n, const IncludeContext& ctx) {
    XmlElement el = element(f, n);
    const std::string file = el.requiredText("file");
    IncludeContext inner = ctx;
    const Pose X = el.pose();
    if (auto p = el.text("parent"); p && !p->empty()) {
      inner.parent = *p;
      inner.X = X;
    } else {
      inner.X = ctx.X * X;
    }
    el.finish();
    if (file.empty() || stopped_) return;
    const std::string path = (f.dir / file).lexically_normal().string();
    if (++includes_ > options_.max_includes) {
      el.error("including '" + path + "' goes past the " + std::to_string(options_.max_includes) +
               " includes one scene load may follow (the limit); nothing more is included");
      stopped_ = true;
      return;
    }
    const AllowedDirs::Resolved resolved = dirs_.resolve(path);
    if (resolved.verdict == AllowedDirs::Verdict::Missing) el.error("cannot open scene file '" + path + "'");
    else if (resolved.verdict == AllowedDirs::Verdict::Outside) el.error(outsideMessage("include", path, resolved.canonical));
    else readFile(path, resolved.canonical, el.loc(), inner, f.base_depth + depthInDocument(n));
  }

  void readDevice(OpenFile& f, pugi::xml_node n, const IncludeContext& ctx) {
    XmlElement el = element(f, n);
    DeviceSpec d;
    d.name = el.requiredText("name");
    d.loc = el.loc();
    el.finish();
    if (!ctx.device.empty()) el.error("devices cannot be nested");
    spec_.devices.push_back(d);
    IncludeContext inner = ctx;
    inner.device = d.name;
    readItems(f, n, inner, /*allow_device=*/false);
  }

  void readMaterial(OpenFile& f, pugi::xml_node n) {
    XmlElement el = element(f, n);
    MaterialSpec m;
    m.name = el.requiredText("name");
    m.density = el.number("density");
    m.loc = el.loc();
    el.finish();
    noChildren(f, n);
    spec_.materials.push_back(m);
  }

  void readContact(OpenFile& f, pugi::xml_node n) {
    XmlElement el = element(f, n);
    ContactPairSpec c;
    c.a = el.requiredText("a");
    c.b = el.requiredText("b");
    c.friction = el.requiredNumber("friction");
    c.restitution = el.number("restitution", 0.0);
    c.loc = el.loc();
    if ((c.a == "*") != (c.b == "*")) el.error("'*' (the default for all pairs) must be given for both a and b");
    el.finish();
    noChildren(f, n);
    spec_.contact_pairs.push_back(c);
  }

  void readGravity(OpenFile& f, pugi::xml_node n) {
    XmlElement el = element(f, n);
    if (auto g = el.vec3("value")) spec_.gravity = *g;
    else if (!el.has("value")) el.error("<gravity> needs attribute 'value'");
    spec_.gravity_loc = el.loc();
    el.finish();
    noChildren(f, n);
  }

  void noChildren(OpenFile& f, pugi::xml_node n) {
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) unknownElement(f, c, n.name());
  }

  void readBody(OpenFile& f, pugi::xml_node n, const IncludeContext& ctx, const std::string& nested_parent,
                bool top_level) {
    XmlElement el = element(f, n);
    BodySpec b;
    b.loc = el.loc();
    b.name = el.requiredText("name");
    if (auto kind = el.choice("kind", {"fixed", "kinematic", "rigid"}))
      b.kind = *kind == "fixed" ? BodyKind::Fixed : *kind == "kinematic" ? BodyKind::Kinematic : BodyKind::Rigid;
    else if (!el.has("kind")) el.error("<body> needs attribute 'kind' (fixed, kinematic or rigid)");
    place(el, ctx, nested_parent, top_level, b.parent, b.pose);
    b.material = el.text("material").value_or("");
    b.density = el.number("density");
    b.mass = el.number("mass");
    b.device = ctx.device;
    el.finish();

    std::vector<pugi::xml_node> children;
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      const std::string tag = c.name();
      if (tag == "joint") {
        if (b.joint) element(f, c).error("a body has at most one <joint> (to its parent)");
        else b.joint = readJoint(f, c);
        if (top_level && b.parent.empty() && ctx.parent.empty()) {
          // A joint to the world is fine: the device's root is then fixed in place.
        }
      } else if (tag == "inertial") {
        if (b.inertial) element(f, c).error("a body has at most one <inertial>");
        else b.inertial = readInertial(f, c);
      } else if (tag == "geom") {
        if (auto g = readGeom(f, c)) b.geometries.push_back(std::move(*g));
      } else if (tag == "body" || tag == "frame" || tag == "sensor") {
        children.push_back(c);  // after this body is recorded, so names resolve in order
      } else {
        unknownElement(f, c, "body");
      }
    }
    const std::string name = b.name;
    spec_.bodies.push_back(std::move(b));
    for (pugi::xml_node c : children) {
      const std::string tag = c.name();
      if (tag == "body") readBody(f, c, ctx, name, false);
      else if (tag == "frame") readFrame(f, c, ctx, name, false);
      else readSensor(f, c, ctx, name, false);
    }
  }

  JointSpec readJoint(OpenFile& f, pugi::xml_node n) {
    XmlElement el = element(f, n);
    JointSpec j;
    j.loc = el.loc();
    j.name = el.requiredText("name");
    if (auto t = el.choice("type", {"revolute", "prismatic"}))
      j.type = *t == "revolute" ? JointType::Revolute : JointType::Prismatic;
    else if (!el.has("type")) el.error("<joint> needs attribute 'type' (revolute or prismatic)");
    j.axis = el.vec3("axis", Vec3::UnitZ());
    j.limits.lower = el.requiredNumber("lower");
    j.limits.upper = el.requiredNumber("upper");
    j.limits.velocity = el.number("velocity", j.limits.velocity);
    j.limits.acceleration = el.number("acceleration", j.limits.acceleration);
    j.limits.effort = el.number("effort", j.limits.effort);
    j.damping = el.number("damping", 0.0);
    j.mimic = el.text("mimic").value_or("");
    if (j.mimic.empty() && (el.has("gain") || el.has("offset"))) el.error("'gain' and 'offset' only apply with 'mimic'");
    j.gain = el.number("gain", 1.0);
    j.offset = el.number("offset", 0.0);
    el.finish();
    noChildren(f, n);
    return j;
  }

  InertialSpec readInertial(OpenFile& f, pugi::xml_node n) {
    XmlElement el = element(f, n);
    InertialSpec in;
    in.loc = el.loc();
    in.mass = el.requiredNumber("mass");
    in.com = el.vec3("com", Vec3::Zero());
    if (auto v = el.numbers("inertia", -1)) {
      if (v->size() == 3) in.inertia = Vec3((*v)[0], (*v)[1], (*v)[2]).asDiagonal();
      else if (v->size() == 6) {
        const auto& I = *v;  // ixx iyy izz ixy ixz iyz
        in.inertia << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
      } else el.attrError("inertia", "expected 3 (ixx iyy izz) or 6 (ixx iyy izz ixy ixz iyz) numbers");
    } else if (!el.has("inertia")) {
      el.error("<inertial> needs attribute 'inertia'");
    }
    el.finish();
    noChildren(f, n);
    return in;
  }

  std::optional<GeometrySpec> readGeom(OpenFile& f, pugi::xml_node n) {
    XmlElement el = element(f, n);
    GeometrySpec g;
    g.loc = el.loc();
    g.name = el.text("name").value_or("");
    g.pose = el.pose();
    g.color = el.color("color");
    g.material = el.text("material").value_or("");
    auto type = el.choice("type", {"box", "sphere", "cylinder", "capsule", "mesh"});
    if (!type && !el.has("type")) el.error("<geom> needs attribute 'type' (box, sphere, cylinder, capsule, mesh)");
    bool ok = type.has_value();
    if (type == std::string("box")) {
      auto s = el.vec3("size");
      if (!s && !el.has("size")) el.error("box needs 'size' (three full edge lengths)");
      g.shape = BoxShape{s.value_or(Vec3::Ones())};
      ok = ok && s;
    } else if (type == std::string("sphere")) {
      g.shape = SphereShape{el.requiredNumber("radius")};
    } else if (type == std::string("cylinder")) {
      g.shape = CylinderShape{el.requiredNumber("radius"), el.requiredNumber("length")};
    } else if (type == std::string("capsule")) {
      g.shape = CapsuleShape{el.requiredNumber("radius"), el.requiredNumber("length")};
    } else if (type == std::string("mesh")) {
      const std::string file = el.requiredText("file");
      Vec3 scale = Vec3::Ones();
      if (auto s = el.numbers("scale", -1)) {
        if (s->size() == 1) scale = Vec3::Constant((*s)[0]);
        else if (s->size() == 3) scale = Vec3((*s)[0], (*s)[1], (*s)[2]);
        else el.attrError("scale", "expected 1 or 3 numbers");
        if (!(scale.cwiseAbs().minCoeff() > 0)) el.attrError("scale", "must be non-zero");
      }
      // fit: the largest extent [m] the mesh is scaled to (files in unknown units), instead of scale.
      const double fit = el.number("fit", 0.0);
      if (el.has("fit") && el.has("scale")) el.attrError("fit", "give scale or fit, not both");
      if (el.has("fit") && !(std::isfinite(fit) && fit > 0)) el.attrError("fit", "must be a size > 0 [m]");
      ok = ok && !file.empty();
      if (ok) {
        const std::string path = (f.dir / file).lexically_normal().string();
        auto mesh = loadMesh(path, scale, fit, el.loc());
        ok = mesh.has_value();
        if (ok) g.shape = *mesh;
      }
    }
    el.finish();
    noChildren(f, n);
    if (!ok) return std::nullopt;
    return g;
  }

  // `fit` > 0: scaled uniformly to that largest extent [m] instead of by `scale`.
  std::optional<MeshShape> loadMesh(const std::string& path, Vec3 scale, double fit, const SourceLoc& where) {
    const AllowedDirs::Resolved resolved = dirs_.resolve(path);
    if (resolved.verdict == AllowedDirs::Verdict::Outside) {
      diag_.error(where, outsideMessage("mesh", path, resolved.canonical));
      return std::nullopt;
    }
    // The file checked is the file read; a missing one goes on to importMesh, which says so.
    const std::string& source = resolved.verdict == AllowedDirs::Verdict::Inside ? resolved.canonical : path;
    std::ostringstream key;
    key << source << '|' << scale.x() << ' ' << scale.y() << ' ' << scale.z() << " fit " << fit;
    if (auto it = mesh_cache_.find(key.str()); it != mesh_cache_.end()) {
      MeshShape shape = it->second;
      shape.source = path;
      return shape;
    }
    try {
      ImportedMesh mesh = importRepairedMesh(source, where, options_.mesh);
      if (fit > 0) {
        const double extent = mesh.surface.bounds().sizes().maxCoeff();
        if (!(extent > 0)) throw InputError(where, "mesh '" + path + "': has no extent to fit");
        scale = Vec3::Constant(fit / extent);
      }
      mesh.scale(scale);
      MeshShape shape = makeMeshShape(std::move(mesh), path);
      mesh_cache_[key.str()] = shape;
      return shape;
    } catch (const InputError& e) {
      for (const auto& d : e.diagnostics()) diag_.error(d.where, d.message);
      return std::nullopt;
    }
  }

  void readFrame(OpenFile& f, pugi::xml_node n, const IncludeContext& ctx, const std::string& nested_parent,
                 bool top_level) {
    XmlElement el = element(f, n);
    FrameSpec fr;
    fr.loc = el.loc();
    fr.name = el.requiredText("name");
    place(el, ctx, nested_parent, top_level, fr.parent, fr.pose);
    el.finish();
    spec_.frames.push_back(fr);
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling()) {
      if (c.type() != pugi::node_element) continue;
      const std::string tag = c.name();
      if (tag == "frame") readFrame(f, c, ctx, fr.name, false);
      else if (tag == "sensor") readSensor(f, c, ctx, fr.name, false);
      else unknownElement(f, c, "frame");
    }
  }

  void readSensor(OpenFile& f, pugi::xml_node n, const IncludeContext& ctx, const std::string& nested_parent,
                  bool top_level) {
    XmlElement el = element(f, n);
    SensorSpec s;
    s.loc = el.loc();
    s.name = el.requiredText("name");
    place(el, ctx, nested_parent, top_level, s.parent, s.pose);
    auto kind = el.choice("kind", {"camera", "scanner3d", "line_scanner", "range1d", "switch", "tactile"});
    if (!kind && !el.has("kind"))
      el.error("<sensor> needs attribute 'kind' (camera, scanner3d, line_scanner, range1d, switch, tactile)");
    if (kind == std::string("camera")) {
      s.kind = SensorKind::Camera;
      s.params = readCamera(el);
    } else if (kind == std::string("scanner3d")) {
      s.kind = SensorKind::Scanner3D;
      Scanner3DParams p;
      p.width = el.integer("width", p.width);
      p.height = el.integer("height", p.height);
      p.fov_x = el.number("fov_x", p.fov_x);
      p.fov_y = el.number("fov_y", p.fov_y);
      p.min_range = el.number("min_range", p.min_range);
      p.max_range = el.number("max_range", p.max_range);
      p.rate = el.number("rate", p.rate);
      s.params = p;
    } else if (kind == std::string("line_scanner")) {
      s.kind = SensorKind::LineScanner;
      LineScannerParams p;
      p.rays = el.integer("rays", p.rays);
      p.fov = el.number("fov", p.fov);
      p.min_range = el.number("min_range", p.min_range);
      p.max_range = el.number("max_range", p.max_range);
      p.rate = el.number("rate", p.rate);
      s.params = p;
    } else if (kind == std::string("range1d")) {
      s.kind = SensorKind::Range1D;
      Range1DParams p;
      p.min_range = el.number("min_range", p.min_range);
      p.max_range = el.number("max_range", p.max_range);
      p.rate = el.number("rate", p.rate);
      s.params = p;
    } else if (kind == std::string("switch")) {
      s.kind = SensorKind::Switch;
      SwitchParams p;
      p.target = el.text("target").value_or("");
      p.threshold = el.number("threshold", p.threshold);
      p.rate = el.number("rate", p.rate);
      s.params = p;
    } else if (kind == std::string("tactile")) {
      s.kind = SensorKind::Tactile;
      s.params = readTactile(el);
    }
    el.finish();
    noChildren(f, n);
    if (kind) spec_.sensors.push_back(s);
  }

  // The tactile pad's attributes (docs/scene-format.md, the tactile row); ranges are checked when
  // the scene compiles.
  TactileParams readTactile(XmlElement& el) {
    TactileParams p;
    p.rows = el.integer("rows", p.rows);
    p.cols = el.integer("cols", p.cols);
    if (auto pitch = el.numbers("pitch", -1)) {
      if (pitch->size() == 1) p.pitch_x = p.pitch_y = (*pitch)[0];
      else if (pitch->size() == 2) p.pitch_x = (*pitch)[0], p.pitch_y = (*pitch)[1];
      else el.attrError("pitch", "expected 1 or 2 numbers");
    }
    p.max_pressure = el.number("max_pressure", p.max_pressure);
    p.tau = el.number("tau", p.tau);
    p.frame_rate = el.number("frame_rate", p.frame_rate);
    p.spread = el.number("spread", p.spread);
    p.depth = el.number("depth", p.depth);
    p.noise = el.number("noise", p.noise);
    p.offset = el.number("offset", p.offset);
    p.dead_fraction = el.number("dead_fraction", p.dead_fraction);
    p.bits = el.integer("bits", p.bits);
    p.threshold = el.number("threshold", p.threshold);
    p.curvature_radius = el.number("curvature_radius", p.curvature_radius);
    if (auto axis = el.choice("curvature_axis", {"x", "y"}))
      p.curvature_axis = *axis == "x" ? TactileParams::Axis::X : TactileParams::Axis::Y;
    return p;
  }

  CameraParams readCamera(XmlElement& el) {
    CameraParams c;
    c.width = el.integer("width", c.width);
    c.height = el.integer("height", c.height);
    if (el.has("fovy") && (el.has("fx") || el.has("fy")))
      el.error("give either 'fovy' or 'fx'/'fy', not both");
    if (auto fovy = el.number("fovy")) {
      if (!(*fovy > 0 && *fovy < kPi)) el.attrError("fovy", "must be in (0, pi) radians");
      c.fy = c.fx = 0.5 * c.height / std::tan(0.5 * *fovy);
    } else {
      c.fx = el.requiredNumber("fx");
      c.fy = el.number("fy", c.fx);
    }
    // Pixel centres sit at integer coordinates, so the image centre is ((w-1)/2, (h-1)/2).
    c.cx = el.number("cx", 0.5 * (c.width - 1));
    c.cy = el.number("cy", 0.5 * (c.height - 1));
    c.near = el.number("near", c.near);
    c.far = el.number("far", c.far);
    return c;
  }

 public:
  Diagnostics diag_;

 private:
  const SceneLoadOptions& options_;
  SceneSpec& spec_;
  AllowedDirs dirs_;
  int includes_ = 0;        // <include> elements followed so far
  size_t total_bytes_ = 0;  // XML bytes read so far
  bool stopped_ = false;    // a load-wide limit was crossed: follow no more includes
  std::vector<std::string> stack_;  // canonical paths being read, for cycle detection
  std::vector<std::unique_ptr<OpenFile>> files_;
  std::map<std::string, MeshShape> mesh_cache_;  // by canonical file and scale
};

}  // namespace

SceneSpec loadSceneSpecFile(const std::string& path, const SceneLoadOptions& options) {
  SceneSpec spec;
  addDefaultMaterials(spec);
  spec.source = path;
  SceneXmlReader reader(options, spec, fs::path(path).parent_path().string());
  reader.readTopFile(path);
  reader.diag_.throwIfAny();
  if (spec.name.empty()) spec.name = fs::path(path).stem().string();
  return spec;
}

SceneSpec loadSceneSpecString(const std::string& xml, const std::string& name, const std::string& base_dir,
                              const SceneLoadOptions& options) {
  SceneSpec spec;
  addDefaultMaterials(spec);
  spec.source = name;
  SceneXmlReader reader(options, spec, base_dir);
  reader.readText(xml, name, base_dir, {}, 0);
  reader.diag_.throwIfAny();
  if (spec.name.empty()) spec.name = name;
  return spec;
}

SceneLoadOptions sceneLoadOptionsAllowing(const std::string& asset_dir, const std::vector<std::string>& extra) {
  SceneLoadOptions options;
  options.allowed_dirs.push_back(asset_dir);
  options.allowed_dirs.insert(options.allowed_dirs.end(), extra.begin(), extra.end());
  return options;
}

SceneModelPtr loadScene(const std::string& path, const SceneLoadOptions& options) {
  return compileScene(loadSceneSpecFile(path, options));
}

SceneModelPtr loadSceneString(const std::string& xml, const std::string& name, const std::string& base_dir,
                              const SceneLoadOptions& options) {
  return compileScene(loadSceneSpecString(xml, name, base_dir, options));
}

}  // namespace graspsim

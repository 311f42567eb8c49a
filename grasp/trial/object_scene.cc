#include "grasp/trial/object_scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/durable_files.h"
#include "core/io/mesh_import.h"
#include "core/io/scene_xml.h"
#include "core/scene/compile.h"

namespace graspsim {

namespace fs = std::filesystem;

std::string ObjectSource::label() const {
  if (!mesh.empty()) return name.empty() ? fs::path(mesh).stem().string() : name;
  return name;
}

std::vector<std::string> databaseObjects(const std::string& asset_dir) {
  const std::string path = asset_dir + "/objects/objects.json";
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open the object database index");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(SourceLoc{path, 0}, std::string("malformed JSON: ") + e.what());
  }
  std::vector<std::string> names;
  for (const auto& o : j.at("objects")) names.push_back(o.at("name").get<std::string>());
  return names;
}

namespace {

void checkFriction(double mu, const char* option) {
  if (!std::isnan(mu) && !(std::isfinite(mu) && mu >= 0)) throw InputError(SourceLoc{option, 0}, "must be a finite number >= 0");
}

// Gives the object (the last body of `spec`) a material of its own whose contacts with the robot's
// materials (every non-fixed body but the object: hand and arm) use `grip_friction` (else
// `friction`), and with the rest (table, pedestal) `friction`. An override left NaN keeps the value
// of the object's original material, as does the restitution of every pair.
void overrideObjectFriction(SceneSpec& spec, const std::string& body_name, const ObjectSource& source) {
  checkFriction(source.friction, "--friction");
  checkFriction(source.grip_friction, "--grip-friction");
  if (std::isnan(source.friction) && std::isnan(source.grip_friction)) return;
  const SceneModelPtr base = compileScene(spec);  // the friction table before the override
  BodySpec& object = spec.bodies.back();
  const int base_material = base->bodies[base->body(body_name)].material;
  std::set<std::string> robot_materials;
  for (const BodySpec& b : spec.bodies) {
    if (&b == &object || b.kind == BodyKind::Fixed) continue;
    robot_materials.insert(b.material.empty() ? "default" : b.material);
    for (const auto& g : b.geometries)
      if (!g.material.empty()) robot_materials.insert(g.material);
  }
  MaterialSpec own{body_name + "_material", base->materials[base_material].density > 0
                                                  ? std::optional<double>(base->materials[base_material].density)
                                                  : std::nullopt,
                   object.loc};
  for (const Material& other : base->materials) {
    ContactProperties c = base->contact(base_material, base->findMaterial(other.name));
    const bool robot = robot_materials.count(other.name) > 0;
    const double mu = robot && !std::isnan(source.grip_friction) ? source.grip_friction : source.friction;
    if (!std::isnan(mu)) c.friction = mu;
    spec.contact_pairs.push_back({own.name, other.name, c.friction, c.restitution, object.loc});
  }
  // With itself (two objects of this kind never meet in a trial, but the table must be complete).
  const ContactProperties self = base->contact(base_material, base_material);
  spec.contact_pairs.push_back({own.name, own.name, std::isnan(source.friction) ? self.friction : source.friction,
                                self.restitution, object.loc});
  spec.materials.push_back(own);
  object.material = own.name;
  for (auto& g : object.geometries) g.material.clear();
}

SceneLoadOptions objectSceneOptions(const std::string& asset_dir, const ObjectSource& source) {
  SceneLoadOptions options;
  options.allowed_dirs.push_back(asset_dir);
  options.allowed_dirs.insert(options.allowed_dirs.end(), source.allowed_dirs.begin(), source.allowed_dirs.end());
  return options;
}

}  // namespace

ObjectScene buildObjectScene(const std::string& asset_dir, const ObjectSource& source) {
  Vec3 mesh_shift_out = Vec3::Zero();
  const SceneLoadOptions options = objectSceneOptions(asset_dir, source);
  SceneSpec spec = loadSceneSpecFile(asset_dir + "/scenes/robot_cell.xml", options);
  std::string body_name;
  if (source.mesh.empty()) {
    const auto names = databaseObjects(asset_dir);
    if (std::find(names.begin(), names.end(), source.name) == names.end()) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError(SourceLoc{"--object", 0}, "no database object '" + source.name + "' (objects: " + list + ")");
    }
    const SceneSpec object = loadSceneSpecFile(asset_dir + "/objects/" + source.name + ".xml", options);
    for (const auto& b : object.bodies) spec.bodies.push_back(b);
    body_name = source.name;
  } else {
    if (!(std::isfinite(source.scale) && source.scale > 0 && source.scale < 1000))
      throw InputError(SourceLoc{"--scale", 0}, "must be a number in (0, 1000)");
    if (!(std::isfinite(source.density) && source.density > 0)) throw InputError(SourceLoc{"--density", 0}, "must be > 0");
    TriMesh mesh = importMesh(source.mesh, SourceLoc{"--mesh", 0});
    mesh.scale(Vec3::Constant(source.scale));
    // Stand it on the table centre: lowest point at z = 0, bounding box centred on the z axis.
    const Eigen::AlignedBox3d box = mesh.bounds();
    const Vec3 shift(-box.center().x(), -box.center().y(), -box.min().z());
    mesh.transform(makePose(shift));
    BodySpec b;
    b.name = body_name = "object";
    b.kind = BodyKind::Rigid;
    b.material = source.material;
    b.density = source.density;
    b.loc = SourceLoc{source.mesh, 0};
    mesh_shift_out = shift;
    GeometrySpec g;
    g.name = "shell";
    g.shape = MeshShape{std::make_shared<const TriMesh>(std::move(mesh)), source.mesh};
    g.color = Rgba{0.95f, 0.35f, 0.05f, 1.0f};  // bright for the camera
    g.loc = b.loc;
    b.geometries.push_back(std::move(g));
    spec.bodies.push_back(std::move(b));
  }
  overrideObjectFriction(spec, body_name, source);
  spec.name = "trial_" + source.label();
  ObjectScene scene;
  scene.source = source;
  scene.mesh_shift = mesh_shift_out;
  scene.model = compileScene(spec);
  scene.object_body = scene.model->body(body_name);
  return scene;
}

}  // namespace graspsim

namespace graspsim {

namespace {

// The mesh file copied beside the scene file at `scene_path`; returns the copy's file name.
std::string copyMeshBeside(const std::string& mesh, const std::string& scene_path) {
  const fs::path copy = fs::path(scene_path).parent_path() / ("object_mesh" + fs::path(mesh).extension().string());
  std::error_code ec;
  if (!fs::equivalent(mesh, copy, ec)) fs::copy_file(mesh, copy, fs::copy_options::overwrite_existing);
  return copy.filename().string();
}

}  // namespace

void writeObjectSceneFile(const ObjectScene& scene, const std::string& asset_dir, const std::string& path) {
  const std::string cell = fs::absolute(asset_dir + "/scenes/robot_cell.xml").string();
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- Written by graspsim: the scene of this trial. -->\n<graspsim name=\""
      << scene.model->name << "\">\n  <include file=\"" << cell << "\"/>\n";
  const ObjectSource& s = scene.source;
  if (s.mesh.empty()) {
    out << "  <include file=\"" << fs::absolute(asset_dir + "/objects/" + s.name + ".xml").string() << "\"/>\n";
  } else {
    const Vec3& t = scene.mesh_shift;
    out.precision(17);
    out << "  <body name=\"object\" kind=\"rigid\" material=\"" << s.material << "\" density=\"" << s.density
        << "\">\n    <geom name=\"shell\" type=\"mesh\" file=\"" << copyMeshBeside(s.mesh, path) << "\" scale=\""
        << s.scale << "\" pos=\"" << t.x() << " " << t.y() << " " << t.z() << "\" color=\"0.95 0.35 0.05\"/>\n  </body>\n";
  }
  if (!std::isnan(s.friction) || !std::isnan(s.grip_friction))
    out << "  <!-- Not in this file: the trial's friction overrides (--friction / --grip-friction), which\n"
           "       gave the object a material of its own; result.json records them (friction, grip_friction). -->\n";
  out << "</graspsim>\n";
  writeFileAtomically(path, out.str());
}

}  // namespace graspsim

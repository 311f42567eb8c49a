#include "grasp/trial/object_scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/durable_files.h"
#include "core/io/mesh_import.h"
#include "core/io/scene_xml.h"
#include "core/scene/compile.h"
#include "grasp/support/support_modes_file.h"
#include "grasp/trial/foreign_catalog.h"

namespace graspsim {

namespace fs = std::filesystem;

std::string ObjectSource::label() const {
  if (!mesh.empty()) return name.empty() ? fs::path(mesh).stem().string() : name;
  return name;
}

namespace {
struct DatabaseEntry {
  std::string name, set;
};

std::vector<DatabaseEntry> databaseEntries(const std::string& asset_dir) {
  const std::string path = asset_dir + "/objects/objects.json";
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open the object database index");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(SourceLoc{path, 0}, std::string("malformed JSON: ") + e.what());
  }
  std::vector<DatabaseEntry> entries;
  for (const auto& o : j.at("objects")) entries.push_back({o.at("name").get<std::string>(), o.value("set", "paper")});
  return entries;
}
}  // namespace

std::vector<std::string> databaseObjects(const std::string& asset_dir) {
  std::vector<std::string> names;
  for (const DatabaseEntry& e : databaseEntries(asset_dir)) names.push_back(e.name);
  return names;
}

std::vector<std::string> databaseObjects(const std::string& asset_dir, const std::string& set) {
  std::vector<std::string> names;
  for (const DatabaseEntry& e : databaseEntries(asset_dir))
    if (e.set == set) names.push_back(e.name);
  return names;
}

std::string databaseObjectSet(const std::string& asset_dir, const std::string& name) {
  for (const DatabaseEntry& e : databaseEntries(asset_dir))
    if (e.name == name) return e.set;
  throw InputError(SourceLoc{"--object", 0}, "no database object '" + name + "'");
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

// The uniform scale of a --mesh object: `scale`, or the one that makes its largest extent `fit`.
double meshScale(const ObjectSource& source, const TriMesh& raw) {
  if (!(std::isfinite(source.density) && source.density > 0)) throw InputError(SourceLoc{"--density", 0}, "must be > 0");
  if (source.fit == 0) {
    if (!(std::isfinite(source.scale) && source.scale > 0 && source.scale < 1000))
      throw InputError(SourceLoc{"--scale", 0}, "must be a number in (0, 1000)");
    return source.scale;
  }
  if (!(std::isfinite(source.fit) && source.fit > 0 && source.fit <= 10))
    throw InputError(SourceLoc{"--fit", 0}, "must be a size in (0, 10] m");
  const double extent = raw.bounds().sizes().maxCoeff();
  if (!(extent > 0)) throw InputError(SourceLoc{source.mesh, 0}, "mesh has no extent to fit");
  return source.fit / extent;
}

SceneLoadOptions objectSceneOptions(const std::string& asset_dir, const ObjectSource& source) {
  SceneLoadOptions options;
  options.allowed_dirs.push_back(asset_dir);
  options.allowed_dirs.insert(options.allowed_dirs.end(), source.allowed_dirs.begin(), source.allowed_dirs.end());
  return options;
}

ForeignCatalog foreignCatalog(const std::string& asset_dir) {
  const std::string path = foreignCatalogPath(asset_dir);
  return fs::exists(path) ? loadForeignCatalog(path) : ForeignCatalog{path, {}};
}

// A foreign object as the equivalent --mesh source: its catalogue entry's file, material, density
// and fit size (the name and the friction overrides stay). Nothing when `source` is not a foreign
// object.
std::optional<ObjectSource> foreignMeshSource(const std::string& asset_dir, const ObjectSource& source) {
  if (!source.mesh.empty()) return std::nullopt;
  const auto database = databaseObjects(asset_dir);
  if (std::find(database.begin(), database.end(), source.name) != database.end()) return std::nullopt;
  const ForeignCatalog catalog = foreignCatalog(asset_dir);
  const ForeignObject* object = catalog.find(source.name);
  if (!object) return std::nullopt;
  ObjectSource resolved = source;
  resolved.mesh = catalog.meshPath(*object);
  resolved.material = object->material;
  resolved.density = object->density;
  resolved.fit = object->fit_size;
  return resolved;
}

}  // namespace

std::vector<std::string> objectNames(const std::string& asset_dir) {
  std::vector<std::string> names = databaseObjects(asset_dir);
  const ForeignCatalog catalog = foreignCatalog(asset_dir);
  for (const ForeignObject& o : catalog.objects) {
    if (std::find(names.begin(), names.end(), o.name) != names.end())
      throw InputError(SourceLoc{catalog.path, 0}, "foreign object '" + o.name + "' has the name of a database object");
    names.push_back(o.name);
  }
  return names;
}

namespace {

// A database object's bodies appended to the robot cell's; returns the object body's name.
std::string addDatabaseObject(const std::string& asset_dir, const ObjectSource& source, const SceneLoadOptions& options,
                              SceneSpec& spec) {
  const auto names = databaseObjects(asset_dir);
  if (std::find(names.begin(), names.end(), source.name) == names.end()) {
    std::string list;
    for (const auto& n : objectNames(asset_dir)) list += (list.empty() ? "" : ", ") + n;
    throw InputError(SourceLoc{"--object", 0}, "no database or foreign object '" + source.name + "' (objects: " + list + ")");
  }
  const SceneSpec object = loadSceneSpecFile(asset_dir + "/objects/" + source.name + ".xml", options);
  for (const auto& b : object.bodies) spec.bodies.push_back(b);
  return source.name;
}

// A mesh object (a user's --mesh, or a foreign one) imported, repaired, scaled and stood on the
// table centre as the rigid body "object"; the scale, shift and repair go into `scene`.
std::string addMeshObject(const ObjectSource& source, SceneSpec& spec, ObjectScene& scene) {
  ImportedMesh mesh = importRepairedMesh(source.mesh, SourceLoc{"--mesh", 0});
  scene.mesh_scale = meshScale(source, mesh.surface);
  mesh.scale(Vec3::Constant(scene.mesh_scale));
  // Stand it on the table centre: lowest point at z = 0, bounding box centred on the z axis.
  const Eigen::AlignedBox3d box = mesh.surface.bounds();
  scene.mesh_shift = Vec3(-box.center().x(), -box.center().y(), -box.min().z());
  mesh.transform(makePose(scene.mesh_shift));
  scene.mesh_repair = mesh.repair;
  BodySpec b;
  b.name = "object";
  b.kind = BodyKind::Rigid;
  b.material = source.material;
  b.density = source.density;
  b.loc = SourceLoc{source.mesh, 0};
  GeometrySpec g;
  g.name = "shell";
  g.shape = makeMeshShape(std::move(mesh), source.mesh);
  g.color = Rgba{0.95f, 0.35f, 0.05f, 1.0f};  // bright for the camera
  g.loc = b.loc;
  b.geometries.push_back(std::move(g));
  spec.bodies.push_back(std::move(b));
  return "object";
}

}  // namespace

ObjectScene buildObjectScene(const std::string& asset_dir, const ObjectSource& source) {
  if (const auto foreign = foreignMeshSource(asset_dir, source)) {
    ObjectScene scene = buildObjectScene(asset_dir, *foreign);
    scene.support_file = foreignSupportModesPath(asset_dir, source.name);
    return scene;
  }
  ObjectScene scene;
  scene.source = source;
  const SceneLoadOptions options = objectSceneOptions(asset_dir, source);
  SceneSpec spec = loadSceneSpecFile(asset_dir + "/scenes/robot_cell.xml", options);
  const std::string body_name =
      source.mesh.empty() ? addDatabaseObject(asset_dir, source, options, spec) : addMeshObject(source, spec, scene);
  overrideObjectFriction(spec, body_name, source);
  spec.name = "trial_" + source.label();
  scene.model = compileScene(spec);
  scene.object_body = scene.model->body(body_name);
  if (source.mesh.empty()) scene.support_file = supportModesPath(asset_dir, source.name);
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
        << scene.mesh_scale << "\" pos=\"" << t.x() << " " << t.y() << " " << t.z() << "\" color=\"0.95 0.35 0.05\"/>\n  </body>\n";
  }
  if (!std::isnan(s.friction) || !std::isnan(s.grip_friction))
    out << "  <!-- Not in this file: the trial's friction overrides (--friction / --grip-friction), which\n"
           "       gave the object a material of its own; result.json records them (friction, grip_friction). -->\n";
  out << "</graspsim>\n";
  writeFileAtomically(path, out.str());
}

}  // namespace graspsim

#include "grasp/trial/foreign_catalog.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/io/config_file.h"
#include "core/io/mesh_import.h"
#include "core/io/strict_json.h"
#include "core/scene/spec.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

// What the SDH can span, with margin: smaller objects slip between the fingertips, larger ones do
// not fit between the open fingers (docs/method.md "The hand").
constexpr double kMinFitSize = 0.03;  // [m]
constexpr double kMaxFitSize = 0.25;  // [m]

bool isObjectName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

// A required string that must say something.
std::string text(FieldReader& r, const std::string& key) {
  std::string s = r.string(key);
  if (s.find_first_not_of(" \t") == std::string::npos) r.error(key, "must not be empty");
  return s;
}

std::vector<std::string> builtinMaterials() {
  SceneSpec spec;
  addDefaultMaterials(spec);
  std::vector<std::string> names;
  for (const MaterialSpec& m : spec.materials) names.push_back(m.name);
  return names;
}

// The mesh file: a plain relative name inside the catalogue's directory, in a format we import.
std::string meshFile(FieldReader& r) {
  const std::string file = text(r, "file");
  const fs::path p(file);
  if (p.is_absolute() || p.has_parent_path() || file == "." || file == "..")
    r.error("file", "must be a file name in the catalogue's directory, not a path");
  else if (!isAllowedMeshExtension(file))
    r.error("file", "unsupported mesh format (allowed: " + allowedMeshExtensions() + ")");
  return file;
}

ForeignSource readSource(FieldReader& parent) {
  if (!parent.has("source")) parent.error("source", "required: {package, version, path}");
  FieldReader r = parent.object("source");
  ForeignSource s{text(r, "package"), text(r, "version"), text(r, "path")};
  r.finish();
  return s;
}

ForeignObject readObject(FieldReader& r, const std::vector<std::string>& materials) {
  ForeignObject o;
  o.name = r.string("name");
  if (!isObjectName(o.name)) r.error("name", "must be lower-case letters, digits and '_'");
  o.description = text(r, "description");
  o.file = meshFile(r);
  o.format = r.string("format");
  if (fs::path(o.file).extension().string() != "." + o.format)
    r.error("format", "'" + o.format + "' is not the file's extension (in lower case, without the dot)");
  o.fit_size = r.number("fit_size", NumberRange{kMinFitSize, kMaxFitSize});
  o.material = r.choice("material", materials, "");
  if (!r.has("material")) r.error("material", "required");
  o.density = r.number("density", NumberRange::above(0));
  o.source = readSource(r);
  o.licence = text(r, "licence");
  o.copyright = text(r, "copyright");
  o.note = r.string("note", "");
  if (!r.has("closed")) r.error("closed", "required (true or false)");
  o.closed = r.boolean("closed", false);
  o.triangles = r.integer<int>("triangles", 0, IntRange{1, 4'000'000});
  if (!r.has("triangles")) r.error("triangles", "required");
  r.finish();
  return o;
}

}  // namespace

const ForeignObject* ForeignCatalog::find(const std::string& name) const {
  for (const ForeignObject& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

std::string ForeignCatalog::meshPath(const ForeignObject& object) const {
  return (fs::path(path).parent_path() / object.file).string();
}

std::string foreignCatalogPath(const std::string& asset_dir) { return asset_dir + "/objects/foreign/foreign.json"; }

ForeignCatalog loadForeignCatalog(const std::string& path) {
  const nlohmann::json j = readConfigFile(path, "foreign-object catalogue");
  FieldReader top(j, FieldPath(path));
  top.string("units");  // documents the file; read so finish() accepts it
  const std::vector<std::string> materials = builtinMaterials();
  ForeignCatalog catalog{path, {}};
  std::set<std::string> names;
  for (FieldReader& r : top.objects("objects")) {
    catalog.objects.push_back(readObject(r, materials));
    if (!names.insert(catalog.objects.back().name).second) r.error("name", "'" + catalog.objects.back().name + "' is listed twice");
  }
  top.finish();
  return catalog;
}

}  // namespace graspsim

// The foreign-object catalogue (assets/objects/foreign/foreign.json): meshes the project did not
// make, as found in other packages (open, multi-part, in unknown units), each with where it came
// from, its licence, and what graspsim needs to run trials on it: the real-world size it is scaled
// to and its material. Trials name them like database objects (`--object duck`). This file is the
// one definition of the catalogue's format (docs/campaign-format.md "Objects").
#pragma once

#include <string>
#include <vector>

namespace graspsim {

// Where the mesh file was taken from, so anyone can fetch the same bytes again.
struct ForeignSource {
  std::string package;  // Debian binary package, e.g. "libcgal-demo"
  std::string version;  // its Debian version, e.g. "5.5.1-2"
  std::string path;     // the file inside the package (an archive member after ':')
};

struct ForeignObject {
  std::string name;         // what trials and campaigns call it; unique among all objects
  std::string description;  // one line for people browsing the catalogue
  std::string file;         // the mesh, relative to the catalogue's directory, unmodified
  std::string format;       // the file's format: its extension without the dot ("off", "dae", ...)
  double fit_size = 0;      // [m] largest extent of the object once scaled (the file has no units)
  std::string material;     // contact material (docs/scene-format.md "Materials")
  double density = 0;       // [kg/m^3] mass = density x enclosed volume
  ForeignSource source;
  std::string licence;      // SPDX identifier where one exists, as the source states it
  std::string copyright;    // the copyright line the source gives for the file
  std::string note;         // anything else about its provenance or state ("" when nothing)
  bool closed = false;      // no boundary or non-manifold edges as read (before the import's repair)
  int triangles = 0;        // triangles as read (polygons triangulated, before the repair)
};

struct ForeignCatalog {
  std::string path;  // the catalogue file (errors name it)
  std::vector<ForeignObject> objects;

  const ForeignObject* find(const std::string& name) const;  // nullptr when absent
  std::string meshPath(const ForeignObject& object) const;   // the mesh file beside the catalogue
};

// assets/objects/foreign/foreign.json under `asset_dir`.
std::string foreignCatalogPath(const std::string& asset_dir);

// Reads and checks a catalogue: every field typed and present (unknown ones are errors), names
// unique, sizes within what a hand can hold, mesh files inside the catalogue's directory. Throws
// InputError naming the file and field ("foreign.json: objects[3].licence: ...").
ForeignCatalog loadForeignCatalog(const std::string& path);

}  // namespace graspsim

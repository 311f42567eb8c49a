// The object database as files: one OBJ per mesh, one scene-XML body per object, and a
// machine-readable catalogue (objects.json). Text is built in memory first so the test can
// compare bytes and the writer stays a thin loop.
#pragma once

#include <string>
#include <vector>

#include "assets/generator/objects.h"

namespace graspsim::objectgen {

struct GeneratedFile {
  std::string name;     // file name inside the output directory
  std::string content;  // exact bytes
};

// Wavefront OBJ: a header comment, "v x y z" with fixed 6 decimals, "f a b c" 1-based.
std::string objText(const ObjectRecipe& object, const ObjectMesh& part);

// <graspsim><body ...><geom .../>...</body></graspsim> for one object.
std::string bodyXml(const ObjectRecipe& object);

// objects.json: name, description, files, material, density, volume, mass, size, colour.
std::string catalogJson(const std::vector<ObjectRecipe>& objects);

// Every file of the database, in a fixed order (per object: meshes, then XML; objects.json last).
std::vector<GeneratedFile> renderObjectDatabase(const std::vector<ObjectRecipe>& objects);

// Renders makeObjectDatabase() into out_dir (created if missing) and returns the file names
// written. Throws std::runtime_error naming the path when a file cannot be written.
std::vector<std::string> writeObjectDatabase(const std::string& out_dir);

}  // namespace graspsim::objectgen

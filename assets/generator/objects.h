// The bundled object database: everyday objects for the Schunk SDH hand, as data, in two sets:
// "paper" (ten objects capped at 10 cm, the reproduction database) and "full_size" (everyday
// sizes up to 25 cm, for the depth-height planner mode).
// Writing them to disk is object_files.h's job; this file only says what the objects are.
#pragma once

#include <string>
#include <vector>

#include "core/common/math.h"
#include "core/mesh/tri_mesh.h"

namespace graspsim::objectgen {

// One closed mesh of an object, becoming one <geom type="mesh"> of its body.
struct ObjectMesh {
  std::string geom;  // geom name in the scene XML ("shell", or "body"/"handle" for multi-part objects)
  std::string file;  // OBJ file name, relative to the object's XML
  TriMesh mesh;      // [m] in the object frame: z up, base at z = 0, the object's centroid on z
};

struct ObjectRecipe {
  std::string name;         // body name and file stem, e.g. "soda_can"
  std::string description;  // one line, for people browsing objects.json
  std::string material;     // one of the scene format's built-in materials (sets friction)
  double density = 0;       // [kg/m^3] effective: the object is simulated as a solid
  Vec3 color = Vec3::Zero();  // RGB in [0, 1]; saturated so the camera can segment it from the table
  std::vector<ObjectMesh> meshes;
  std::string set = "paper";  // "paper" or "full_size": the database the blind planner's heights come from
};

// All objects (the paper set, then the full-size set), in a fixed order. Deterministic: same build, same bytes.
std::vector<ObjectRecipe> makeObjectDatabase();

// Derived quantities, computed the way the simulator will: each mesh as a solid of the body's
// density (so a mug's handle, embedded a few millimetres into the wall, counts that overlap twice).
struct ObjectSummary {
  double volume = 0;                // [m^3] sum over the meshes
  double mass = 0;                  // [kg] density * volume
  Vec3 centroid = Vec3::Zero();     // [m] volume-weighted
  Eigen::AlignedBox3d bounds;       // [m] of all meshes together
};
ObjectSummary summarize(const ObjectRecipe& object);

}  // namespace graspsim::objectgen

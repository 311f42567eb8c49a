// The one MJCF writer (MuJoCo's XML model format): a SceneModel laid out by planMujocoLayout()
// as MJCF text and the mesh files it refers to, in memory. The mujoco engine hands them to
// mj_loadXML through MuJoCo's virtual file system; `graspsim export --mjcf` and the benchmark's
// raw-MuJoCo baseline write them to disk (writeMjcfFiles). No MuJoCo types here, so core and
// the CLI use it without MuJoCo.
#pragma once

#include <string>
#include <vector>

#include "core/io/export_files.h"
#include "core/physics/mjcf_layout.h"

namespace graspsim {

// Mass and isotropic inertia of a kinematic body's MuJoCo body: large enough that contact and
// joint forces of the step change its velocity by nothing measurable (README.md), small enough
// to keep MuJoCo's mass matrix well conditioned.
constexpr double kKinematicMass = 1e6;     // [kg]
constexpr double kKinematicInertia = 1e4;  // [kg m^2]

// MuJoCo names of our objects: bodies "b<body>", geometries "g<body>_<geom>", their meshes
// "m<body>_<geom>" (file "m<body>_<geom>.stl"), joints "j<joint>", free joints "f<body>". A
// concave mesh geometry's convex pieces (mjcf_layout.h) are "g<body>_<geom>_<piece>" with the
// inline meshes "m<body>_<geom>_<piece>" (their points; MuJoCo hulls them); a rigid body's box
// also has its hull twin "g<body>_<geom>_hull" (mesh "m<body>_<geom>_hull"; piece kBoxHull).
std::string mjBodyName(int body);
std::string mjGeomName(int body, int geom, int piece = -1);
std::string mjJointName(int joint);

using MjcfFile = ExportFile;  // a mesh: its name in the virtual file system (or beside the file)

struct Mjcf {
  std::string xml;             // the model
  std::vector<MjcfFile> meshes;  // binary STL files of the mesh geometries
  size_t convex_pieces = 0;    // inline meshes in `xml`: the pieces of the concave mesh geometries
};

// Who loads the MJCF. The engine drives kinematic bodies itself: they are free bodies of
// kKinematicMass whose velocity it sets every step. A file for plain MuJoCo has nobody to do that,
// so there kinematic bodies are mocap bodies (held at their pose unless the user moves
// mocap_pos/mocap_quat), which MuJoCo treats as infinitely heavy. Everything else is identical.
enum class MjcfTarget { Engine, File };

// Throws InputError naming the body and geometry for a shape MuJoCo cannot take (a size that is
// not finite and > 0, an empty or broken mesh, a non-finite placement).
Mjcf writeMjcf(const SceneModel& model, const PhysicsConfig& config, const MjLayout& layout,
               MjcfTarget target = MjcfTarget::Engine);

// The scene for plain MuJoCo (MjcfTarget::File), laid out as the engine lays it out.
Mjcf exportMjcf(const SceneModel& model, const PhysicsConfig& config);

// Writes the model to `xml_path` and its meshes beside it (the model names them by relative
// paths, which MuJoCo resolves against the model file's directory). Throws InputError naming the
// file that cannot be written.
void writeMjcfFiles(const Mjcf& mjcf, const std::string& xml_path);

// Rewrites MuJoCo's names in `text` (an error message) as the objects they stand for.
std::string explainMjNames(const SceneModel& model, const std::string& text);

}  // namespace graspsim

// The MJCF text (MuJoCo's XML model format) of a SceneModel laid out by planMujocoLayout(), and
// the mesh files it refers to, all in memory: the engine hands them to mj_loadXML through
// MuJoCo's virtual file system, so nothing is written to disk. No MuJoCo types here.
#pragma once

#include <string>
#include <vector>

#include "core/physics/mujoco/mujoco_layout.h"

namespace graspsim {

// Mass and isotropic inertia of a kinematic body's MuJoCo body: large enough that contact and
// joint forces of the step change its velocity by nothing measurable (README.md), small enough
// to keep MuJoCo's mass matrix well conditioned.
constexpr double kKinematicMass = 1e6;     // [kg]
constexpr double kKinematicInertia = 1e4;  // [kg m^2]

// MuJoCo names of our objects: bodies "b<body>", geometries "g<body>_<geom>", their meshes
// "m<body>_<geom>" (file "m<body>_<geom>.stl"), joints "j<joint>", free joints "f<body>".
std::string mjBodyName(int body);
std::string mjGeomName(int body, int geom);
std::string mjJointName(int joint);

struct MjcfFile {
  std::string name;   // file name in the virtual file system
  std::string bytes;  // its contents
};

struct Mjcf {
  std::string xml;             // the model
  std::vector<MjcfFile> meshes;  // binary STL files of the mesh geometries
};

// Throws InputError naming the body and geometry for a shape MuJoCo cannot take (a size that is
// not finite and > 0, an empty or broken mesh, a non-finite placement).
Mjcf writeMjcf(const SceneModel& model, const PhysicsConfig& config, const MjLayout& layout);

// Rewrites MuJoCo's names in `text` (an error message) as the objects they stand for.
std::string explainMjNames(const SceneModel& model, const std::string& text);

}  // namespace graspsim

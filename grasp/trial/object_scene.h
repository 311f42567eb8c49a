// The scene of one trial: the bundled robot cell plus one object, either from the database
// (assets/objects/NAME.xml), from the foreign-object catalogue (assets/objects/foreign/, a mesh
// scaled to its fit size) or any mesh file the user gives (--mesh FILE --scale S).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/scene/model.h"

namespace graspsim {

struct ObjectSource {
  std::string name;   // database or foreign object name; or, with `mesh`, the body name to use
  std::string mesh;   // a mesh file (any format the loader accepts); empty: database object
  double scale = 1.0;
  double fit = 0;                  // [m] > 0: scale the mesh so its largest extent is this (instead of `scale`)
  double density = 400;            // [kg/m^3] for --mesh objects (the database gives its own)
  std::string material = "plastic";
  // Coulomb friction overrides (e.g. 0 to check that a grasp then fails); the object gets a
  // material of its own for them. NaN: the material table. `grip_friction` applies between the
  // object and the robot (hand and arm), `friction` between the object and everything (but the
  // robot when `grip_friction` is given).
  double friction = std::numeric_limits<double>::quiet_NaN();
  double grip_friction = std::numeric_limits<double>::quiet_NaN();
  // Directories the scene files (robot cell, object) may also read from, beyond the asset
  // directory (--allow-path; SceneLoadOptions::allowed_dirs).
  std::vector<std::string> allowed_dirs;
  std::string label() const;       // what to call it in messages and file names
};

struct ObjectScene {
  SceneModelPtr model;
  int object_body = -1;
  ObjectSource source;
  Vec3 mesh_shift = Vec3::Zero();  // --mesh objects: translation applied to stand them on the table centre
  double mesh_scale = 1.0;         // --mesh objects: the scale applied (`scale`, or what `fit` asked for)
  MeshRepairReport mesh_repair;    // --mesh objects: what the import's repair did
  // Where the object's support modes are stored (docs/support-poses.md): beside a database
  // object's scene, or beside a foreign object's mesh. Empty for a user's --mesh object, whose
  // modes are computed for each use.
  std::string support_file;
};

// A scene XML equivalent to the object scene (includes the robot cell and the object), so tools
// that only read scene files (the report, the viewer) can rebuild it. A --mesh object's file is
// copied beside it (object_mesh.EXT): the scene then reads only from its own directory and the
// assets, which every scene load may.
void writeObjectSceneFile(const ObjectScene& scene, const std::string& asset_dir, const std::string& path);

// Robot cell (assets/scenes/robot_cell.xml) + the object as a floating rigid body at the origin.
// A foreign object is built as a mesh object; the scene's `source` then says which file, scale,
// material and density it resolved to. Throws InputError naming the object or file.
ObjectScene buildObjectScene(const std::string& asset_dir, const ObjectSource& source);

// The names of the database objects (assets/objects/objects.json order).
std::vector<std::string> databaseObjects(const std::string& asset_dir);
// Those of one set ("paper": the ten 10 cm objects of the reproduction; "full_size": everyday sizes).
std::vector<std::string> databaseObjects(const std::string& asset_dir, const std::string& set);
// The set a database object belongs to (InputError for an unknown name).
std::string databaseObjectSet(const std::string& asset_dir, const std::string& name);

// Every object name trials accept: the database's, then the foreign catalogue's (its order).
// Throws InputError when a foreign name repeats a database one.
std::vector<std::string> objectNames(const std::string& asset_dir);

}  // namespace graspsim

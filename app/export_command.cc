// graspsim export SCENE (--mjcf OUT.xml | --urdf OUT.urdf): the scene in another program's format,
// written by the library's one writer of that format (core/physics/mjcf_writer.h,
// core/io/urdf_export.h), meshes beside the file.
#include <cmath>
#include <iostream>

#include "app/commands.h"
#include "core/common/error.h"
#include "core/io/urdf_export.h"
#include "core/physics/mjcf_writer.h"

namespace graspsim::cli {

namespace {

struct ExportOptions {
  std::string scene;
  std::string mjcf;  // OUT.xml, or "" for none
  std::string urdf;  // OUT.urdf, or "" for none
  double dt = PhysicsConfig{}.dt;  // [s] MuJoCo's timestep in the MJCF
  std::vector<std::string> allowed_dirs;
};

int runExport(const ExportOptions& o) {
  if (o.mjcf.empty() && o.urdf.empty()) throw InputError(SourceLoc{"export", 0}, "give --mjcf OUT.xml or --urdf OUT.urdf");
  if (!(std::isfinite(o.dt) && o.dt > 0)) throw InputError(SourceLoc{"--dt", 0}, "needs a finite time step > 0 [s]");
  const SceneModelPtr model = loadScene(o.scene, sceneLoadOptions(o.allowed_dirs));
  PhysicsConfig config;
  config.dt = o.dt;
  if (!o.mjcf.empty()) {
    const Mjcf mjcf = exportMjcf(*model, config);
    writeMjcfFiles(mjcf, o.mjcf);
    std::cout << "wrote " << o.mjcf << " (MJCF, " << model->bodies.size() << " bodies, " << mjcf.meshes.size()
              << " mesh files beside it, " << mjcf.convex_pieces << " convex pieces of concave meshes inline)\n";
  }
  if (!o.urdf.empty()) {
    const UrdfExport urdf = exportUrdf(*model);
    writeExportFiles(o.urdf, urdf.xml, urdf.meshes);
    std::cout << "wrote " << o.urdf << " (URDF, " << model->bodies.size() << " bodies, " << urdf.meshes.size()
              << " mesh files beside it)\n";
  }
  return 0;
}

}  // namespace

Runner addExportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Write a scene in another program's format: --mjcf OUT.xml (MuJoCo), "
                                           "--urdf OUT.urdf (docs/export-import.md).");
  auto o = std::make_shared<ExportOptions>();
  cmd->add_option("SCENE", o->scene, "Scene XML file (see docs/scene-format.md)")->required();
  cmd->add_option("--mjcf", o->mjcf, "MJCF file to write (MuJoCo); binary STL meshes are written beside it");
  cmd->add_option("--urdf", o->urdf, "URDF file to write (a scene of one robot tree); meshes beside it");
  cmd->add_option("--dt", o->dt, "MuJoCo's time step in the file [s]")->capture_default_str();
  addAllowPathOption(cmd, o->allowed_dirs);
  return [o]() { return runExport(*o); };
}

}  // namespace graspsim::cli

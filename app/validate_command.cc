// graspsim validate SCENE: load and check a scene, print what it holds.
#include <iomanip>
#include <iostream>

#include "core/io/scene_xml.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {

// Meshes the import repaired, and bodies whose inertia is not that of their own closed surface.
void printMeshNotes(const SceneModel& m, std::ostream& out) {
  for (const auto& b : m.bodies) {
    for (const auto& g : b.geometries)
      if (const auto* mesh = std::get_if<MeshShape>(&g.shape))
        if (const std::string r = describeRepair(mesh->repair); !r.empty())
          out << "  mesh '" << mesh->source << "' (body '" << b.name << "'): " << r << "\n";
    for (const auto& note : b.mass_notes) out << "  body '" << b.name << "': " << note << "\n";
  }
}

void printSummary(const SceneModel& m, std::ostream& out) {
  int fixed = 0, kinematic = 0, rigid = 0;
  for (const auto& b : m.bodies)
    (b.kind == BodyKind::Fixed ? fixed : b.kind == BodyKind::Kinematic ? kinematic : rigid)++;
  size_t geoms = 0;
  for (const auto& b : m.bodies) geoms += b.geometries.size();
  int coupled = 0;
  for (const auto& j : m.joints) coupled += j.mimic >= 0;
  out << "scene '" << m.name << "' (" << m.source << "): OK\n";
  out << "  bodies:    " << m.bodies.size() << " (" << fixed << " fixed, " << kinematic << " kinematic, " << rigid
      << " rigid), " << geoms << " geometries\n";
  out << "  joints:    " << m.joints.size() << " (" << coupled << " coupled)\n";
  out << "  frames:    " << m.frames.size() << "\n";
  out << "  materials: " << m.materials.size() << ", friction pairs: " << m.contact_pairs.size() << "\n";
  out << std::fixed << std::setprecision(4);
  for (const auto& d : m.devices) {
    double mass = 0;
    for (int b : d.bodies) mass += m.bodies[b].mass.mass;
    out << "  device '" << d.name << "': " << d.dofs.size() << " DOF, " << d.joints.size() << " joints, "
        << d.bodies.size() << " bodies, mass " << mass << " kg, mounted on '" << m.frames[d.base_frame].name << "'\n";
  }
  for (const auto& s : m.sensors)
    out << "  sensor '" << s.name << "': " << sensorKindName(s.kind) << " on '" << m.frames[s.frame].name << "'\n";
  double rigid_mass = 0;
  for (const auto& b : m.bodies)
    if (b.kind == BodyKind::Rigid) rigid_mass += b.mass.mass;
  out << "  mass:      " << m.totalMass() << " kg in all, " << rigid_mass << " kg rigid\n";
  printMeshNotes(m, out);
}

}  // namespace

Runner addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Load and check a scene file; print a summary, or every error as "
                                             "file:line: message (exit 2).");
  auto scene = std::make_shared<std::string>();
  auto allowed = std::make_shared<std::vector<std::string>>();
  cmd->add_option("SCENE", *scene, "Scene XML file (see docs/scene-format.md)")->required();
  addAllowPathOption(cmd, *allowed);
  return [scene, allowed]() {
    SceneModelPtr model = loadScene(*scene, sceneLoadOptions(*allowed));
    printSummary(*model, std::cout);
    return 0;
  };
}

}  // namespace graspsim::cli

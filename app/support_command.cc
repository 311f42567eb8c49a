// graspsim support [--object NAME]... [--write | --check]: the database and foreign objects'
// support modes (docs/support-poses.md): print them, (re)write their NAME.support.json (beside
// the object's scene, or its mesh in assets/objects/foreign/), or check that
// the committed files are what the computation gives now (exit 1 when one is not).
#include <cstdio>
#include <iostream>

#include "grasp/support/support_modes_file.h"
#include "grasp/trial/object_scene.h"
#include "grasp/trial/support_modes.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {

struct SupportOptions {
  std::vector<std::string> objects;  // empty: the database and the foreign catalogue
  bool write = false, check = false;
};

void printModes(const ObjectSupportModes& s, std::ostream& out) {
  out << s.object << ": " << s.modes.size() << " distinct support mode(s), settled in " << s.reference_engine << "\n";
  char line[256];
  for (const SupportMode& m : s.modes) {
    std::snprintf(line, sizeof line,
                  "  %d: p %.3f (%d symmetric cop%s, %d face%s), n_B (%.2f, %.2f, %.2f), COM %.1f mm, top %.1f mm, "
                  "settled %.3f rad %.2f mm\n",
                  m.rank, m.probability, m.copies, m.copies == 1 ? "y" : "ies", m.faces, m.faces == 1 ? "" : "s",
                  m.face_normal_B.x(), m.face_normal_B.y(), m.face_normal_B.z(), 1000 * m.com_height, 1000 * m.height,
                  m.settle_rotation, 1000 * m.settle_shift);
    out << line;
  }
  for (const DroppedPose& d : s.dropped) {
    std::snprintf(line, sizeof line, "  dropped: p %.3f, n_B (%.2f, %.2f, %.2f): ", d.probability, d.face_normal_B.x(),
                  d.face_normal_B.y(), d.face_normal_B.z());
    out << line << d.reason << "\n";
  }
}

// 0 when every object's file is current (or was written), 1 when a --check found one that is not.
int runSupport(const SupportOptions& o) {
  const std::string assets = assetDir();
  const std::vector<std::string> objects = o.objects.empty() ? objectNames(assets) : o.objects;
  int stale = 0;
  for (const std::string& name : objects) {
    ObjectSource source;
    source.name = name;
    const ObjectScene scene = buildObjectScene(assets, source);
    ObjectSupportModes fresh = computeObjectSupportModes(scene.model, scene.object_body);
    fresh.object = name;  // a foreign object's body is called "object" in its scene
    const std::string& path = scene.support_file;
    if (path.empty()) throw InputError(SourceLoc{"--object", 0}, "'" + name + "' has no stored support modes");
    printModes(fresh, std::cout);
    if (o.write) {
      writeSupportModesFile(path, fresh);
      std::cout << "  wrote " << path << "\n";
    } else if (o.check) {
      const auto stored = readSupportModesFile(path);
      const bool current = stored && supportModesToJson(*stored) == supportModesToJson(fresh);
      stale += !current;
      std::cout << "  " << path << (current ? " is current" : stored ? " is STALE" : " is MISSING") << "\n";
    }
  }
  if (stale) std::cerr << stale << " support-modes file(s) out of date: run `graspsim support --write`\n";
  return stale ? 1 : 0;
}

}  // namespace

Runner addSupportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("support", "Compute the database and foreign objects' support modes (quasi-static, merged up to "
                                            "symmetry, settled in the reference engine); print, --write or --check "
                                            "their NAME.support.json (assets/objects/, assets/objects/foreign/).");
  auto o = std::make_shared<SupportOptions>();
  cmd->add_option("--object", o->objects, "Database or foreign object (repeatable; default: all)");
  auto* write = cmd->add_flag("--write", o->write, "Write the files");
  cmd->add_flag("--check", o->check, "Exit 1 when a committed file differs from a fresh computation")->excludes(write);
  return [o]() { return runSupport(*o); };
}

}  // namespace graspsim::cli

// graspsim import ROBOT.urdf --out ROBOT.xml: a URDF robot converted into graspsim's scene XML
// (core/io/urdf_import.h), checked by loading the result before it is written.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands.h"
#include "core/common/error.h"
#include "core/io/durable_files.h"
#include "core/io/urdf_import.h"

namespace graspsim::cli {

namespace {

struct ImportOptions {
  std::string urdf;
  std::string out;
  std::vector<std::string> allowed_dirs;
};

std::string readUrdf(const std::string& path, size_t max_bytes) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(SourceLoc{path, 0}, "cannot open the URDF file");
  if (std::filesystem::file_size(path, ec) > max_bytes)
    throw InputError(SourceLoc{path, 0}, "the URDF file is larger than the scene file limit (" +
                                             std::to_string(max_bytes >> 20) + " MiB)");
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

int runImport(const ImportOptions& o) {
  if (!isUrdfPath(o.urdf)) throw InputError(SourceLoc{o.urdf, 0}, "expected a .urdf file");
  SceneLoadOptions load = sceneLoadOptions(o.allowed_dirs);
  load.allowed_dirs.push_back(std::filesystem::absolute(o.urdf).parent_path().string());  // its meshes
  const std::filesystem::path out_dir = std::filesystem::absolute(o.out).parent_path();
  const std::string xml = urdfToSceneXml(readUrdf(o.urdf, load.max_file_bytes), o.urdf, out_dir.string());
  // The URDF's meshes are read from where the written file will name them.
  const SceneModelPtr model = loadSceneString(xml, o.urdf + " (converted from URDF)", out_dir.string(), load);
  try {
    writeFileAtomically(o.out, xml);
  } catch (const std::exception& e) {
    throw InputError(SourceLoc{o.out, 0}, std::string("cannot write the converted scene: ") + e.what());
  }
  std::cout << "wrote " << o.out << " (scene XML of robot '" << model->name << "': " << model->bodies.size()
            << " bodies, " << model->joints.size() << " joints, " << model->frames.size() << " frames)\n";
  return 0;
}

}  // namespace

Runner addImportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("import", "Convert a URDF robot into graspsim's scene XML (docs/export-import.md).");
  auto o = std::make_shared<ImportOptions>();
  cmd->add_option("URDF", o->urdf, "URDF file (.urdf)")->required();
  cmd->add_option("--out", o->out, "Scene XML file to write")->required();
  addAllowPathOption(cmd, o->allowed_dirs);
  return [o]() { return runImport(*o); };
}

}  // namespace graspsim::cli

// graspsim: plan and test grasps of unknown objects with a simulated Schunk SDH on an LWA3.
#include <cstdlib>
#include <iostream>
#include <vector>

#include "core/common/error.h"
#include "core/io/text_parse.h"
#include "app/commands.h"

namespace graspsim::cli {

std::string assetDir() {
  if (const char* env = std::getenv("GRASPSIM_ASSETS"); env && *env) return env;
  return GRASPSIM_ASSET_DIR;
}

void addAllowPathOption(CLI::App* cmd, std::vector<std::string>& dirs) {
  cmd->add_option("--allow-path", dirs,
                  "Directory that scene files may also include and take meshes from, beyond the scene's own "
                  "directory and the bundled assets (repeatable; symlinks are resolved before the check)")
      ->check(CLI::ExistingDirectory);
}

SceneLoadOptions sceneLoadOptions(const std::vector<std::string>& allowed) {
  return sceneLoadOptionsAllowing(assetDir(), allowed);
}

std::pair<std::string, double> parseNameValue(const std::string& item, const char* option, const char* form) {
  const auto eq = item.find('=');
  double v = 0;
  if (eq == std::string::npos || !parseDouble(item.substr(eq + 1), v).empty())
    throw InputError(SourceLoc{option, 0}, std::string("expected ") + form + ", got '" + item + "'");
  return {item.substr(0, eq), v};
}

}  // namespace graspsim::cli

int main(int argc, char** argv) {
  using namespace graspsim;
  CLI::App app{"graspsim " GRASPSIM_VERSION
               " - plans and tests robot grasps of unknown objects in simulation\n"
               "(3-finger Schunk SDH on a Schunk LWA3 arm; see README.md and docs/)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "graspsim " GRASPSIM_VERSION);
  std::vector<std::pair<CLI::App*, cli::Runner>> commands;
  auto add = [&](cli::Runner (*factory)(CLI::App&)) {
    const size_t before = app.get_subcommands([](CLI::App*) { return true; }).size();
    cli::Runner run = factory(app);
    auto subs = app.get_subcommands([](CLI::App*) { return true; });
    if (subs.size() > before) commands.emplace_back(subs.back(), run);
  };
  add(cli::addValidateCommand);
  add(cli::addRenderCommand);
  add(cli::addSimCommand);
  add(cli::addQualityCommand);
  add(cli::addPlanCommand);
  add(cli::addSupportCommand);
  add(cli::addTrialCommand);
  add(cli::addRunCommand);
  add(cli::addMergeCommand);
  add(cli::addSearchCommand);
  add(cli::addServeCommand);
  add(cli::addReportCommand);
  add(cli::addExportCommand);
  add(cli::addImportCommand);
  add(cli::addReplayCommand);
  add(cli::addLiveCommand);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (auto& [sub, run] : commands)
      if (sub->parsed()) return run();
    return 2;
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "graspsim: " << e.what() << "\n";
    return 1;
  }
}

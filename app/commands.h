// Each subcommand registers itself on the CLI11 app and returns a runner that yields the exit code:
// 0 success, 1 the job ran but failed, 2 bad input or usage.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/io/scene_xml.h"

namespace graspsim {
struct ObjectSource;
}

namespace graspsim::cli {

using Runner = std::function<int()>;

// Where the bundled assets are (GRASPSIM_ASSETS overrides the build-time path).
std::string assetDir();

// --object NAME | --mesh FILE [--scale --density --material --allow-path], shared by plan and trial.
void addObjectOptions(CLI::App* cmd, ObjectSource& object);

// --allow-path DIR (repeatable): a directory that scene files may also include from and take
// meshes from, beyond the top-level scene's own directory and the bundled assets.
void addAllowPathOption(CLI::App* cmd, std::vector<std::string>& dirs);
// How commands load the scene files named on their command line: `allowed` and assetDir() may be read.
SceneLoadOptions sceneLoadOptions(const std::vector<std::string>& allowed);

// One NAME=NUMBER argument of `option` (--set, --move): InputError "expected <form>, got '<item>'".
std::pair<std::string, double> parseNameValue(const std::string& item, const char* option, const char* form);

Runner addValidateCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addSimCommand(CLI::App& app);
Runner addQualityCommand(CLI::App& app);
Runner addPlanCommand(CLI::App& app);
Runner addSupportCommand(CLI::App& app);
Runner addTrialCommand(CLI::App& app);
Runner addRunCommand(CLI::App& app);
Runner addMergeCommand(CLI::App& app);
Runner addReportCommand(CLI::App& app);
Runner addSearchCommand(CLI::App& app);
Runner addServeCommand(CLI::App& app);
Runner addExportCommand(CLI::App& app);
Runner addImportCommand(CLI::App& app);
Runner addReplayCommand(CLI::App& app);
Runner addLiveCommand(CLI::App& app);
// "bullet, ode": the engines compiled in, for --help texts.
std::string engineList();

}  // namespace graspsim::cli

// Each subcommand registers itself on the CLI11 app and returns a runner that yields the exit code:
// 0 success, 1 the job ran but failed, 2 bad input or usage.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim {
struct ObjectSource;
}

namespace graspsim::cli {

using Runner = std::function<int()>;

// Where the bundled assets are (GRASPSIM_ASSETS overrides the build-time path).
std::string assetDir();

// --object NAME | --mesh FILE [--scale --density --material], shared by plan, trial and run.
void addObjectOptions(CLI::App* cmd, ObjectSource& object);

Runner addValidateCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addSimCommand(CLI::App& app);
Runner addQualityCommand(CLI::App& app);
Runner addPlanCommand(CLI::App& app);
Runner addTrialCommand(CLI::App& app);
Runner addRunCommand(CLI::App& app);
Runner addReportCommand(CLI::App& app);
Runner addSearchCommand(CLI::App& app);
Runner addServeCommand(CLI::App& app);
// "bullet, ode": the engines compiled in, for --help texts.
std::string engineList();

}  // namespace graspsim::cli

// Each subcommand registers itself on the CLI11 app and returns a runner that yields the exit code:
// 0 success, 1 the job ran but failed, 2 bad input or usage.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace graspsim::cli {

using Runner = std::function<int()>;

// Where the bundled assets are (GRASPSIM_ASSETS overrides the build-time path).
std::string assetDir();

Runner addValidateCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addSimCommand(CLI::App& app);
Runner addQualityCommand(CLI::App& app);

}  // namespace graspsim::cli

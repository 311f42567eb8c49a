// graspsim report DIR [--summary] [--out IMG.png] [--no-3d]: rebuilds a trial's report picture
// from its recorded files (DIR/report.png), or a campaign's summary picture from its results
// (DIR/summary.png from DIR/results.jsonl).
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "core/common/error.h"
#include "grasp/report/campaign_summary.h"
#include "grasp/report/trial_report.h"
#include "grasp/results/results_file.h"
#include "render/png_io.h"

namespace graspsim::cli {

namespace {

namespace fs = std::filesystem;

struct ReportArgs {
  std::string dir, out;
  bool summary = false, no_3d = false;
};

int runSummary(const ReportArgs& a) {
  const fs::path results = fs::path(a.dir) / "results.jsonl";
  if (!fs::exists(results))
    throw InputError(SourceLoc{results.string(), 0}, "no results.jsonl: --summary needs a campaign directory");
  const ResultsFile file = readResultsFile(results.string());
  if (!file.torn_last_line.empty()) std::cerr << file.torn_last_line << "\n";
  const std::string out = a.out.empty() ? (fs::path(a.dir) / "summary.png").string() : a.out;
  const render::ImageRGB8 image =
      report::composeCampaignSummary(file.results, "Campaign " + fs::path(a.dir).filename().string());
  render::writePng(out, image);
  std::cout << "wrote " << out << " (" << image.width << "x" << image.height << ", " << file.results.size()
            << " trials)\n";
  return 0;
}

int runTrialReport(const ReportArgs& a) {
  if (fs::exists(fs::path(a.dir) / "results.jsonl") && !fs::exists(fs::path(a.dir) / "result.json"))
    throw InputError(SourceLoc{a.dir, 0}, "a campaign directory (results.jsonl): use --summary, or give one trial's folder");
  report::ReportOptions options;
  options.asset_dir = assetDir();
  options.snapshots = !a.no_3d;
  options.strict = true;  // a damaged file is named, not drawn around
  const report::TrialReport trial_report = report::buildTrialReport(a.dir, options);
  const std::string out = a.out.empty() ? (fs::path(a.dir) / "report.png").string() : a.out;
  render::writePng(out, trial_report.image);
  std::cout << "wrote " << out << " (" << trial_report.image.width << "x" << trial_report.image.height << ")\n";
  for (const auto& note : trial_report.notes) std::cout << "  not available: " << note << "\n";
  return 0;
}

}  // namespace

Runner addReportCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Rebuild a trial's report picture from its directory (result.json, plan.json, "
                                           "camera.png, recording.gsrec; missing ones give 'not available' panels) as "
                                           "DIR/report.png, or with --summary a campaign's summary picture.");
  auto a = std::make_shared<ReportArgs>();
  cmd->add_option("DIR", a->dir, "Trial directory (or campaign directory with --summary)")->required();
  cmd->add_flag("--summary", a->summary, "Campaign summary from DIR/results.jsonl: success and quality per object, "
                                         "support mode and case, written to DIR/summary.png");
  cmd->add_option("--out", a->out, "Write the picture here instead (.png)");
  cmd->add_flag("--no-3d", a->no_3d, "Skip the 3D snapshots (faster; their panels say so)");
  return [a]() {
    if (!fs::is_directory(a->dir)) throw InputError(SourceLoc{a->dir, 0}, "directory does not exist");
    if (!a->out.empty()) {
      const fs::path parent = fs::path(a->out).parent_path();
      if (!parent.empty() && !fs::is_directory(parent))
        throw InputError(SourceLoc{"--out", 0}, "folder '" + parent.string() + "' does not exist");
    }
    return a->summary ? runSummary(*a) : runTrialReport(*a);
  };
}

}  // namespace graspsim::cli

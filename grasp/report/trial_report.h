// The per-trial report: one PNG composed off-screen from a trial directory's recorded data, so it
// can be rebuilt from disk at any time (`graspsim report DIR`). Panels: camera image with the
// extracted contour, top view of the bounding volume with the chosen approach and the best
// rejected candidates, a metrics table, 3D snapshots at first touch / grasp / after lift, the
// tactile pads as heatmaps at those instants, and joint angle and finger force curves.
// Missing files give "not available" panels, not errors (see grasp/report/README.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/sim/recording.h"
#include "grasp/report/report_layout.h"
#include "render/image.h"

namespace graspsim::report {

struct ReportOptions {
  // Where database objects live (<asset_dir>/objects/NAME.xml), for 3D snapshots of trials whose
  // scene file lacks the object. Empty: the scene file's grandparent folder.
  std::string asset_dir;
  // The 3D snapshots are the slowest part (three shadowed, anti-aliased renders, ~1 s).
  bool snapshots = true;
  // A file that exists but cannot be read: InputError naming it (true, the command line), or a
  // "not available" panel quoting the reason (false, reports written while campaigns run).
  bool strict = false;
};

struct TrialReport {
  render::ImageRGB8 image;  // kTrialReportWidth x kTrialReportHeight
  TrialReportLayout layout;
  std::vector<std::string> notes;  // what was not available, and why (one line each)
};

// Throws InputError when `trial_dir` is missing or holds none of the trial files (and, with
// options.strict, when a file is unreadable); std::runtime_error when no GL context can be made.
// Thread-safe: the drawing is serialised across threads (ImGui has one global context), the file
// reading and 3D rendering are not.
TrialReport buildTrialReport(const std::string& trial_dir, const ReportOptions& options = {});
// The same report with `recording` standing for <trial_dir>/recording.gsrec (the caller holds what
// it has just written, e.g. RecordingWriter::takeCopy); nullopt reads the file. The other parts
// always come from the directory. Pixel for pixel the report the files give.
TrialReport buildTrialReport(const std::string& trial_dir, std::optional<Recording> recording,
                             const ReportOptions& options = {});
render::ImageRGB8 composeTrialReport(const std::string& trial_dir, const ReportOptions& options = {});
// Writes <trial_dir>/report.png and returns its path.
std::string writeTrialReport(const std::string& trial_dir, const ReportOptions& options = {});
std::string writeTrialReport(const std::string& trial_dir, std::optional<Recording> recording,
                             const ReportOptions& options = {});

}  // namespace graspsim::report

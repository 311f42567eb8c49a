#include "grasp/report/trial_report.h"

#include <filesystem>

#include "core/common/error.h"
#include "grasp/report/recorded_scene.h"
#include "grasp/report/snapshots.h"
#include "grasp/report/trial_data.h"
#include "grasp/report/trial_panels.h"
#include "render/gui/imgui_offscreen.h"
#include "render/png_io.h"
#include "render/renderer.h"

namespace graspsim::report {

using render::gui::OffscreenGui;

namespace {

constexpr int kMargin = 8;
// Size of the rendered 3D pictures: a snapshot panel's content area less the caption line.
constexpr int kSnapshotWidth = 504, kSnapshotHeight = 284;

struct SnapshotSlot {
  const char* key;
  const char* title;
};
constexpr SnapshotSlot kSlots[] = {{"first_touch", "3D: first touch"}, {"grasp", "3D: grasp"},
                                   {"after_lift", "3D: after lift"}};

}  // namespace

TrialReportLayout trialReportPanels() {
  // Three rows of panels under a header band: planning + metrics, 3D snapshots, tactile + curves.
  TrialReportLayout l;
  const int W = kTrialReportWidth, m = kMargin;
  const int col = (W - 4 * m) / 3;  // 522
  auto column = [&](int k, int y, int h) {
    const int x = m + k * (col + m);
    return PixelRect{x, y, k == 2 ? W - m - x : col, h};
  };
  l.header = {m, m, W - 2 * m, 56};
  const int row_a = l.header.bottom() + m, row_a_h = 420;
  l.camera = column(0, row_a, row_a_h);
  l.top_view = column(1, row_a, row_a_h);
  l.metrics = column(2, row_a, row_a_h);
  const int row_b = row_a + row_a_h + m, row_b_h = 336;
  for (int k = 0; k < 3; ++k) l.snapshots.push_back(column(k, row_b, row_b_h));
  const int row_c = row_b + row_b_h + m, row_c_h = kTrialReportHeight - m - row_c;
  const int tactile_w = 760;
  l.tactile = {m, row_c, tactile_w, row_c_h};
  l.curves = {l.tactile.right() + m, row_c, W - 2 * m - tactile_w - m, row_c_h};
  return l;
}

namespace {

// The 3D pictures at the instants, or why there are none (`note`; a scene that cannot be loaded
// also goes to `notes`). Rendered before the GUI lock is taken: OffscreenGui serialises reports
// across threads, the renders need not wait.
SnapshotSet renderTrialSnapshots(const TrialData& data, const std::vector<ReportInstant>& instants,
                                 const ReportOptions& options, std::string& note, std::vector<std::string>& notes) {
  if (!options.snapshots) {
    note = "3D snapshots switched off";
    return {};
  }
  if (!data.recording) {
    note = data.recording_note;
    return {};
  }
  try {
    const RecordedScene scene(*data.recording->header, data.dir, options.asset_dir);
    thread_local render::Renderer renderer;  // kept per thread, as perception's (trial_phases.cc)
    return renderSnapshots(renderer, scene, *data.recording, instants, kSnapshotWidth, kSnapshotHeight);
  } catch (const InputError& e) {
    // A scene that cannot be loaded only costs the 3D panels.
    note = std::string("scene: ") + e.what();
    notes.push_back(note);
    return {};
  }
}

// The three snapshot panels: the shot for each slot's instant, else `note` (or why none).
void drawSnapshotPanels(const GuiFonts& fonts, const TrialReportLayout& layout, const SnapshotSet& snapshots,
                        const std::vector<ImTextureID>& textures, const std::string& note) {
  for (size_t k = 0; k < 3; ++k) {
    const Snapshot* shot = nullptr;
    ImTextureID texture = nullptr;
    for (size_t s = 0; s < snapshots.shots.size(); ++s)
      if (snapshots.shots[s].key == kSlots[k].key) shot = &snapshots.shots[s], texture = textures[s];
    const std::string why = note.empty() ? "no such instant in result.json or the recording" : note;
    drawSnapshotPanel(fonts, layout.snapshots[k], shot ? std::string("3D: ") + shot->label : kSlots[k].title,
                      shot, texture, snapshots.newtons_per_metre, why);
  }
}

}  // namespace

TrialReport buildTrialReport(const std::string& trial_dir, const ReportOptions& options) {
  return buildTrialReport(trial_dir, std::nullopt, options);
}

TrialReport buildTrialReport(const std::string& trial_dir, std::optional<Recording> recording,
                             const ReportOptions& options) {
  TrialReport report;
  const TrialData data = loadTrialData(trial_dir, options.strict, std::move(recording));
  for (const std::string* note : {&data.result_note, &data.plan_note, &data.camera_note, &data.recording_note})
    if (!note->empty()) report.notes.push_back(*note);
  const std::vector<ReportInstant> instants = reportInstants(data);
  std::string snapshot_note;
  const SnapshotSet snapshots = renderTrialSnapshots(data, instants, options, snapshot_note, report.notes);

  OffscreenGui gui(kTrialReportWidth, kTrialReportHeight);
  const ImTextureID camera = data.camera.empty() ? nullptr : gui.texture(data.camera);
  std::vector<ImTextureID> shot_textures;
  for (const auto& s : snapshots.shots) shot_textures.push_back(gui.texture(s.image));

  report.layout = trialReportPanels();
  TrialReportLayout& layout = report.layout;
  const GuiFonts& fonts = gui.fonts();
  report.image = gui.draw([&] {
    drawHeaderPanel(fonts, layout.header, data);
    drawCameraPanel(fonts, layout.camera, data, camera);
    drawTopViewPanel(fonts, layout.top_view, data);
    drawMetricsPanel(fonts, layout.metrics, data, instants);
    drawSnapshotPanels(fonts, layout, snapshots, shot_textures, snapshot_note);
    drawTactilePanel(fonts, layout.tactile, data, instants, layout);
    drawCurvesPanel(fonts, layout.curves, data, instants);
  });
  return report;
}

render::ImageRGB8 composeTrialReport(const std::string& trial_dir, const ReportOptions& options) {
  return buildTrialReport(trial_dir, options).image;
}

std::string writeTrialReport(const std::string& trial_dir, const ReportOptions& options) {
  return writeTrialReport(trial_dir, std::nullopt, options);
}

std::string writeTrialReport(const std::string& trial_dir, std::optional<Recording> recording,
                             const ReportOptions& options) {
  const render::ImageRGB8 image = buildTrialReport(trial_dir, std::move(recording), options).image;
  const std::string path = (std::filesystem::path(trial_dir) / "report.png").string();
  render::writePng(path, image);
  return path;
}

}  // namespace graspsim::report

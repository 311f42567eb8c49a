// The panels of the trial report, one function each, drawn inside the current ImGui frame at a
// fixed rectangle with render/gui's toolkit. Each shows "not available" (and why) when its data
// is missing. Internal to grasp/report (includes ImGui): trial_report.cc composes them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "grasp/report/report_layout.h"
#include "grasp/report/snapshots.h"
#include "grasp/report/trial_data.h"
#include "grasp/results/outcome.h"
#include "render/gui/imgui_offscreen.h"

namespace graspsim::report {

using render::gui::GuiFonts;

// Inks of the report pictures: text, the lines and marks of drawings, secondary text.
constexpr ImU32 kTextInk = IM_COL32(26, 28, 33, 255);
constexpr ImU32 kDrawingInk = IM_COL32(40, 42, 46, 255);
constexpr ImU32 kMutedInk = IM_COL32(115, 119, 126, 255);

// Title (trial, object, support, case), outcome badge, engine and seed.
void drawHeaderPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data);
// The camera image the planner used with the blob's outline (plan.json blob.outline_px).
void drawCameraPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data, ImTextureID camera);
// Top view: bounding volume contour, chosen approach (fingers, touch points, normals), best rejected.
void drawTopViewPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data);
// Outcome and quality metrics, planner numbers, recording facts, and the instants used.
void drawMetricsPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data,
                      const std::vector<ReportInstant>& instants);
// One 3D snapshot with the contact-force arrows; `shot` null shows `note` as not available.
void drawSnapshotPanel(const GuiFonts& fonts, const PixelRect& rect, const std::string& title, const Snapshot* shot,
                       ImTextureID image, double newtons_per_metre, const std::string& note);
// The pads as heatmaps at each instant, one shared colour scale; records the heatmaps' rectangles.
void drawTactilePanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data,
                      const std::vector<ReportInstant>& instants, TrialReportLayout& layout);
// Hand joint angles and finger forces over time, the instants marked.
void drawCurvesPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data,
                     const std::vector<ReportInstant>& instants);

// Short display forms shared by the trial report and the campaign summary.
std::string withSpaces(const std::string& snake_case);  // "object_slipped" -> "object slipped"
std::string outcomeLabel(Outcome outcome);                // the same for an outcome's name
// Green for success, amber for slipped or timed out, red otherwise; grey for none.
render::Rgb8 outcomeColour(std::optional<Outcome> outcome);
// The SDH's fingers in planner order (f1, f2, thumb), one colour each across all panels.
render::Rgb8 fingerColour(int finger);
// 0, 1, 2 for a name containing "f1", "f2", "thumb" (joints, pads, bodies); -1 otherwise.
int fingerOf(const std::string& name);
extern const char* const kFingerNames[3];

}  // namespace graspsim::report

// Joint angle and finger force curves over the whole recording, the report's instants marked.
#include <algorithm>
#include <cmath>

#include "core/common/math.h"
#include "grasp/report/trial_panels.h"
#include "render/gui/colormap.h"
#include "render/gui/gui_widgets.h"
#include "render/gui/plot.h"

namespace graspsim::report {

using namespace render::gui;
using render::Rgb8;
using json = nlohmann::json;

namespace {

// The hand's joints, coupled followers left out (they repeat the knuckle); all joints when the
// recording has no "sdh" joint, at most eight so the legend fits.
std::vector<std::pair<int, std::string>> handJoints(const json& header) {
  const json joints = header.value("joints", json::array());
  std::vector<std::pair<int, std::string>> out;
  bool any_sdh = false;
  for (const auto& j : joints) any_sdh = any_sdh || (j.is_string() && j.get<std::string>().rfind("sdh", 0) == 0);
  for (size_t k = 0; k < joints.size() && out.size() < 8; ++k) {
    if (!joints[k].is_string()) continue;
    const std::string name = joints[k].get<std::string>();
    if (any_sdh && (name.rfind("sdh", 0) != 0 || name.find("mirror") != std::string::npos)) continue;
    std::string label = name.rfind("sdh_", 0) == 0 ? name.substr(4) : name;
    for (const char* cut : {"_joint"})
      if (auto p = label.find(cut); p != std::string::npos) label.erase(p, std::string(cut).size());
    out.emplace_back(int(k), label);
  }
  return out;
}

ImU32 jointColour(const std::string& label, int k) {
  const int f = fingerOf(label);
  if (f < 0) {
    static const Rgb8 others[] = {{148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127}};
    return colourU32(others[k % 4]);
  }
  // Distal joints in a lighter tone of their finger's colour (still readable on white).
  const Rgb8 c = fingerColour(f);
  return colourU32(label.find("distal") == std::string::npos ? c : mix(c, Rgb8{255, 255, 255}, 0.45));
}

}  // namespace

void drawCurvesPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data,
                     const std::vector<ReportInstant>& instants) {
  beginPanel(fonts, "Joint angles and finger forces", "curves", rect);
  if (!data.recording) {
    drawNotAvailable(fonts, data.recording_note);
    endPanel();
    return;
  }
  const Recording& rec = *data.recording;
  std::vector<double> t;
  for (const auto& f : rec.frames) t.push_back(f.time);
  std::vector<PlotMarker> markers;
  for (const auto& i : instants) markers.push_back({i.time, i.label});

  PlotSpec angles;
  angles.title_y = fonts.label("hand joint angle [°]", "hand joint angle [deg]");
  angles.title_x = "time [s]";
  angles.markers = markers;
  const auto joints = handJoints(*rec.header);
  for (size_t k = 0; k < joints.size(); ++k) {
    PlotSeries s;
    s.label = joints[k].second;
    s.x = t;
    for (const auto& f : rec.frames) s.y.push_back(joints[k].first < f.q.size() ? f.q[joints[k].first] * 180 / kPi : NAN);
    s.colour = jointColour(s.label, int(k));
    s.thickness = s.label.find("distal") != std::string::npos ? 2.5f : 1.8f;
    angles.series.push_back(std::move(s));
  }

  PlotSpec forces;
  forces.title_y = "finger force: sum of its pads' normal forces [N]";
  forces.title_x = "time [s]";
  forces.markers = markers;
  forces.y_min = 0;
  const json pads = rec.header->value("tactile", json::array());
  PlotSeries total{"all pads", t, std::vector<double>(t.size(), 0.0), IM_COL32(60, 60, 60, 255), 1.2f};
  for (int finger = 0; finger < 3; ++finger) {
    PlotSeries s{kFingerNames[finger], t, std::vector<double>(t.size(), 0.0), colourU32(fingerColour(finger)), 2.0f};
    bool any = false;
    for (size_t p = 0; p < pads.size(); ++p) {
      if (fingerOf(pads[p].value("name", std::string())) != finger) continue;
      any = true;
      for (size_t k = 0; k < rec.frames.size(); ++k)
        if (p < rec.frames[k].tactile_force.size()) s.y[k] += rec.frames[k].tactile_force[p];
    }
    if (any) forces.series.push_back(std::move(s));
  }
  for (size_t k = 0; k < rec.frames.size(); ++k) total.y[k] = totalTactileForce(rec.frames[k]);
  if (!pads.empty()) forces.series.push_back(std::move(total));

  const ImVec2 at = ImGui::GetCursorScreenPos(), avail = ImGui::GetContentRegionAvail();
  const float h = 0.5f * (avail.y - 8);
  if (!angles.series.empty()) drawPlot(fonts, at, ImVec2(avail.x, h), angles);
  else ImGui::TextDisabled("no joints recorded");
  if (!forces.series.empty()) drawPlot(fonts, at + ImVec2(0, h + 8), ImVec2(avail.x, h), forces);
  endPanel();
}

}  // namespace graspsim::report

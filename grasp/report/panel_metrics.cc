// The report's header band and metrics table.
#include <cmath>
#include <filesystem>

#include "core/common/math.h"
#include "render/report/colormap.h"
#include "render/report/gui_widgets.h"
#include "render/report/trial_panels.h"

namespace graspsim::render::report {

using json = nlohmann::json;

namespace {

constexpr ImU32 kInk = IM_COL32(26, 28, 33, 255);
constexpr ImU32 kMuted = IM_COL32(115, 119, 126, 255);

const json& metricsOf(const TrialData& d) {
  static const json none;
  return d.result.is_object() && d.result.contains("metrics") ? d.result["metrics"] : none;
}

// The recording header's meta, where results are missing (e.g. a crashed trial).
const json& metaOf(const TrialData& d) {
  static const json none;
  return d.recording && d.recording->header && d.recording->header->contains("meta") ? (*d.recording->header)["meta"]
                                                                                     : none;
}

std::string field(const TrialData& d, const char* key) {
  if (auto s = jsonString(d.result, key)) return *s;
  if (auto s = jsonString(metaOf(d), key)) return *s;
  return "";
}

std::string objectName(const TrialData& d) {
  if (auto s = jsonString(d.result, "object")) return *s;
  const json& meta = metaOf(d);
  if (meta.is_object() && meta.contains("object") && meta["object"].is_object())
    if (auto s = jsonString(meta["object"], "name")) return *s;
  if (auto s = jsonString(d.plan, "object")) return *s;
  return "";
}

std::string engineName(const TrialData& d) {
  if (auto s = jsonString(d.result, "engine")) return *s;
  if (d.recording && d.recording->header) return d.recording->header->value("engine", "");
  return "";
}

void sectionRow(const GuiFonts& fonts, const char* title) {
  ImGui::TableNextRow();
  ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(226, 231, 239, 255));
  ImGui::TableSetColumnIndex(0);
  ImGui::PushFont(fonts.bold);
  ImGui::TextUnformatted(title);
  ImGui::PopFont();
}

void valueRow(const char* label, const std::string& value, ImU32 colour = kInk) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  if (value.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kMuted);
    ImGui::TextUnformatted("n/a");
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextUnformatted(value.c_str());
  }
  ImGui::PopStyleColor();
}

std::string number(std::optional<double> v, const char* fmt = "%.4g") { return v ? format(fmt, *v) : ""; }

}  // namespace

std::string outcomeLabel(const std::string& outcome) {
  std::string s = outcome;
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

Rgb8 outcomeColour(const std::string& outcome) {
  if (outcome == "success") return {46, 150, 70};
  if (outcome == "object_slipped" || outcome == "timeout") return {214, 150, 30};
  if (outcome.empty()) return {140, 144, 150};
  return {200, 60, 50};
}

void drawHeaderPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data) {
  beginPanel(fonts, "", "header", rect);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  std::string trial = field(data, "trial");
  if (trial.empty()) trial = std::filesystem::path(data.dir).filename().string();
  std::string title = "Trial " + trial;
  const std::string object = objectName(data), support = field(data, "support"), case_no = field(data, "case");
  if (!object.empty()) title += "  " + std::string(fonts.label("·", "-")) + "  " + object;
  if (!support.empty()) title += ", support mode " + support;
  if (!case_no.empty()) title += ", case " + case_no;
  draw->AddText(fonts.title, fonts.title->FontSize, at + ImVec2(4, 2), kInk, title.c_str());

  std::string facts;
  const std::string engine = engineName(data), seed = field(data, "seed");
  facts += "engine " + (engine.empty() ? std::string("n/a") : engine);
  facts += "   seed " + (seed.empty() ? std::string("n/a") : seed);
  facts += "   " + data.dir;
  draw->AddText(fonts.small, fonts.small->FontSize, at + ImVec2(5, fonts.title->FontSize + 6), kMuted, facts.c_str());

  // Outcome badge at the right end.
  const std::string outcome = jsonString(data.result, "outcome").value_or("");
  const std::string text = outcome.empty() ? "outcome n/a" : outcomeLabel(outcome);
  const ImVec2 size = fonts.title->CalcTextSizeA(fonts.title->FontSize, FLT_MAX, 0, text.c_str());
  const ImVec2 b1(float(rect.right()) - 14, float(rect.y) + 0.5f * rect.h + 0.5f * size.y + 7);
  const ImVec2 b0(b1.x - size.x - 28, b1.y - size.y - 14);
  draw->AddRectFilled(b0, b1, colourU32(outcomeColour(outcome)), 6);
  draw->AddText(fonts.title, fonts.title->FontSize, b0 + ImVec2(14, 7), IM_COL32(255, 255, 255, 255), text.c_str());
  endPanel();
}

void drawMetricsPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data,
                      const std::vector<ReportInstant>& instants) {
  beginPanel(fonts, "Metrics", "metrics", rect);
  const json& m = metricsOf(data);
  const json chosen = data.plan.is_object() && data.plan.contains("chosen") ? data.plan["chosen"] : json();
  const std::string outcome = jsonString(data.result, "outcome").value_or("");
  if (!data.result.is_object()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kMuted);
    ImGui::TextWrapped("result.json not available (%s); values below come from other files.", data.result_note.c_str());
    ImGui::PopStyleColor();
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("metrics", 2, flags)) {
    ImGui::TableSetupColumn("quantity", ImGuiTableColumnFlags_WidthFixed, 230);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    sectionRow(fonts, "Trial");
    valueRow("outcome", outcome.empty() ? "" : outcomeLabel(outcome), colourU32(outcomeColour(outcome)));
    // Object, support, case, engine and seed are in the header band above.
    if (auto detail = jsonString(data.result, "detail"); detail && !detail->empty()) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted("detail");
      ImGui::TableSetColumnIndex(1);
      ImGui::PushStyleColor(ImGuiCol_Text, kMuted);
      ImGui::TextWrapped("%s", detail->c_str());
      ImGui::PopStyleColor();
    }

    sectionRow(fonts, "Grasp quality");
    std::optional<double> f2d = jsonNumber(m, "f2d");
    if (!f2d) f2d = jsonNumber(chosen, "f2d");
    valueRow("f2D (planner objective, low = good)", number(f2d));
    const auto closure = jsonBool(m, "force_closure");
    valueRow("force closure", closure ? (*closure ? "yes" : "no") : "",
             closure ? (*closure ? IM_COL32(30, 130, 60, 255) : IM_COL32(190, 50, 40, 255)) : kInk);
    valueRow(fonts.label("ε (Ferrari–Canny, L1)", "eps (Ferrari-Canny, L1)"), number(jsonNumber(m, "epsilon")));
    valueRow("f (force-space depth)", number(jsonNumber(m, "f")));
    valueRow("t (torque-space depth)", number(jsonNumber(m, "t")));
    valueRow("wrench hull volume (6D)", number(jsonNumber(m, "volume")));
    const auto slip = jsonNumber(m, "slip");
    valueRow("slip in the hand (lift and hold)", slip ? format("%.1f mm", *slip * 1000) : "");
    const auto lift = jsonNumber(m, "lift");
    valueRow("object lifted by", lift ? format("%.1f mm", *lift * 1000) : "");

    sectionRow(fonts, "Approach and recording");
    if (chosen.is_object()) {
      const auto x = jsonNumber(chosen, "x"), y = jsonNumber(chosen, "y");
      const auto th = jsonNumber(chosen, "theta"), ph = jsonNumber(chosen, "phi");
      valueRow("chosen x, y [mm]", x && y ? format("%.1f, %.1f", *x * 1000, *y * 1000) : "");
      valueRow(fonts.label("chosen θ, φ [°]", "chosen theta, phi [deg]"),
               th && ph ? format("%.1f, %.1f", *th * 180 / kPi, *ph * 180 / kPi) : "");
    } else {
      valueRow("chosen approach", "");
    }
    if (data.recording) {
      const auto& f = data.recording->frames;
      const double dt = data.recording->header->value("dt", 0.0);
      valueRow("recording", format("%zu frames, %.2f s, step %.2g ms%s", f.size(), f.back().time - f.front().time,
                                   dt * 1000, data.recording->truncated ? " (truncated)" : ""));
    } else {
      valueRow("recording", "");
    }
    if (instants.empty()) valueRow("instants", "");
    for (const auto& i : instants)
      valueRow(("instant: " + i.label).c_str(), format("%.3f s%s", i.time, i.estimated ? " (from the recording)" : ""));
    ImGui::EndTable();
  }
  endPanel();
}

}  // namespace graspsim::render::report

// The report's header band and metrics table.
#include <cmath>
#include <filesystem>

#include "core/common/math.h"
#include "grasp/report/trial_panels.h"
#include "render/gui/gui_widgets.h"

namespace graspsim::report {

using namespace render::gui;
using render::Rgb8;
using json = nlohmann::json;

namespace {

// The recording header's meta, where results are missing (e.g. a crashed trial).
const json& metaOf(const TrialData& d) {
  static const json none;
  return d.recording && d.recording->header && d.recording->header->contains("meta") ? (*d.recording->header)["meta"]
                                                                                     : none;
}

// What the header band names: from result.json, else the recording's meta and header, else plan.json.
struct TrialIdentity {
  std::string trial, object, support, case_no, engine, seed;  // "" = not known
};

TrialIdentity identityOf(const TrialData& d) {
  TrialIdentity id;
  if (const auto& r = d.result) {
    return {r->trial, r->object, std::to_string(r->support), std::to_string(r->case_id), r->engine,
            std::to_string(r->seed)};
  }
  const json& meta = metaOf(d);
  id.trial = jsonString(meta, "trial").value_or("");
  if (meta.is_object() && meta.contains("object") && meta["object"].is_object())
    id.object = jsonString(meta["object"], "name").value_or("");
  if (id.object.empty()) id.object = jsonString(d.plan, "object").value_or("");
  id.support = jsonString(meta, "support").value_or("");
  id.case_no = jsonString(meta, "case").value_or("");
  id.seed = jsonString(meta, "seed").value_or("");
  if (d.recording && d.recording->header) id.engine = d.recording->header->value("engine", "");
  return id;
}

std::optional<Outcome> outcomeOf(const TrialData& d) {
  return d.result ? std::optional<Outcome>(d.result->outcome) : std::nullopt;
}

// A section's title, and what its value column holds when that needs saying.
void sectionRow(const GuiFonts& fonts, const char* title, const char* values = nullptr) {
  ImGui::TableNextRow();
  ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(226, 231, 239, 255));
  ImGui::TableSetColumnIndex(0);
  ImGui::PushFont(fonts.bold);
  ImGui::TextUnformatted(title);
  if (values) {
    ImGui::TableSetColumnIndex(1);
    ImGui::TextUnformatted(values);
  }
  ImGui::PopFont();
}

void valueRow(const char* label, const std::string& value, ImU32 colour = kTextInk) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  if (value.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, kMutedInk);
    ImGui::TextUnformatted("n/a");
  } else {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextUnformatted(value.c_str());
  }
  ImGui::PopStyleColor();
}

// A wrapped, muted line of text in the value column (long details).
void textRow(const char* label, const std::string& text) {
  ImGui::TableNextRow();
  ImGui::TableSetColumnIndex(0);
  ImGui::TextUnformatted(label);
  ImGui::TableSetColumnIndex(1);
  ImGui::PushStyleColor(ImGuiCol_Text, kMutedInk);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

// NaN (a value JSON could not hold, or none computed) reads as not available.
std::string number(double v, const char* fmt = "%.4g") { return std::isnan(v) ? "" : format(fmt, v); }
std::string number(std::optional<double> v, const char* fmt = "%.4g") { return v ? number(*v, fmt) : ""; }

// One quality number at the end of closing and after the hold: "0.082 → 0.075"; "" when neither
// instant has a quality.
template <class Field>
std::string qualityPair(const GuiFonts& fonts, const TrialResult& r, Field field) {
  if (!r.quality_before_lift && !r.quality) return "";
  auto one = [&](const std::optional<QualityRecord>& q) {
    const std::string s = q ? field(*q) : "";
    return s.empty() ? std::string("n/a") : s;
  };
  return one(r.quality_before_lift) + fonts.label("  →  ", "  ->  ") + one(r.quality);
}

void qualityRows(const GuiFonts& fonts, const TrialResult& r) {
  auto closure = [](const QualityRecord& q) { return std::string(q.force_closure ? "yes" : "no"); };
  valueRow("force closure", qualityPair(fonts, r, closure));
  valueRow(fonts.label("ε (Ferrari–Canny, L1)", "eps (Ferrari-Canny, L1)"),
           qualityPair(fonts, r, [](const QualityRecord& q) { return number(q.epsilon); }));
  valueRow("f (force-space depth)", qualityPair(fonts, r, [](const QualityRecord& q) { return number(q.f); }));
  valueRow("t (torque-space depth)", qualityPair(fonts, r, [](const QualityRecord& q) { return number(q.t); }));
  valueRow("wrench hull volume (6D)", qualityPair(fonts, r, [](const QualityRecord& q) { return number(q.volume); }));
  valueRow("hand-object contacts", qualityPair(fonts, r, [](const QualityRecord& q) { return std::to_string(q.contacts); }));
}

void trialRows(const GuiFonts& fonts, const TrialData& data) {
  sectionRow(fonts, "Trial");
  const auto outcome = outcomeOf(data);
  valueRow("outcome", outcome ? outcomeLabel(*outcome) : "", colourU32(outcomeColour(outcome)));
  // Object, support, case, engine and seed are in the header band above.
  if (data.result) {
    const ObjectPlacement& p = data.result->placement;
    valueRow(fonts.label("object placed at x, y [mm], yaw [°]", "object placed at x, y [mm], yaw [deg]"),
             format("%.1f, %.1f, %.1f  (placement %d)", p.x * 1000, p.y * 1000, p.yaw * 180 / kPi, p.index));
  }
  if (data.result && !data.result->detail.empty()) textRow("detail", data.result->detail);
  if (data.result && !data.result->object_inertia.empty()) textRow("object inertia", data.result->object_inertia);
}

void graspRows(const GuiFonts& fonts, const TrialData& data, const json& chosen) {
  sectionRow(fonts, "Grasp quality", fonts.label("end of closing  →  after hold", "end of closing  ->  after hold"));
  // f2D 0 in a result means no approach was chosen; the plan may still hold one.
  std::optional<double> f2d;
  if (data.result && data.result->f2d != 0) f2d = data.result->f2d;
  if (!f2d) f2d = jsonNumber(chosen, "f2d");
  valueRow("f2D (planner objective, low = good)", number(f2d));
  if (data.result) qualityRows(fonts, *data.result);
  else valueRow("quality", "");
  const auto mm = [&](double TrialResult::*metres) {
    return data.result ? number((*data.result).*metres * 1000, "%.1f mm") : std::string();
  };
  valueRow("slip in the hand (lift and hold)", mm(&TrialResult::slip));
  valueRow("object lifted by", mm(&TrialResult::lift));
}

void approachRows(const GuiFonts& fonts, const TrialData& data, const json& chosen,
                  const std::vector<ReportInstant>& instants) {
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
}

}  // namespace

std::string withSpaces(const std::string& snake_case) {
  std::string s = snake_case;
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

std::string outcomeLabel(Outcome outcome) { return withSpaces(outcomeName(outcome)); }

Rgb8 outcomeColour(std::optional<Outcome> outcome) {
  if (!outcome) return {140, 144, 150};
  if (*outcome == Outcome::Success) return {46, 150, 70};
  if (*outcome == Outcome::ObjectSlipped || *outcome == Outcome::Timeout) return {214, 150, 30};
  return {200, 60, 50};
}

void drawHeaderPanel(const GuiFonts& fonts, const PixelRect& rect, const TrialData& data) {
  beginPanel(fonts, "", "header", rect);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const TrialIdentity id = identityOf(data);
  std::string title = "Trial " + (id.trial.empty() ? std::filesystem::path(data.dir).filename().string() : id.trial);
  if (!id.object.empty()) title += "  " + std::string(fonts.label("·", "-")) + "  " + id.object;
  if (!id.support.empty()) title += ", support mode " + id.support;
  if (!id.case_no.empty()) title += ", case " + id.case_no;
  draw->AddText(fonts.title, fonts.title->FontSize, at + ImVec2(4, 2), kTextInk, title.c_str());

  const auto known = [](const std::string& s) { return s.empty() ? std::string("n/a") : s; };
  const std::string facts = "engine " + known(id.engine) + "   seed " + known(id.seed) + "   " + data.dir;
  draw->AddText(fonts.small, fonts.small->FontSize, at + ImVec2(5, fonts.title->FontSize + 6), kMutedInk, facts.c_str());

  // Outcome badge at the right end.
  const auto outcome = outcomeOf(data);
  const std::string text = outcome ? outcomeLabel(*outcome) : "outcome n/a";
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
  const json chosen = data.plan.is_object() && data.plan.contains("chosen") ? data.plan["chosen"] : json();
  if (!data.result) {
    ImGui::PushStyleColor(ImGuiCol_Text, kMutedInk);
    ImGui::TextWrapped("result.json not available (%s); values below come from other files.", data.result_note.c_str());
    ImGui::PopStyleColor();
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
  // Rows closer than ImGui's default, so that the last instants fit in the panel.
  ImGui::PushStyleVar(ImGuiStyleVar_CellPadding, ImVec2(4, 1));
  if (ImGui::BeginTable("metrics", 2, flags)) {
    ImGui::TableSetupColumn("quantity", ImGuiTableColumnFlags_WidthFixed, 230);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    trialRows(fonts, data);
    graspRows(fonts, data, chosen);
    approachRows(fonts, data, chosen, instants);
    ImGui::EndTable();
  }
  ImGui::PopStyleVar();
  endPanel();
}

}  // namespace graspsim::report

#include "render/report/campaign_summary.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include "core/common/error.h"
#include "render/report/colormap.h"
#include "render/report/gui_widgets.h"
#include "render/report/imgui_offscreen.h"
#include "render/report/trial_data.h"
#include "render/report/trial_panels.h"

namespace graspsim::render::report {

using json = nlohmann::json;

namespace {

constexpr int kCellW = 124, kCellH = 64, kLabelW = 170, kMargin = 16, kHeaderH = 118, kColumnHeadH = 46,
              kLegendH = 84;
constexpr ImU32 kInk = IM_COL32(26, 28, 33, 255);
constexpr ImU32 kMuted = IM_COL32(115, 119, 126, 255);

// Sorts "2" before "10" (support modes and cases are usually numbers), text after numbers.
struct NaturalLess {
  bool operator()(const std::string& a, const std::string& b) const {
    char* ea = nullptr;
    char* eb = nullptr;
    const double da = std::strtod(a.c_str(), &ea), db = std::strtod(b.c_str(), &eb);
    const bool na = !a.empty() && *ea == '\0', nb = !b.empty() && *eb == '\0';
    if (na != nb) return na;
    if (na && da != db) return da < db;
    return a < b;
  }
};

struct Stats {
  int trials = 0, successes = 0;
  double eps = 0, f = 0, t = 0;
  int n_eps = 0, n_f = 0, n_t = 0;
  void add(const json& r) {
    ++trials;
    if (jsonString(r, "outcome").value_or("") == "success") ++successes;
    const json m = r.is_object() && r.contains("metrics") ? r["metrics"] : json();
    if (auto v = jsonNumber(m, "epsilon")) eps += *v, ++n_eps;
    if (auto v = jsonNumber(m, "f")) f += *v, ++n_f;
    if (auto v = jsonNumber(m, "t")) t += *v, ++n_t;
  }
  double rate() const { return trials ? double(successes) / trials : NAN; }
};

using Column = std::pair<std::string, std::string>;  // (support, case)

struct ColumnLess {
  bool operator()(const Column& a, const Column& b) const {
    NaturalLess less;
    if (a.first != b.first) return less(a.first, b.first);
    return less(a.second, b.second);
  }
};

std::string mean(double sum, int n, const char* fmt) { return n ? format(fmt, sum / n) : std::string("n/a"); }

void drawCell(ImDrawList* draw, const GuiFonts& fonts, const PixelRect& r, const Stats& s, bool total) {
  const ImVec2 p0(float(r.x), float(r.y)), p1(float(r.right()), float(r.bottom()));
  const Rgb8 bg = s.trials ? rateColour(s.rate()) : Rgb8{236, 237, 240};
  draw->AddRectFilled(p0, p1, colourU32(bg));
  draw->AddRect(p0, p1, total ? IM_COL32(60, 62, 66, 255) : IM_COL32(255, 255, 255, 255), 0, 0, total ? 1.5f : 2.0f);
  if (!s.trials) {
    drawTextCentred(draw, fonts.small, ImVec2(0.5f * (p0.x + p1.x), 0.5f * (p0.y + p1.y)), kMuted, "no trials", true);
    return;
  }
  const ImU32 ink = colourU32(contrastingText(bg));
  const float cx = 0.5f * (p0.x + p1.x);
  drawTextCentred(draw, fonts.bold, ImVec2(cx, p0.y + 5), ink,
                  format("%d/%d  %.0f%%", s.successes, s.trials, 100 * s.rate()));
  drawTextCentred(draw, fonts.small, ImVec2(cx, p0.y + 25), ink,
                  std::string(fonts.label("ε ", "eps ")) + mean(s.eps, s.n_eps, "%.3g"));
  drawTextCentred(draw, fonts.small, ImVec2(cx, p0.y + 42), ink,
                  "f " + mean(s.f, s.n_f, "%.3g") + "   t " + mean(s.t, s.n_t, "%.3g"));
}

}  // namespace

CampaignSummary buildCampaignSummary(const std::vector<json>& results, const std::string& title) {
  std::set<std::string, NaturalLess> objects;
  std::set<Column, ColumnLess> columns;
  std::map<std::string, std::map<Column, Stats, ColumnLess>> cells;
  std::map<std::string, Stats> per_object;
  std::map<Column, Stats, ColumnLess> per_column;
  std::map<std::string, int> outcomes;
  std::set<std::string> engines;
  Stats all;
  for (const json& r : results) {
    const std::string object = jsonString(r, "object").value_or("?");
    const Column c{jsonString(r, "support").value_or("?"), jsonString(r, "case").value_or("?")};
    objects.insert(object);
    columns.insert(c);
    cells[object][c].add(r);
    per_object[object].add(r);
    per_column[c].add(r);
    all.add(r);
    ++outcomes[jsonString(r, "outcome").value_or("unknown")];
    if (auto e = jsonString(r, "engine")) engines.insert(*e);
  }

  const int ncol = int(columns.size()), nrow = int(objects.size());
  const int table_w = kLabelW + (ncol + 1) * kCellW, table_h = kColumnHeadH + (nrow + 1) * kCellH;
  const int width = std::clamp(2 * kMargin + table_w, 900, 16000);
  const int height = std::clamp(kHeaderH + table_h + kLegendH + 2 * kMargin, 400, 16000);

  CampaignSummary out;
  const int x0 = kMargin, y0 = kHeaderH + kColumnHeadH;
  std::vector<Column> cols(columns.begin(), columns.end());
  std::vector<std::string> rows(objects.begin(), objects.end());
  auto cellRect = [&](int row, int col) {
    return PixelRect{x0 + kLabelW + col * kCellW, y0 + row * kCellH, kCellW, kCellH};
  };
  for (int i = 0; i < nrow; ++i) {
    for (int j = 0; j < ncol; ++j) {
      const Stats& s = cells[rows[i]][cols[j]];
      out.cells.push_back({rows[i], cols[j].first, cols[j].second, s.trials, s.successes, cellRect(i, j)});
    }
    const Stats& s = per_object[rows[i]];
    out.cells.push_back({rows[i], "", "", s.trials, s.successes, cellRect(i, ncol)});
  }
  for (int j = 0; j < ncol; ++j) {
    const Stats& s = per_column[cols[j]];
    out.cells.push_back({"", cols[j].first, cols[j].second, s.trials, s.successes, cellRect(nrow, j)});
  }
  out.cells.push_back({"", "", "", all.trials, all.successes, cellRect(nrow, ncol)});

  OffscreenGui gui(width, height);
  const GuiFonts& fonts = gui.fonts();
  out.image = gui.draw([&] {
    beginPanel(fonts, "", "summary", PixelRect{0, 0, width, height});
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const std::string heading = title.empty() ? "Campaign summary" : title;
    draw->AddText(fonts.title, fonts.title->FontSize, ImVec2(kMargin, 12), kInk, heading.c_str());
    std::string line = format("%d trial%s, %d success%s", all.trials, all.trials == 1 ? "" : "s", all.successes,
                              all.successes == 1 ? "" : "es");
    if (all.trials) line += format(" (%.0f%%)", 100 * all.rate());
    std::string engine_list;
    for (const auto& e : engines) engine_list += (engine_list.empty() ? "" : ", ") + e;
    line += "   engine: " + (engine_list.empty() ? std::string("n/a") : engine_list);
    draw->AddText(fonts.regular, fonts.regular->FontSize, ImVec2(kMargin, 42), kInk, line.c_str());
    // Outcome counts as coloured chips.
    float cx = kMargin;
    for (const auto& [outcome, count] : outcomes) {
      const std::string chip = format("%s %d", outcomeLabel(outcome).c_str(), count);
      const float w = fonts.small->CalcTextSizeA(fonts.small->FontSize, FLT_MAX, 0, chip.c_str()).x + 16;
      draw->AddRectFilled(ImVec2(cx, 68), ImVec2(cx + w, 90), colourU32(outcomeColour(outcome)), 4);
      draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(cx + 8, 72), IM_COL32(255, 255, 255, 255), chip.c_str());
      cx += w + 8;
    }
    if (results.empty()) {
      drawTextCentred(draw, fonts.bold, ImVec2(0.5f * width, 0.5f * height), kMuted, "no results yet", true);
      endPanel();
      return;
    }
    // Column heads: support mode spans its cases.
    const float head_y = kHeaderH;
    for (int j = 0; j < ncol; ++j) {
      const PixelRect r = cellRect(0, j);
      const bool first_of_support = j == 0 || cols[j - 1].first != cols[j].first;
      if (first_of_support) {
        int span = 1;
        while (j + span < ncol && cols[j + span].first == cols[j].first) ++span;
        const float xa = float(r.x), xb = float(r.x + span * kCellW);
        drawTextCentred(draw, fonts.bold, ImVec2(0.5f * (xa + xb), head_y), kInk, "support " + cols[j].first);
        draw->AddLine(ImVec2(xa + 4, head_y + 20), ImVec2(xb - 4, head_y + 20), IM_COL32(150, 153, 160, 255));
      }
      drawTextCentred(draw, fonts.regular, ImVec2(r.x + 0.5f * kCellW, head_y + 24), kInk, "case " + cols[j].second);
    }
    const PixelRect tr = cellRect(0, ncol);
    drawTextCentred(draw, fonts.bold, ImVec2(tr.x + 0.5f * kCellW, head_y + 12), kInk, "all");
    for (int i = 0; i <= nrow; ++i) {
      const PixelRect r = cellRect(i, 0);
      const std::string label = i < nrow ? rows[i] : "all objects";
      draw->AddText(i < nrow ? fonts.regular : fonts.bold, fonts.regular->FontSize,
                    ImVec2(float(x0 + 4), r.y + 0.5f * kCellH - 0.5f * fonts.regular->FontSize), kInk, label.c_str());
    }
    for (int i = 0; i < nrow; ++i) {
      for (int j = 0; j < ncol; ++j) drawCell(draw, fonts, cellRect(i, j), cells[rows[i]][cols[j]], false);
      drawCell(draw, fonts, cellRect(i, ncol), per_object[rows[i]], true);
    }
    for (int j = 0; j < ncol; ++j) drawCell(draw, fonts, cellRect(nrow, j), per_column[cols[j]], true);
    drawCell(draw, fonts, cellRect(nrow, ncol), all, true);

    // Legend: the success colour scale and what the numbers are.
    const float ly = float(y0 + (nrow + 1) * kCellH + 16);
    draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin, ly), kInk, "success rate");
    for (int k = 0; k < 200; ++k)
      draw->AddRectFilled(ImVec2(kMargin + 90 + k, ly), ImVec2(kMargin + 91 + k, ly + 14), colourU32(rateColour(k / 199.0)));
    draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin + 90, ly + 16), kInk, "0%");
    draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin + 268, ly + 16), kInk, "100%");
    const char* explain = fonts.label(
        "Cells: successes / trials and the success rate; mean ε (Ferrari–Canny, L1), f (force-space depth) and t "
        "(torque-space depth) over the trials that report them. Framed cells are totals.",
        "Cells: successes / trials and the success rate; mean eps (Ferrari-Canny, L1), f (force-space depth) and t "
        "(torque-space depth) over the trials that report them. Framed cells are totals.");
    draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin, ly + 36), kMuted, explain, nullptr,
                  float(width - 2 * kMargin));
    endPanel();
  });
  return out;
}

ImageRGB8 composeCampaignSummary(const std::vector<json>& results, const std::string& title) {
  return buildCampaignSummary(results, title).image;
}

std::vector<json> readResultsJsonl(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open results file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<json> out;
  size_t start = 0;
  int line = 0;
  while (start < text.size()) {
    ++line;
    const size_t end = text.find('\n', start);
    const bool last_unterminated = end == std::string::npos;
    const std::string s = text.substr(start, last_unterminated ? std::string::npos : end - start);
    start = last_unterminated ? text.size() : end + 1;
    if (s.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      json j = json::parse(s);
      if (!j.is_object()) throw InputError(SourceLoc{path, line}, "expected one JSON object per line");
      out.push_back(std::move(j));
    } catch (const json::exception& e) {
      if (last_unterminated) break;  // a line still being written
      throw InputError(SourceLoc{path, line}, std::string("malformed JSON: ") + e.what());
    }
  }
  return out;
}

}  // namespace graspsim::render::report

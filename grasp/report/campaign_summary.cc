#include "grasp/report/campaign_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>

#include "grasp/report/trial_panels.h"
#include "render/gui/colormap.h"
#include "render/gui/gui_widgets.h"
#include "render/gui/imgui_offscreen.h"

namespace graspsim::report {

using namespace render::gui;
using render::Rgb8;

namespace {

constexpr int kCellW = 136, kCellH = 96, kLabelW = 170, kMargin = 16, kHeaderH = 118, kColumnHeadH = 46,
              kLegendH = 84;

// Sorts "2" before "10" (object names may be numbers), text after numbers.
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

using Column = std::pair<int, int>;  // (support mode, case)

// The results grouped into the table: rows = objects, columns = (support, case); the last row
// and the last column are the totals. stats[i][j] for i <= rows.size(), j <= cols.size().
struct SummaryGrid {
  std::vector<std::string> rows;
  std::vector<Column> cols;
  std::vector<std::vector<ResultStatistics>> stats;
  std::set<std::string> engines;
  int nrow() const { return int(rows.size()); }
  int ncol() const { return int(cols.size()); }
  const ResultStatistics& all() const { return stats[rows.size()][cols.size()]; }
};

// With several engines a row is one object on one engine, so engines stay apart.
std::string rowName(const TrialResult& r, bool by_engine) {
  const std::string object = r.object.empty() ? "?" : r.object;
  return by_engine ? object + " · " + r.engine : object;
}

SummaryGrid groupResults(const std::vector<TrialResult>& results) {
  std::set<std::string, NaturalLess> objects;
  std::set<Column> columns;
  SummaryGrid g;
  for (const TrialResult& r : results)
    if (!r.engine.empty()) g.engines.insert(r.engine);
  const bool by_engine = g.engines.size() > 1;
  for (const TrialResult& r : results) {
    objects.insert(rowName(r, by_engine));
    columns.insert({r.support, r.case_id});
  }
  g.rows.assign(objects.begin(), objects.end());
  g.cols.assign(columns.begin(), columns.end());
  std::vector<std::vector<std::vector<const TrialResult*>>> buckets(
      g.rows.size() + 1, std::vector<std::vector<const TrialResult*>>(g.cols.size() + 1));
  for (const TrialResult& r : results) {
    const int i = int(std::lower_bound(g.rows.begin(), g.rows.end(), rowName(r, by_engine), NaturalLess()) - g.rows.begin());
    const int j = int(std::lower_bound(g.cols.begin(), g.cols.end(), Column{r.support, r.case_id}) - g.cols.begin());
    for (int row : {i, g.nrow()})
      for (int col : {j, g.ncol()}) buckets[row][col].push_back(&r);
  }
  g.stats.resize(buckets.size());
  for (size_t i = 0; i < buckets.size(); ++i)
    for (const auto& bucket : buckets[i]) g.stats[i].push_back(summarizeResults(bucket));
  return g;
}

PixelRect cellRect(int row, int col) {
  return PixelRect{kMargin + kLabelW + col * kCellW, kHeaderH + kColumnHeadH + row * kCellH, kCellW, kCellH};
}

std::vector<SummaryCell> summaryCells(const SummaryGrid& g) {
  std::vector<SummaryCell> cells;
  for (int i = 0; i <= g.nrow(); ++i)
    for (int j = 0; j <= g.ncol(); ++j) {
      SummaryCell c;
      if (i < g.nrow()) c.object = g.rows[i];
      if (j < g.ncol()) c.support = g.cols[j].first, c.case_id = g.cols[j].second;
      c.stats = g.stats[i][j];
      c.rect = cellRect(i, j);
      cells.push_back(c);
    }
  return cells;
}

// A statistic for a cell: "n/a" for NaN (no successful grasp with a quality), ∞ for infinity.
std::string statText(const GuiFonts& fonts, double v) {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return fonts.label("∞", "inf");
  return format("%.3g", v);
}

void drawCell(ImDrawList* draw, const GuiFonts& fonts, const PixelRect& r, const ResultStatistics& s, bool total) {
  const ImVec2 p0(float(r.x), float(r.y)), p1(float(r.right()), float(r.bottom()));
  const Rgb8 bg = s.trials ? rateColour(s.successRate()) : Rgb8{236, 237, 240};
  draw->AddRectFilled(p0, p1, colourU32(bg));
  draw->AddRect(p0, p1, total ? IM_COL32(60, 62, 66, 255) : IM_COL32(255, 255, 255, 255), 0, 0, total ? 1.5f : 2.0f);
  if (!s.trials) {
    drawTextCentred(draw, fonts.small, ImVec2(0.5f * (p0.x + p1.x), 0.5f * (p0.y + p1.y)), kMutedInk, "no trials", true);
    return;
  }
  const ImU32 ink = colourU32(contrastingText(bg));
  const float cx = 0.5f * (p0.x + p1.x);
  drawTextCentred(draw, fonts.bold, ImVec2(cx, p0.y + 5), ink,
                  format("%d/%d  %.0f%%", s.successes, s.trials, 100 * s.successRate()));
  // The two instants of the quality: end of closing (what the paper measures), after the hold.
  const std::pair<const char*, const QualityStatistics*> instants[] = {{"closing", &s.at_closing}, {"hold", &s.afterHold()}};
  float y = p0.y + 24;
  for (const auto& [label, q] : instants) {
    drawTextCentred(draw, fonts.small, ImVec2(cx, y), ink,
                    std::string(label) + fonts.label(" ε ", " eps ") + statText(fonts, q->mean_epsilon));
    drawTextCentred(draw, fonts.small, ImVec2(cx, y + 15), ink, "QF " + statText(fonts, q->qf) + "  QT " + statText(fonts, q->qt));
    y += 34;
  }
}

// Title, the totals line (trials, successes, engines) and the outcome counts as coloured chips.
void drawSummaryHeader(ImDrawList* draw, const GuiFonts& fonts, const SummaryGrid& g, const std::string& title) {
  const ResultStatistics& all = g.all();
  const std::string heading = title.empty() ? "Campaign summary" : title;
  draw->AddText(fonts.title, fonts.title->FontSize, ImVec2(kMargin, 12), kTextInk, heading.c_str());
  std::string line = format("%d trial%s, %d success%s", all.trials, all.trials == 1 ? "" : "s", all.successes,
                            all.successes == 1 ? "" : "es");
  if (all.trials) line += format(" (%.0f%%)", 100 * all.successRate());
  std::string engine_list;
  for (const auto& e : g.engines) engine_list += (engine_list.empty() ? "" : ", ") + e;
  line += "   engine: " + (engine_list.empty() ? std::string("n/a") : engine_list);
  draw->AddText(fonts.regular, fonts.regular->FontSize, ImVec2(kMargin, 42), kTextInk, line.c_str());
  float cx = kMargin;
  for (const auto& [outcome, count] : all.outcomes) {
    const std::string chip = format("%s %d", withSpaces(outcome).c_str(), count);
    const float w = fonts.small->CalcTextSizeA(fonts.small->FontSize, FLT_MAX, 0, chip.c_str()).x + 16;
    draw->AddRectFilled(ImVec2(cx, 68), ImVec2(cx + w, 90), colourU32(outcomeColour(parseOutcome(outcome))), 4);
    draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(cx + 8, 72), IM_COL32(255, 255, 255, 255), chip.c_str());
    cx += w + 8;
  }
}

// Column heads (a support mode spans its cases) and row labels.
void drawTableHeads(ImDrawList* draw, const GuiFonts& fonts, const SummaryGrid& g) {
  const float head_y = kHeaderH;
  for (int j = 0; j < g.ncol(); ++j) {
    const PixelRect r = cellRect(0, j);
    if (j == 0 || g.cols[j - 1].first != g.cols[j].first) {
      int span = 1;
      while (j + span < g.ncol() && g.cols[j + span].first == g.cols[j].first) ++span;
      const float xa = float(r.x), xb = float(r.x + span * kCellW);
      drawTextCentred(draw, fonts.bold, ImVec2(0.5f * (xa + xb), head_y), kTextInk, format("support %d", g.cols[j].first));
      draw->AddLine(ImVec2(xa + 4, head_y + 20), ImVec2(xb - 4, head_y + 20), IM_COL32(150, 153, 160, 255));
    }
    drawTextCentred(draw, fonts.regular, ImVec2(r.x + 0.5f * kCellW, head_y + 24), kTextInk,
                    format("case %d", g.cols[j].second));
  }
  const PixelRect tr = cellRect(0, g.ncol());
  drawTextCentred(draw, fonts.bold, ImVec2(tr.x + 0.5f * kCellW, head_y + 12), kTextInk, "all");
  for (int i = 0; i <= g.nrow(); ++i) {
    const PixelRect r = cellRect(i, 0);
    const std::string label = i < g.nrow() ? g.rows[i] : "all objects";
    draw->AddText(i < g.nrow() ? fonts.regular : fonts.bold, fonts.regular->FontSize,
                  ImVec2(float(kMargin + 4), r.y + 0.5f * kCellH - 0.5f * fonts.regular->FontSize), kTextInk, label.c_str());
  }
}

// The success colour scale and what the numbers are, under the table.
void drawSummaryLegend(ImDrawList* draw, const GuiFonts& fonts, const SummaryGrid& g, int width) {
  const float ly = float(cellRect(g.nrow() + 1, 0).y + 16);
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin, ly), kTextInk, "success rate");
  for (int k = 0; k < 200; ++k)
    draw->AddRectFilled(ImVec2(kMargin + 90 + k, ly), ImVec2(kMargin + 91 + k, ly + 14), colourU32(rateColour(k / 199.0)));
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin + 90, ly + 16), kTextInk, "0%");
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin + 268, ly + 16), kTextInk, "100%");
  const char* explain = fonts.label(
      "Cells: successes / trials and the success rate; over the successful grasps, at the end of closing "
      "(\"closing\", what the paper measures) and after the lift and hold (\"hold\"): mean ε (Ferrari–Canny, L1), "
      "QF = √(mean 1/f²) and QT = √(mean 1/t²), lower is better (f, t: force- and torque-space depth; "
      "docs/quality.md). Framed cells are totals.",
      "Cells: successes / trials and the success rate; over the successful grasps, at the end of closing "
      "(\"closing\", what the paper measures) and after the lift and hold (\"hold\"): mean eps (Ferrari-Canny, L1), "
      "QF = sqrt(mean 1/f^2) and QT = sqrt(mean 1/t^2), lower is better (f, t: force- and torque-space depth; "
      "docs/quality.md). Framed cells are totals.");
  draw->AddText(fonts.small, fonts.small->FontSize, ImVec2(kMargin, ly + 36), kMutedInk, explain, nullptr,
                float(width - 2 * kMargin));
}

void drawSummary(const GuiFonts& fonts, const SummaryGrid& g, const std::string& title, int width, int height) {
  beginPanel(fonts, "", "summary", PixelRect{0, 0, width, height});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  drawSummaryHeader(draw, fonts, g, title);
  if (g.all().trials == 0) {
    drawTextCentred(draw, fonts.bold, ImVec2(0.5f * width, 0.5f * height), kMutedInk, "no results yet", true);
  } else {
    drawTableHeads(draw, fonts, g);
    for (int i = 0; i <= g.nrow(); ++i)
      for (int j = 0; j <= g.ncol(); ++j)
        drawCell(draw, fonts, cellRect(i, j), g.stats[i][j], i == g.nrow() || j == g.ncol());
    drawSummaryLegend(draw, fonts, g, width);
  }
  endPanel();
}

}  // namespace

CampaignSummary buildCampaignSummary(const std::vector<TrialResult>& results, const std::string& title) {
  const SummaryGrid grid = groupResults(results);
  const int table_w = kLabelW + (grid.ncol() + 1) * kCellW, table_h = kColumnHeadH + (grid.nrow() + 1) * kCellH;
  const int width = std::clamp(2 * kMargin + table_w, 900, 16000);
  const int height = std::clamp(kHeaderH + table_h + kLegendH + 2 * kMargin, 400, 16000);
  CampaignSummary out;
  out.cells = summaryCells(grid);
  OffscreenGui gui(width, height);
  out.image = gui.draw([&] { drawSummary(gui.fonts(), grid, title, width, height); });
  return out;
}

render::ImageRGB8 composeCampaignSummary(const std::vector<TrialResult>& results, const std::string& title) {
  return buildCampaignSummary(results, title).image;
}

}  // namespace graspsim::report

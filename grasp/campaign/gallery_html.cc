// index.html: a static gallery of the trials' report images that opens without a server.
#include <filesystem>
#include <sstream>

#include "core/io/durable_files.h"
#include "grasp/campaign/summary_tables.h"
#include "grasp/results/metric_text.h"

namespace graspsim {

namespace {

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return o;
}

// The trial's report image as a thumbnail linking to the full picture (`id` already escaped).
std::string reportThumb(const std::string& id) {
  return "<a href=\"reports/" + id + ".png\"><img class=\"thumb\" src=\"reports/" + id + ".png\" alt=\"\"></a>";
}

// With several engines: each trial the engines disagree on, its reports in one row.
void writeDisagreements(const EngineComparison& c, std::ostream& h) {
  const auto disagree = c.disagreements();
  h << "<h2>Engines disagree</h2>\n<p>" << disagree.size() << " of " << c.trials.size()
    << " trials succeeded on some engines and failed on others; <a href=\"summary.md\">summary.md</a> has the "
       "agreement per pair.</p>\n";
  if (disagree.empty()) return;
  h << "<table><tr><th>trial</th>";
  for (const std::string& engine : c.engines) h << "<th>" << html(engine) << "</th>";
  h << "</tr>\n";
  for (const CrossEngineTrial* t : disagree) {
    h << "<tr><td>" << html(t->label) << "</td>";
    for (const std::string& engine : c.engines) {
      const auto run = t->runs.find(engine);
      if (run == t->runs.end()) {
        h << "<td>–</td>";
        continue;
      }
      const TrialResult& r = *run->second;
      h << "<td class=\"" << (r.succeeded() ? "success" : "fail") << "\">" << outcomeName(r.outcome) << "<br>"
        << reportThumb(html(r.trial)) << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n<h2>All trials</h2>\n";
}

void writeHead(const SummaryTables& t, std::ostream& h) {
  h << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>graspsim campaign</title><style>"
    << "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px}"
    << "img.thumb{width:320px}.success{background:#dfd}.fail{background:#fdd}</style></head><body>\n"
    << "<h1>graspsim campaign</h1>\n<p>" << t.results.size() << " trials; <a href=\"summary.md\">summary.md</a>, "
    << "<a href=\"summary.json\">summary.json</a>, <a href=\"results.jsonl\">results.jsonl</a></p>\n"
    << "<p><img src=\"summary.png\" style=\"max-width:100%\" alt=\"campaign summary\"></p>\n";
  if (!t.engines.engines.empty()) writeDisagreements(t.engines, h);
  h << "<table><tr><th>trial</th><th>outcome</th>"
    << "<th>f2D</th><th>force closure</th><th>&epsilon;</th><th>f</th><th>t</th><th>report</th></tr>\n";
}

void writeRow(const TrialResult& r, std::ostream& h) {
  const std::string id = html(r.trial);
  const std::string closure = r.quality ? (r.quality->force_closure ? "yes" : "no") : "–";
  h << "<tr class=\"" << (r.succeeded() ? "success" : "fail") << "\"><td>" << id << "</td><td>" << outcomeName(r.outcome)
    << "<br><small>" << html(r.detail) << "</small></td><td>" << metricText(r.f2d) << "</td><td>" << closure << "</td><td>"
    << metricText(qualityValue(r, &QualityRecord::epsilon)) << "</td><td>" << metricText(qualityValue(r, &QualityRecord::f))
    << "</td><td>" << metricText(qualityValue(r, &QualityRecord::t)) << "</td><td>" << reportThumb(id) << "</td></tr>\n";
}

}  // namespace

void writeGalleryHtml(const SummaryTables& t, const std::string& dir) {
  std::ostringstream h;
  writeHead(t, h);
  for (const TrialResult& r : t.results) writeRow(r, h);
  h << "</table></body></html>\n";
  writeFileAtomically((std::filesystem::path(dir) / "index.html").string(), h.str());
}

}  // namespace graspsim

// summary.json, summary.md, summary.png and index.html, rebuilt from results.jsonl alone.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "grasp/campaign/campaign.h"
#include "grasp/campaign/result_store.h"
#include "grasp/quality/aggregate.h"
#include "render/png_io.h"
#include "render/report/campaign_summary.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

double num(const json& j, const char* a, const char* b) {
  if (!j.contains(a) || !j[a].is_object() || !j[a].contains(b) || !j[a][b].is_number()) return NAN;
  return j[a][b].get<double>();
}

std::string fmt(double v, int digits = 3) {
  if (std::isnan(v)) return "–";
  if (std::isinf(v)) return "inf";
  std::ostringstream o;
  o.precision(digits);
  o << v;
  return o.str();
}

}  // namespace

json summarizeTrials(const std::vector<const json*>& rows_in) {
  // In trial-id order: results.jsonl is in finishing order, which depends on the workers, and the
  // sums below are not associative in floating point.
  std::vector<const json*> rows = rows_in;
  std::stable_sort(rows.begin(), rows.end(),
                   [](const json* a, const json* b) { return a->value("trial", "") < b->value("trial", ""); });
  int n = 0, k = 0;
  std::vector<double> fs_, ts;
  double eps_sum = 0;
  int eps_n = 0;
  std::map<std::string, int> outcomes;
  for (const json* r : rows) {
    ++n;
    const std::string outcome = r->value("outcome", "?");
    ++outcomes[outcome];
    if (outcome != "success") continue;
    ++k;
    const double f = num(*r, "metrics", "f"), t = num(*r, "metrics", "t"), e = num(*r, "metrics", "epsilon");
    if (!std::isnan(f)) fs_.push_back(f);
    if (!std::isnan(t)) ts.push_back(t);
    if (!std::isnan(e)) eps_sum += e, ++eps_n;
  }
  const auto q = grasp::aggregateQuality(fs_, ts);
  const auto zeros = [](const std::vector<double>& v) { return static_cast<int>(std::count(v.begin(), v.end(), 0.0)); };
  return {{"trials", n}, {"successes", k}, {"QF", q.qf}, {"QT", q.qt}, {"f_zero", zeros(fs_)}, {"t_zero", zeros(ts)},
          {"mean_epsilon", eps_n ? eps_sum / eps_n : NAN}, {"outcomes", outcomes}};
}

namespace {

std::string html(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '"' ? "&quot;" : std::string(1, c);
  return o;
}

}  // namespace

void writeCampaignSummary(const std::string& dir) {
  const std::vector<json> results = readResults(dir);
  std::map<int, std::vector<const json*>> by_case;
  std::map<std::pair<std::string, int>, std::map<int, const json*>> by_object;
  std::map<std::string, int> outcomes;
  for (const json& r : results) {
    by_case[r.value("case", 0)].push_back(&r);
    by_object[{r.value("object", "?"), r.value("support", 0)}][r.value("case", 0)] = &r;
    ++outcomes[r.value("outcome", "?")];
  }
  json summary{{"trials", results.size()}, {"outcomes", outcomes}, {"cases", json::object()}, {"objects", json::array()}};
  for (const auto& [c, rows] : by_case) summary["cases"][std::to_string(c)] = summarizeTrials(rows);
  for (const auto& [key, cases] : by_object) {
    json o{{"object", key.first}, {"support", key.second}, {"cases", json::object()}};
    for (const auto& [c, r] : cases)
      o["cases"][std::to_string(c)] = {{"outcome", r->value("outcome", "?")}, {"f", num(*r, "metrics", "f")},
                                       {"t", num(*r, "metrics", "t")}, {"epsilon", num(*r, "metrics", "epsilon")},
                                       {"trial", r->value("trial", "")}};
    summary["objects"].push_back(o);
  }
  writeFileAtomically((fs::path(dir) / "summary.json").string(), summary.dump(2) + "\n");

  // summary.md, shaped like the seed's results: per case K of N, QF, QT; then per object/mode.
  std::ostringstream md;
  md << "# Campaign summary\n\n" << results.size() << " trials. QF = sqrt(mean f^-2), QT = sqrt(mean t^-2) over the K "
     << "successful grasps (lower is better); definitions in docs/quality.md.\n\n";
  md << "| case | successes K of N | QF | QT | mean epsilon |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& [c, s] : summary["cases"].items())
    md << "| " << c << " | " << s["successes"].get<int>() << " of " << s["trials"].get<int>() << " | "
       << fmt(s["QF"].is_number() ? s["QF"].get<double>() : NAN) << " | " << fmt(s["QT"].is_number() ? s["QT"].get<double>() : NAN)
       << " | " << fmt(s["mean_epsilon"].is_number() ? s["mean_epsilon"].get<double>() : NAN) << " |\n";
  for (const auto& [c, s] : summary["cases"].items()) {
    const int fz = s.value("f_zero", 0), tz = s.value("t_zero", 0);
    if (fz || tz)
      md << "\nCase " << c << ": " << fz << " successful grasp(s) with f = 0 and " << tz
         << " with t = 0: held against gravity, but their contacts cannot resist every force (or torque) "
            "direction, e.g. all fingers below a ball's equator, so f (t) is 0 and QF (QT) infinite by "
            "definition (docs/quality.md).\n";
  }
  md << "\n## Outcomes\n\n| outcome | trials |\n| --- | --- |\n";
  for (const auto& [o, n] : outcomes) md << "| " << o << " | " << n << " |\n";
  md << "\n## Per object and support mode\n\n| object | support | ";
  std::vector<int> case_ids;
  for (const auto& [c, rows] : by_case) case_ids.push_back(c), md << "case " << c << " | ";
  md << "\n| --- | --- | ";
  for (size_t i = 0; i < case_ids.size(); ++i) md << "--- | ";
  md << "\n";
  for (const auto& [key, cases] : by_object) {
    md << "| " << key.first << " | " << key.second << " | ";
    for (int c : case_ids) {
      auto it = cases.find(c);
      if (it == cases.end()) {
        md << " | ";
        continue;
      }
      const json& r = *it->second;
      md << r.value("outcome", "?");
      if (r.value("outcome", "") == "success")
        md << " (f " << fmt(num(r, "metrics", "f")) << ", t " << fmt(num(r, "metrics", "t")) << ")";
      md << " | ";
    }
    md << "\n";
  }
  writeFileAtomically((fs::path(dir) / "summary.md").string(), md.str());

  // The campaign summary image and the static gallery.
  try {
    render::writePng((fs::path(dir) / "summary.png").string(), render::report::composeCampaignSummary(results));
  } catch (const std::exception&) {
    // The image is a convenience; the numbers above are the result.
  }
  std::ostringstream h;
  h << "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>graspsim campaign</title><style>"
    << "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:4px 8px}"
    << "img.thumb{width:320px}.success{background:#dfd}.fail{background:#fdd}</style></head><body>\n"
    << "<h1>graspsim campaign</h1>\n<p>" << results.size() << " trials; <a href=\"summary.md\">summary.md</a>, "
    << "<a href=\"summary.json\">summary.json</a>, <a href=\"results.jsonl\">results.jsonl</a></p>\n"
    << "<p><img src=\"summary.png\" style=\"max-width:100%\" alt=\"campaign summary\"></p>\n<table><tr><th>trial</th><th>outcome</th>"
    << "<th>f2D</th><th>force closure</th><th>&epsilon;</th><th>f</th><th>t</th><th>report</th></tr>\n";
  for (const json& r : results) {
    const std::string id = r.value("trial", "");
    const bool ok = r.value("outcome", "") == "success";
    h << "<tr class=\"" << (ok ? "success" : "fail") << "\"><td>" << html(id) << "</td><td>" << html(r.value("outcome", "?"))
      << "<br><small>" << html(r.value("detail", "")) << "</small></td><td>" << fmt(num(r, "metrics", "f2d")) << "</td><td>"
      << (r.contains("metrics") && r["metrics"].contains("force_closure") ? (r["metrics"]["force_closure"].get<bool>() ? "yes" : "no") : "–")
      << "</td><td>" << fmt(num(r, "metrics", "epsilon")) << "</td><td>" << fmt(num(r, "metrics", "f")) << "</td><td>"
      << fmt(num(r, "metrics", "t")) << "</td><td><a href=\"reports/" << html(id) << ".png\"><img class=\"thumb\" src=\"reports/"
      << html(id) << ".png\" alt=\"\"></a></td></tr>\n";
  }
  h << "</table></body></html>\n";
  writeFileAtomically((fs::path(dir) / "index.html").string(), h.str());
}

}  // namespace graspsim

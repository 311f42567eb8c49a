// Reading results: a trial's result.json and a campaign's results.jsonl through the library's one
// reader of each (grasp/results/), with its aggregates (K of N, QF, QT, mean epsilon).
#include <fstream>

#include <pybind11/stl.h>

#include "grasp/results/result_json.h"
#include "grasp/results/result_statistics.h"
#include "grasp/results/results_file.h"
#include "python/src/bindings.h"

namespace graspsim::python {

namespace {

py::dict campaignResults(const ResultsFile& file) {
  py::list results;
  for (const TrialResult& r : file.results) results.append(toPython(resultToJson(r)));
  py::dict out;
  out["results"] = results;
  out["torn_last_line"] = file.torn_last_line;
  return out;
}

py::object readResult(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceLoc{path, 0}, "cannot open result file");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw InputError(SourceLoc{path, 0}, "not valid JSON");
  return toPython(resultToJson(resultFromJson(j, path)));
}

py::dict qualityStatistics(const QualityStatistics& q) {
  py::dict d;
  d["qf"] = q.qf;
  d["qt"] = q.qt;
  d["mean_epsilon"] = q.mean_epsilon;
  d["f_zero"] = q.f_zero;
  d["t_zero"] = q.t_zero;
  return d;
}

// K of N and the quality aggregates of results given as dicts (each read by the one result reader).
py::dict statistics(const py::list& results) {
  std::vector<TrialResult> typed;
  for (size_t k = 0; k < results.size(); ++k)
    typed.push_back(resultFromJson(fromPython(results[k]), "results[" + std::to_string(k) + "]"));
  const ResultStatistics s = summarizeResults(typed);
  py::dict d;
  d["trials"] = s.trials;
  d["successes"] = s.successes;
  d["success_rate"] = s.successRate();
  d["outcomes"] = s.outcomes;
  d["end_of_closing"] = qualityStatistics(s.at_closing);
  d["after_hold"] = qualityStatistics(s.afterHold());
  return d;
}

}  // namespace

void bindResults(py::module_& m) {
  m.def("read_result", &readResult, py::arg("path"),
        "A trial's result.json (docs/results-format.md) as a dict; InputError names the file and field of a bad one");
  m.def("read_campaign_results", [](const std::string& dir) { return campaignResults(readCampaignResults(dir)); },
        py::arg("dir"),
        "A campaign directory's results.jsonl: {'results': [dict, ...] in finishing order, 'torn_last_line': note or ''}");
  m.def("result_statistics", &statistics, py::arg("results"),
        "trials (N), successes (K), success_rate, outcomes, and QF, QT, mean epsilon at the end of closing and after "
        "the hold over the successes (docs/quality.md), as the campaign summary computes them");
}

}  // namespace graspsim::python

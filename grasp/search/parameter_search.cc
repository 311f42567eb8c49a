#include "grasp/search/parameter_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "core/common/error.h"
#include "core/common/math.h"
#include "core/common/portable_random.h"
#include "core/io/config_file.h"
#include "core/io/durable_files.h"
#include "core/io/strict_json.h"
#include "grasp/campaign/campaign.h"
#include "grasp/results/metric_text.h"
#include "grasp/results/result_statistics.h"
#include "grasp/results/results_file.h"
#include "grasp/control/control_json.h"
#include "grasp/search/evaluation_threads.h"

namespace graspsim {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& where, const std::string& what) { throw InputError(SourceLoc{where, 0}, what); }

// Parameters live in the unit cube u in [0, 1]; a log parameter spans three decades of its range
// above lo: v = lo + (hi - lo) (1000^u - 1) / 999.
constexpr double kLogSpan = 1000.0;
double toValue(const SearchParameter& p, double u) {
  const double s = p.log ? (std::pow(kLogSpan, u) - 1) / (kLogSpan - 1) : u;
  return p.lo + (p.hi - p.lo) * s;
}
double toUnit(const SearchParameter& p, double v) {
  const double s = (v - p.lo) / (p.hi - p.lo);
  return p.log ? std::log1p(s * (kLogSpan - 1)) / std::log(kLogSpan) : s;
}

// Keeps u in [0, 1] by reflection at the bounds (a perturbation never sticks to a bound).
double reflect(double u) {
  u = std::fmod(std::fabs(u), 2.0);
  return u > 1 ? 2 - u : u;
}

// QF and QT are infinite when a success has f = 0 (docs/quality.md); JSON has no infinity, so the
// search log writes "inf" and reads it back as such (null stays NaN: no successes).
json scoreJson(double v) { return std::isnan(v) ? json(nullptr) : std::isinf(v) ? json(v > 0 ? "inf" : "-inf") : json(v); }

double numberOr(const json& j, const char* key, double fallback) {
  if (!j.contains(key)) return fallback;
  if (j[key].is_number()) return j[key].get<double>();
  if (j[key] == "inf") return INFINITY;
  if (j[key] == "-inf") return -INFINITY;
  return fallback;
}

bool worseOrNan(double a, double b) {  // a > b with NaN as +inf
  if (std::isnan(a)) return !std::isnan(b);
  if (std::isnan(b)) return false;
  return a > b;
}

std::string evalName(int index) {
  std::ostringstream o;
  o << "e" << std::setw(3) << std::setfill('0') << index;
  return o.str();
}

}  // namespace

SearchConfig defaultSearchConfig() {
  SearchConfig s;
  s.campaign.engines = {"ode"};
  s.campaign.write_reports = false;
  // Evaluations are scored, not watched: ~7 MB of recording a trial would fill a disk over a
  // long search (the default's 480 trials: 3.4 GB). Rerun the best set as a campaign to see it.
  s.campaign.write_recordings = false;
  s.parameters = {{"b1", 0, 2, true}, {"b2", 0, 2, true}, {"b3", 0, 2, true}};
  s.start = {json{{"b1", 0.0}, {"b2", 0.0}, {"b3", 0.0}}, json{{"b1", 0.0}, {"b2", 1.0}, {"b3", 0.0}}};
  return s;
}

json searchToJson(const SearchConfig& s) {
  json params = json::array();
  for (const auto& p : s.parameters) params.push_back({{"name", p.name}, {"lo", p.lo}, {"hi", p.hi}, {"log", p.log}});
  json campaign = campaignToJson(s.campaign);
  campaign.erase("cases");
  return {{"name", s.name},       {"campaign", campaign},       {"parameters", params}, {"start", s.start},
          {"random_starts", s.random_starts}, {"iterations", s.iterations}, {"step", s.step},
          {"step_decay", s.step_decay}, {"seed", s.seed}};
}

void validateSearch(const SearchConfig& s, const std::string& where) {
  if (s.parameters.empty()) bad(where, "parameters: at least one is needed");
  std::set<std::string> names;
  for (const auto& p : s.parameters) {
    TactileControlParams probe;
    controlParam(probe, p.name, where + " parameters");  // throws for unknown names
    if (!names.insert(p.name).second) bad(where, "parameters: '" + p.name + "' appears twice");
    if (!(std::isfinite(p.lo) && std::isfinite(p.hi) && p.lo < p.hi)) bad(where, "parameters." + p.name + ": need finite lo < hi");
    // The controller's constraints on each field are intervals: both ends valid, all between are.
    for (double v : {p.lo, p.hi}) {
      TactileControlParams at_bound;
      controlParam(at_bound, p.name, where) = v;
      try {
        at_bound.validate();
      } catch (const InputError& e) {
        bad(where, "parameters." + p.name + ": the range [lo, hi] leaves what the controller accepts (" + e.what() + ")");
      }
    }
  }
  for (size_t i = 0; i < s.start.size(); ++i) {
    const std::string at = "start[" + std::to_string(i) + "]";
    if (!s.start[i].is_object()) bad(where, at + ": expected an object of parameter values");
    for (const auto& [key, value] : s.start[i].items()) {
      auto it = std::find_if(s.parameters.begin(), s.parameters.end(), [&](const SearchParameter& p) { return p.name == key; });
      if (it == s.parameters.end()) bad(where, at + "." + key + ": not a searched parameter");
      if (!value.is_number()) bad(where, at + "." + key + ": expected a number");
      const double v = value.get<double>();
      if (!(v >= it->lo && v <= it->hi)) bad(where, at + "." + key + ": outside [lo, hi] of the parameter");
    }
  }
  if (s.start.empty() && s.random_starts < 1) bad(where, "no initial sets: give start sets or random_starts >= 1");
  if (s.random_starts < 0 || s.random_starts > 1000) bad(where, "random_starts: must be in 0..1000");
  if (s.iterations < 0 || s.iterations > 1000) bad(where, "iterations: must be in 0..1000");
  if (!(std::isfinite(s.step) && s.step > 0 && s.step <= 1)) bad(where, "step: must be in (0, 1]");
  if (!(std::isfinite(s.step_decay) && s.step_decay > 0 && s.step_decay <= 1)) bad(where, "step_decay: must be in (0, 1]");
  validateCampaign(s.campaign, FieldPath(where, "campaign"));
}

namespace {
// `campaign`: a campaign file's fields over the search's defaults, every evaluation being case 0.
CampaignConfig readSearchCampaign(FieldReader r, CampaignConfig defaults) {
  if (r.has("cases")) r.error("cases", "not used by a search (every evaluation is case 0)");
  defaults.cases = {0};
  return readCampaign(r, defaults);
}

std::vector<SearchParameter> readParameters(FieldReader& r) {
  std::vector<SearchParameter> out;
  for (FieldReader& p : r.objects("parameters")) {
    out.push_back({p.string("name"), p.number("lo"), p.number("hi"), p.boolean("log", false)});
    p.finish();
  }
  return out;
}
}  // namespace

SearchConfig searchFromJson(const json& j, const std::string& where) {
  FieldReader r(j, where);
  SearchConfig s = defaultSearchConfig();
  s.name = r.string("name", s.name);
  if (r.has("campaign")) s.campaign = readSearchCampaign(r.object("campaign"), s.campaign);
  if (r.has("parameters")) {
    s.parameters = readParameters(r);
    if (!r.has("start")) {  // the default start sets only make sense for b1 b2 b3
      s.start.clear();
      if (!r.has("random_starts")) s.random_starts = 4;
    }
  }
  // Start sets are kept as given: validateSearch checks them against the parameters.
  if (r.has("start")) {
    s.start.clear();
    for (FieldReader& set : r.objects("start")) s.start.push_back(set.value());
  }
  s.random_starts = r.integer("random_starts", s.random_starts);
  s.iterations = r.integer("iterations", s.iterations);
  s.seed = r.integer("seed", s.seed);
  s.step = r.number("step", s.step);
  s.step_decay = r.number("step_decay", s.step_decay);
  r.finish();
  validateSearch(s, where);
  return s;
}

SearchConfig loadSearch(const std::string& path) { return searchFromJson(readConfigFile(path, "search file"), path); }

json Evaluation::toJson() const {
  return {{"evaluation", evalName(index)}, {"index", index},       {"iteration", iteration}, {"set", set},
          {"params", params},              {"trials", trials},     {"successes", successes}, {"QF", scoreJson(qf)},
          {"QT", scoreJson(qt)},                 {"mean_epsilon", scoreJson(mean_epsilon)},              {"accepted", accepted}};
}

bool betterThan(const Evaluation& a, const Evaluation& b) {
  if (a.successes != b.successes) return a.successes > b.successes;
  if (worseOrNan(b.qt, a.qt)) return true;
  if (worseOrNan(a.qt, b.qt)) return false;
  return worseOrNan(b.qf, a.qf);
}

namespace {

class SearchRun {
 public:
  SearchRun(const SearchConfig& c, std::string asset_dir, std::string out_dir, const SearchOptions& o)
      : c_(c), asset_dir_(std::move(asset_dir)), dir_(std::move(out_dir)), o_(o), rng_(c.seed) {}

  SearchOutcome run() {
    begin();
    // Initial population: the start sets, then random ones (all drawn before any perturbation, so
    // the sequence of draws does not depend on results).
    std::vector<std::vector<double>> population;  // each set in the unit cube
    std::vector<json> start_params;                // and its exact values (start sets as given)
    for (const json& s : c_.start) {
      std::vector<double> u;
      json values = json::object();
      for (const auto& p : c_.parameters) {
        const double v = s.contains(p.name) ? s[p.name].get<double>() : baseValue(p);
        u.push_back(toUnit(p, v));
        values[p.name] = v;
      }
      population.push_back(u);
      start_params.push_back(values);
    }
    for (int k = 0; k < c_.random_starts; ++k) {
      std::vector<double> u;
      for (size_t i = 0; i < c_.parameters.size(); ++i) u.push_back(rng_.uniform());
      population.push_back(u);
      start_params.push_back(paramsJson(u));
    }
    total_ = static_cast<int>(population.size()) * (1 + c_.iterations);
    // Every batch's sets are evaluated at once: their campaigns do not depend on each other's
    // results, only on earlier iterations' (and the draws below never depend on results).
    std::vector<int> best(population.size());
    std::vector<Evaluation> starts;
    for (size_t s = 0; s < population.size(); ++s) starts.push_back(pending(start_params[s], 0, static_cast<int>(s), starts.size()));
    runBatch(starts, [&](const Evaluation& e) {
      best[e.set] = settle(e);
    });
    double sigma = c_.step;
    for (int it = 1; it <= c_.iterations; ++it, sigma *= c_.step_decay) {
      std::vector<std::vector<double>> proposed = population;
      std::vector<Evaluation> batch;
      for (size_t s = 0; s < population.size(); ++s) {
        for (double& x : proposed[s]) x = reflect(x + sigma * rng_.normal());
        batch.push_back(pending(paramsJson(proposed[s]), it, static_cast<int>(s), batch.size()));
      }
      runBatch(batch, [&](Evaluation e) {
        e.accepted = betterThan(e, out_.evaluations[best[e.set]]);
        const int index = settle(e);
        if (!e.accepted) return;
        best[e.set] = index;
        population[e.set] = proposed[e.set];
      });
    }
    out_.best_of_set = best;
    out_.best = best.empty() ? -1 : best[0];
    for (int b : best)
      if (betterThan(out_.evaluations[b], out_.evaluations[out_.best])) out_.best = b;
    writeReport();
    return out_;
  }

 private:
  double baseValue(const SearchParameter& p) {
    TactileControlParams base;
    controlParamsFromJson(c_.campaign.control, base, "search campaign control");
    const double v = controlParam(base, p.name, "search");
    return std::min(p.hi, std::max(p.lo, v));
  }

  json paramsJson(const std::vector<double>& u) const {
    json j = json::object();
    for (size_t i = 0; i < c_.parameters.size(); ++i) j[c_.parameters[i].name] = toValue(c_.parameters[i], u[i]);
    return j;
  }

  void begin() {
    const fs::path manifest = fs::path(dir_) / "search.json";
    const json mine = searchToJson(c_);
    if (fs::exists(manifest)) {
      if (!o_.resume) bad(dir_, "holds a search already; give --resume to continue it, or another --out");
      json old;
      try {
        old = readConfigFile(manifest.string());
      } catch (const InputError&) {
        bad(manifest.string(), "corrupt search manifest; cannot resume");
      }
      if (old != mine) bad(manifest.string(), "is a different search (settings differ); cannot resume");
      for (const json& line : readJsonLines((fs::path(dir_) / "search.jsonl").string()).items) logged_[line.value("index", -1)] = line;
    } else {
      fs::create_directories(dir_);
      writeFileAtomically(manifest.string(), mine.dump(2) + "\n");
    }
    t0_ = std::chrono::steady_clock::now();
  }

  // The evaluation of `params` that will be the `position`-th of its batch, not yet scored.
  Evaluation pending(const json& params, int iteration, int set, size_t position) const {
    Evaluation e;
    e.index = static_cast<int>(out_.evaluations.size() + position);
    e.iteration = iteration;
    e.set = set;
    e.params = params;
    e.accepted = iteration == 0;
    return e;
  }

  // Scores every evaluation of the batch: from search.jsonl when a resumed search logged it, else
  // by its campaign, up to --jobs campaigns at once. `settle` sees them in index order, each as
  // soon as it and those before it are scored (on whichever thread finished last), so the log and
  // the progress lines are those of a one-at-a-time search.
  void runBatch(std::vector<Evaluation>& batch, const std::function<void(const Evaluation&)>& settle) {
    std::vector<char> scored(batch.size(), 0);
    std::vector<size_t> todo;
    for (size_t k = 0; k < batch.size(); ++k) {
      scored[k] = scoreFromLog(batch[k]);
      if (!scored[k]) todo.push_back(k);
    }
    std::mutex mutex;  // scored, next_to_settle, settle's state
    size_t next_to_settle = 0;
    auto settleReady = [&] {
      for (; next_to_settle < batch.size() && scored[next_to_settle]; ++next_to_settle) settle(batch[next_to_settle]);
    };
    settleReady();
    if (todo.empty()) return;
    // Campaigns side by side, each with its share of the workers: a few-trial campaign alone leaves
    // workers idle at its end and pays its workers' start every time. With one worker each, an
    // evaluation runs in its thread's kept worker (evaluation_threads.h).
    if (!threads_) threads_ = std::make_unique<EvaluationThreads>(std::min<int>(o_.jobs, static_cast<int>(batch.size())), asset_dir_);
    const int at_once = std::min<int>(threads_->size(), static_cast<int>(todo.size()));
    const int jobs_each = std::max(1, o_.jobs / at_once);
    threads_->run(todo.size(), at_once, [&](size_t t, TrialWorker& worker) {
      scoreByCampaign(batch[todo[t]], jobs_each, jobs_each == 1 ? &worker : nullptr);
      const std::lock_guard<std::mutex> lock(mutex);
      scored[todo[t]] = 1;
      settleReady();
    });
  }

  // Takes the scores a resumed search logged for this evaluation; false when it has none.
  bool scoreFromLog(Evaluation& e) {
    auto logged = logged_.find(e.index);
    if (logged == logged_.end()) return false;
    if (logged->second.value("params", json()) != e.params)
      bad(dir_ + "/search.jsonl", evalName(e.index) + " was evaluated with other parameters; cannot resume");
    e.trials = logged->second.value("trials", 0);
    e.successes = logged->second.value("successes", 0);
    e.qf = numberOr(logged->second, "QF", NAN);
    e.qt = numberOr(logged->second, "QT", NAN);
    e.mean_epsilon = numberOr(logged->second, "mean_epsilon", NAN);
    resumed_ = true;
    return true;
  }

  // Runs the evaluation's campaign in evals/eNNN (continuing one that was in flight) and scores it.
  void scoreByCampaign(Evaluation& e, int jobs, TrialWorker* kept_worker) const {
    CampaignConfig cc = c_.campaign;
    cc.name = c_.name + "/" + evalName(e.index);
    cc.cases = {0};
    for (const auto& [key, value] : e.params.items()) cc.control[key] = value;
    CampaignOptions co;
    co.jobs = jobs;
    co.worker = kept_worker;
    co.resume = true;  // an evaluation that was in flight continues; the search's own check is in scoreFromLog
    co.progress = false;
    const std::string eval_dir = (fs::path(dir_) / "evals" / evalName(e.index)).string();
    runCampaign(cc, asset_dir_, eval_dir, co);
    const ResultStatistics s = summarizeResults(readCampaignResults(eval_dir).results);
    e.trials = s.trials;
    e.successes = s.successes;
    e.qf = s.qf;
    e.qt = s.qt;
    e.mean_epsilon = s.mean_epsilon;
  }

  // Files a scored evaluation (its index in out_.evaluations), logged with its acceptance decided.
  int settle(const Evaluation& e) {
    out_.evaluations.push_back(e);
    logEvaluation(e);
    return e.index;
  }

  void logEvaluation(const Evaluation& e) {
    if (!logged_.count(e.index)) appendJsonLine((fs::path(dir_) / "search.jsonl").string(), e.toJson());
    if (!o_.progress) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    const int done = e.index + 1;
    const double eta = resumed_ ? NAN : elapsed / done * (total_ - done);
    std::ostringstream line;
    line << "[" << done << "/" << total_ << "] " << evalName(e.index) << " iter " << e.iteration << " set " << e.set << ":";
    for (const auto& [k, v] : e.params.items()) line << " " << k << "=" << metricText(v.get<double>());
    line << "  " << e.successes << "/" << e.trials << " success, QF " << metricText(e.qf) << ", QT " << metricText(e.qt)
         << (e.iteration > 0 ? (e.accepted ? "  accepted" : "  kept parent") : "");
    if (!std::isnan(eta)) line << "  ETA " << static_cast<int>(eta / 60) << "m" << std::setw(2) << std::setfill('0') << static_cast<int>(eta) % 60 << "s";
    std::cerr << line.str() << std::endl;
  }

  void writeReport() {
    TactileControlParams best_params;
    controlParamsFromJson(c_.campaign.control, best_params, "search campaign control");
    const Evaluation& b = out_.evaluations[out_.best];
    controlParamsFromJson(b.params, best_params, "search");
    json best{{"evaluation", evalName(b.index)}, {"control", controlParamsToJson(best_params)}, {"result", b.toJson()},
              {"use", "as a campaign's \"control\" with \"cases\": [0]"}};
    writeFileAtomically((fs::path(dir_) / "best.json").string(), best.dump(2) + "\n");

    std::ostringstream md;
    md << "# Parameter search '" << c_.name << "'\n\n"
       << out_.evaluations.size() << " evaluations of " << b.trials << " trials each (engine " << enginesLabel(c_.campaign)
       << "; objects " << (c_.campaign.objects.empty() ? "all" : std::to_string(c_.campaign.objects.size()))
       << ", supports " << c_.campaign.supports.size() << ", seeds " << c_.campaign.seeds.size() << "). Score: successes, then lower QT, then lower QF"
       << " (docs/parameter-search.md).\n\n## Best\n\n`" << evalName(b.index) << "`: ";
    for (const auto& [k, v] : b.params.items()) md << k << " = " << metricText(v.get<double>(), 4) << ", ";
    md << b.successes << " of " << b.trials << " successes, QF " << metricText(b.qf) << ", QT " << metricText(b.qt) << ", mean ε "
       << metricText(b.mean_epsilon) << ". Full control parameters: best.json.\n\n## Every evaluation\n\n| eval | iter | set |";
    for (const auto& p : c_.parameters) md << " " << p.name << " |";
    md << " K of N | QF | QT | mean ε | kept |\n|---|---|---|";
    for (size_t i = 0; i < c_.parameters.size(); ++i) md << "---|";
    md << "---|---|---|---|---|\n";
    for (const Evaluation& e : out_.evaluations) {
      md << "| " << evalName(e.index) << " | " << e.iteration << " | " << e.set << " |";
      for (const auto& p : c_.parameters) md << " " << metricText(e.params[p.name].get<double>()) << " |";
      md << " " << e.successes << " of " << e.trials << " | " << metricText(e.qf) << " | " << metricText(e.qt) << " | "
         << metricText(e.mean_epsilon) << " | " << (e.accepted ? "yes" : "") << " |\n";
    }
    writeFileAtomically((fs::path(dir_) / "search.md").string(), md.str());
  }

  const SearchConfig& c_;
  std::string asset_dir_, dir_;
  SearchOptions o_;
  PortableRng rng_;
  SearchOutcome out_;
  std::map<int, json> logged_;
  int total_ = 0;
  bool resumed_ = false;
  std::chrono::steady_clock::time_point t0_;
  std::unique_ptr<EvaluationThreads> threads_;  // made at the first batch that runs a campaign
};

}  // namespace

SearchOutcome runSearch(const SearchConfig& config, const std::string& asset_dir, const std::string& out_dir,
                        const SearchOptions& options) {
  validateSearch(config, "search");
  if (options.jobs < 1 || options.jobs > 64) bad("--jobs", "must be in 1..64");
  // Unknown objects or engines are refused now, before search.json is written.
  CampaignConfig probe = config.campaign;
  probe.cases = {0};
  planTrials(probe, asset_dir);
  return SearchRun(config, asset_dir, out_dir, options).run();
}

}  // namespace graspsim

// graspsim search [SEARCH] --out DIR [--engine E] [--jobs N] [--resume] [--iterations K] [--seed S]:
// stochastic search over the tactile controller's parameters (grasp/search/parameter_search.h).
#include <iostream>
#include <optional>
#include <thread>

#include "core/common/error.h"
#include "grasp/search/parameter_search.h"
#include "app/commands.h"

namespace graspsim::cli {

namespace {
struct SearchCommandOptions {
  std::string file, out, engine;
  int jobs = 0;
  bool resume = false, quiet = false;
  std::optional<int> iterations;
  std::optional<uint64_t> seed;
  std::vector<std::string> objects;
};
}  // namespace

Runner addSearchCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "search", "Stochastic search over the tactile control parameters (default: b1, b2, b3 of the objective, "
                "from the seed's two cases and random sets, each improved by local search every iteration). Every "
                "parameter set is scored by a campaign over the objects x support modes: successes, then QT, then QF. "
                "Writes DIR/search.jsonl (a line per evaluation), evals/, search.md and best.json.");
  auto o = std::make_shared<SearchCommandOptions>();
  cmd->add_option("SEARCH", o->file, "Search file (JSON or YAML; docs/parameter-search.md); default: the whole "
                                     "database, 3 support modes, b1 b2 b3 in [0, 2], 4 start sets, 3 iterations");
  cmd->add_option("--out", o->out, "Search directory")->required();
  cmd->add_option("--engine", o->engine, "Override the engine: " + engineList());
  cmd->add_option("--objects", o->objects, "Override the objects searched over (database names)");
  cmd->add_option("--iterations", o->iterations, "Override the number of local-search iterations");
  cmd->add_option("--seed", o->seed, "Override the search seed (random start sets and perturbations)");
  cmd->add_option("--jobs", o->jobs, "Trial workers in all (default: all cores); up to this many evaluations run side by side, sharing them");
  cmd->add_flag("--resume", o->resume, "Continue the search in DIR where it stopped");
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  return [o]() {
    SearchConfig c = o->file.empty() ? defaultSearchConfig() : loadSearch(o->file);
    if (!o->engine.empty()) c.campaign.engines = {o->engine};
    if (!o->objects.empty()) c.campaign.objects = o->objects;
    if (o->iterations) c.iterations = *o->iterations;
    if (o->seed) c.seed = *o->seed;
    validateSearch(c, "graspsim search");
    SearchOptions opt;
    opt.jobs = o->jobs > 0 ? o->jobs : std::max(1u, std::thread::hardware_concurrency());
    opt.resume = o->resume;
    opt.progress = !o->quiet;
    try {  // objects and engine are checked against the database here, naming the search file
      CampaignConfig probe = c.campaign;
      probe.cases = {0};
      planTrials(probe, assetDir());
    } catch (const InputError& e) {
      if (o->file.empty()) throw;
      throw InputError(SourceLoc{o->file, 0}, std::string("campaign.") + e.what());
    }
    const SearchOutcome r = runSearch(c, assetDir(), o->out, opt);
    const Evaluation& b = r.evaluations[r.best];
    std::cout << "search '" << c.name << "' on " << enginesLabel(c.campaign) << ": " << r.evaluations.size()
              << " evaluations; best " << b.toJson()["evaluation"].get<std::string>() << " with";
    for (const auto& [k, v] : b.params.items()) std::cout << " " << k << " = " << v.get<double>();
    std::cout << ": " << b.successes << " of " << b.trials << " successes\nresults: " << o->out << "/search.md, "
              << o->out << "/best.json, " << o->out << "/search.jsonl\n";
    return 0;
  };
}

}  // namespace graspsim::cli

// graspsim run [CAMPAIGN] --out DIR [--engine E] [--jobs N] [--resume] [--trial-timeout S] [--shard I/N]: the
// experiment campaign, or one shard of it (grasp/campaign/campaign_shard.h; `graspsim merge` joins them).
#include <iostream>
#include <thread>

#include "grasp/campaign/campaign.h"
#include "app/commands.h"
#include "grasp/results/result_json.h"
#include "app/serve_support.h"

namespace graspsim::cli {

namespace {
struct RunOptions {
  std::string campaign, out, engine, shard;
  int jobs = 0;
  double trial_timeout = 0;  // [s] 0: the campaign's wall_timeout + 2 min
  bool resume = false, quiet = false;
  ServeFlags serve;
};
}  // namespace

Runner addRunCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run an experiment campaign: every object x support mode x control case "
                                        "(default: the bundled database, the seed's two cases). Writes manifest.json, "
                                        "results.jsonl (appended per trial), summary.json/.md/.png, reports/, "
                                        "recordings/ and index.html into DIR.");
  auto o = std::make_shared<RunOptions>();
  cmd->add_option("CAMPAIGN", o->campaign, "Campaign file (JSON, or YAML as .yaml/.yml; docs/campaign-format.md); default "
                                           "assets/campaigns/default.json");
  cmd->add_option("--out", o->out, "Campaign directory")->required();
  cmd->add_option("--engine", o->engine, "Override the campaign's engine(s) with one: " + engineList());
  cmd->add_option("--jobs", o->jobs, "Trials at once, each in a worker process of its own (default: all cores)");
  cmd->add_option("--trial-timeout", o->trial_timeout,
                  "Watchdog [s]: a trial still running after this long (planning, settling, rendering included) is "
                  "stopped and recorded as timeout (default: the trial's wall_timeout + 120)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", o->resume, "Continue a campaign in DIR: skip finished trials, re-run unfinished, crashed, "
                                       "timed-out and invalid ones");
  cmd->add_option("--shard", o->shard,
                  "Run only shard I of N (1 <= I <= N): the planned trials whose 0-based index k has k mod N = I-1; "
                  "`graspsim merge` joins the N shard directories (docs/campaign-format.md, \"Shards\")");
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  addServeOptions(cmd, o->serve, true);
  return [o]() {
    CampaignConfig c = loadCampaign(o->campaign.empty() ? assetDir() + "/campaigns/default.json" : o->campaign);
    if (!o->engine.empty()) c.engines = {o->engine};
    CampaignOptions opt;
    opt.jobs = o->jobs > 0 ? o->jobs : std::max(1u, std::thread::hardware_concurrency());
    opt.resume = o->resume;
    opt.trial_timeout = o->trial_timeout;
    opt.progress = !o->quiet;
    if (!o->shard.empty()) opt.shard = parseShard(o->shard);
    auto session = LiveSession::startIf(o->serve, o->out, viewer::ResultDirectory::Layout::Campaign);
    if (session) {
      viewer::LiveChannel& live = session->live();
      opt.on_trial_start = [&live](const std::string& id) { live.trialStarted(id); };
      opt.on_frame = [&live](const std::string& id, const RecordedFrame& f) { live.frame(id, f); };
      opt.on_trial_end = [&live](const TrialResult& r) { live.trialFinished(r.trial, resultToJson(r).dump()); };
    }
    const CampaignSummary s = runCampaign(c, assetDir(), o->out, opt);
    std::cout << "campaign '" << c.name << "'" << (opt.shard ? ", shard " + opt.shard->text() + "," : "") << " on "
              << enginesLabel(c) << ": " << s.successes << " successes in " << s.finished
              << " of " << s.planned << " trials\nresults: " << o->out << "/summary.md, " << o->out
              << "/results.jsonl\ngallery: " << o->out << "/index.html (open it in a browser)" << std::endl;
    if (session) session->serveUntilInterrupted("campaign");
    return s.finished == s.planned ? 0 : 1;
  };
}

}  // namespace graspsim::cli

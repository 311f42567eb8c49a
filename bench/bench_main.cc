// graspsim_bench: the benchmark suite (engine overhead vs raw Bullet/ODE, collision queries and
// approach verification, tactile update, trial throughput, parameter search, viewer server). Each group times warm-up + repeated
// runs and reports the median, min/max and IQR, plus a ratio measured in the same run.
//   graspsim_bench [--quick] [--out FILE] [--only GROUP] [--trial-objects all|A,B,...] [--trial-engines E,E]
// --out FILE writes FILE.json and FILE.md (Markdown table). docs/performance.md has the results.
#include <fcl/config.h>
#include <sched.h>
#include <sys/utsname.h>

#include <Eigen/Core>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "bench/baselines/raw_boxes.h"
#include "bench/bench_common.h"
#include "bench/bench_hand.h"
#include "core/io/durable_files.h"

namespace graspsim::bench {
namespace {

nlohmann::json machineInfo() {
  nlohmann::json m;
  utsname u{};
  if (uname(&u) == 0)
    m["uname"] = std::string(u.sysname) + " " + u.nodename + " " + u.release + " " + u.version + " " + u.machine;
  m["nproc_online"] = std::thread::hardware_concurrency();
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) m["nproc_affinity"] = CPU_COUNT(&set);
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);) {
    if (line.rfind("model name", 0) == 0) {
      m["cpu"] = line.substr(line.find(':') + 2);
      break;
    }
  }
  m["compiler"] = std::string("gcc/clang ") + __VERSION__;
#ifdef GRASPSIM_BENCH_FLAGS
  m["cxx_flags"] = GRASPSIM_BENCH_FLAGS;
#endif
#ifdef NDEBUG
  m["ndebug"] = true;
#else
  m["ndebug"] = false;
#endif
  m["bullet"] = bulletVersion();
  m["ode"] = odeConfiguration();
  m["eigen"] = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
               std::to_string(EIGEN_MINOR_VERSION);
  m["fcl"] = FCL_VERSION;
  m["mujoco"] = mujocoVersion().empty() ? "not found" : mujocoVersion();
  char when[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  m["date"] = when;
  return m;
}

nlohmann::json statsJson(const Stats& s) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"q1", s.q1}, {"q3", s.q3}, {"runs", s.n}};
}

std::string fmt(double v) {
  char b[32];
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e5) std::snprintf(b, sizeof b, "%.3g", v);
  else if (a >= 100) std::snprintf(b, sizeof b, "%.0f", v);
  else if (a >= 10) std::snprintf(b, sizeof b, "%.1f", v);
  else std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string markdown(const nlohmann::json& machine, const std::vector<Row>& rows, bool quick) {
  std::ostringstream s;
  s << "| group | benchmark | median | unit | min–max | IQR | ratio | ratio median (min–max) | notes |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Row& r : rows) {
    s << "| " << r.group << " | " << r.name << " | " << fmt(r.value.median) << " | " << r.unit << " | "
      << fmt(r.value.min) << "–" << fmt(r.value.max) << " | " << fmt(r.value.q1) << "–" << fmt(r.value.q3) << " | "
      << r.ratio_label << " | ";
    if (r.ratio.n > 0) s << fmt(r.ratio.median) << " (" << fmt(r.ratio.min) << "–" << fmt(r.ratio.max) << ")";
    s << " | " << r.note << " |\n";
  }
  s << "\n" << (quick ? "Mode: --quick. " : "Mode: full. ") << "Machine: ";
  bool first = true;
  for (auto it = machine.begin(); it != machine.end(); ++it) {
    s << (first ? "" : "; ") << it.key() << " = " << (it->is_string() ? it->get<std::string>() : it->dump());
    first = false;
  }
  s << "\n";
  return s.str();
}

// --out results.json and --out results both mean results.json and results.md.
std::string outputStem(std::string out) {
  for (const std::string ext : {".json", ".md"})
    if (out.size() > ext.size() && out.compare(out.size() - ext.size(), ext.size(), ext) == 0) return out.substr(0, out.size() - ext.size());
  return out;
}

}  // namespace
}  // namespace graspsim::bench

int main(int argc, char** argv) {
  using namespace graspsim::bench;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--quick") o.quick = true;
    else if (a == "--out" && i + 1 < argc) o.out = outputStem(argv[++i]);
    else if (a == "--only" && i + 1 < argc) o.only = argv[++i];
    else if (a == "--trial-objects" && i + 1 < argc) o.trial_objects = argv[++i];
    else if (a == "--trial-engines" && i + 1 < argc) o.trial_engines = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--out FILE (writes FILE.json, FILE.md)] [--only engine|hand|collision|tactile|trial|search|lift|contacts|viewer]\n"
                   "  [--trial-objects all|NAME,NAME...]  (the trial group's objects; default soda_can,cup,banana,tube)\n"
                   "  [--trial-engines ode,bullet,mujoco]  (the trial group's engines; default every one built)\n", argv[0]);
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  const nlohmann::json machine = machineInfo();
  std::vector<Row> rows;
  nlohmann::json errors = nlohmann::json::array();
  struct Group {
    const char* name;
    void (*run)(const Options&, std::vector<Row>&);
  } groups[] = {{"engine", runEngineGroup},
                {"engine_hand", runHandRows},  // `--only hand` runs just the grasp scene
                {"collision", runCollisionGroup},
                {"tactile", runTactileGroup},
                {"trial", runTrialGroup},
                {"search", runSearchGroup},
                {"trial_lift", runLiftGroup},  // the quick mode runs its episodes only
                {"contacts", runContactGroup},
                {"viewer", runViewerGroup}};
  const auto t0 = Clock::now();
  for (const Group& g : groups) {
    if (!o.only.empty() && std::string(g.name).find(o.only) == std::string::npos) continue;
    if (o.quick && (std::string(g.name) == "trial" || std::string(g.name) == "search")) {
      std::fprintf(stderr, "[%s] skipped in --quick mode\n", g.name);
      continue;
    }
    std::fprintf(stderr, "[%s]\n", g.name);
    const auto tg = Clock::now();
    try {
      g.run(o, rows);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "  %s failed: %s\n", g.name, e.what());
      errors.push_back({{"group", g.name}, {"error", e.what()}});
    }
    std::fprintf(stderr, "  (%.1f s)\n", secondsSince(tg));
  }
  const double total = secondsSince(t0);
  const std::string md = markdown(machine, rows, o.quick);
  std::cout << md;
  std::fprintf(stderr, "total %.1f s\n", total);
  if (!o.out.empty()) {
    nlohmann::json j;
    j["machine"] = machine;
    j["mode"] = o.quick ? "quick" : "full";
    j["total_seconds"] = total;
    j["errors"] = errors;
    j["results"] = nlohmann::json::array();
    for (const Row& r : rows) {
      nlohmann::json x = {{"group", r.group}, {"name", r.name}, {"unit", r.unit}, {"value", statsJson(r.value)},
                          {"note", r.note}};
      if (r.ratio.n > 0) x["ratio"] = {{"label", r.ratio_label}, {"stats", statsJson(r.ratio)}};
      j["results"].push_back(x);
    }
    try {
      graspsim::writeFileAtomically(o.out + ".json", j.dump(2) + "\n");
      graspsim::writeFileAtomically(o.out + ".md", md);
    } catch (const graspsim::StorageError& e) {
      std::fprintf(stderr, "graspsim_bench: %s\n", e.what());
      return 1;
    }
    std::fprintf(stderr, "wrote %s.json and %s.md\n", o.out.c_str(), o.out.c_str());
  }
  return errors.empty() ? 0 : 1;
}

// Shared machinery of graspsim_bench: timing, statistics, result rows and options.
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace graspsim::bench {

struct Options {
  bool quick = false;
  std::string out;        // FILE: writes FILE.json and FILE.md (empty: stdout only)
  std::string only;       // run only groups whose name contains this (empty: all)
  std::string trial_objects;  // the trial group's objects: empty the default subset, "all", or "a,b,c"
  std::string trial_engines;  // the trial group's engines, e.g. "ode,bullet" (empty: every one built)
  int runs() const { return quick ? 3 : 5; }
  double run_seconds() const { return quick ? 0.08 : 0.25; }   // target wall time of one timed run
  double warmup_seconds() const { return quick ? 0.03 : 0.1; }
};

// Median and spread of repeated runs.
struct Stats {
  double median = 0, min = 0, max = 0, q1 = 0, q3 = 0;
  int n = 0;
  static Stats of(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto q = [&](double f) {
      const double i = f * (v.size() - 1);
      const size_t lo = static_cast<size_t>(i);
      const size_t hi = std::min(lo + 1, v.size() - 1);
      return v[lo] + (i - lo) * (v[hi] - v[lo]);
    };
    s.n = static_cast<int>(v.size());
    s.median = q(0.5), s.q1 = q(0.25), s.q3 = q(0.75), s.min = v.front(), s.max = v.back();
    return s;
  }
};

// One line of the results table.
struct Row {
  std::string group;   // "engine", "collision", "tactile", "trial", "viewer"
  std::string name;    // what was measured
  std::string unit;    // of `value`
  Stats value;         // across runs
  std::string ratio_label;  // what the ratio is, e.g. "ours/raw"
  Stats ratio;         // across runs (paired rounds), n = 0 if none
  std::string note;    // contacts per step, counts, ...
};

using Clock = std::chrono::steady_clock;
inline double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Calls `f(n)` (which does n repetitions of the measured operation) with doubling n until it
// takes at least `seconds`; returns the n that did. Used to size timed runs (and as warm-up).
inline long calibrate(const std::function<void(long)>& f, double seconds, long n0 = 1) {
  long n = std::max(1L, n0);
  for (;;) {
    const auto t0 = Clock::now();
    f(n);
    const double dt = secondsSince(t0);
    if (dt >= seconds || n > (1L << 40)) {
      // scale to the target exactly once we know the cost
      return std::max(1L, static_cast<long>(n * (seconds / std::max(dt, 1e-9))));
    }
    n *= 2;
  }
}

// Times `f(n)` once, returns seconds per repetition.
inline double timePer(const std::function<void(long)>& f, long n) {
  const auto t0 = Clock::now();
  f(n);
  return secondsSince(t0) / static_cast<double>(n);
}

// The worker counts of a round of a 1-against-2 comparison, in the order they run: the order
// alternates round by round, so a drifting machine load hits both sides alike.
inline std::vector<int> sidesInRunOrder(int round) { return round % 2 == 0 ? std::vector<int>{1, 2} : std::vector<int>{2, 1}; }

// The benchmark groups (one file each).
void runEngineGroup(const Options& o, std::vector<Row>& rows);
void runHandRows(const Options& o, std::vector<Row>& rows);  // engine rows of the grasp scene (bench_hand.cc)
void runCollisionGroup(const Options& o, std::vector<Row>& rows);
void runTactileGroup(const Options& o, std::vector<Row>& rows);
void runTrialGroup(const Options& o, std::vector<Row>& rows);
void runSearchGroup(const Options& o, std::vector<Row>& rows);  // runSearch, --jobs 1 against 2 (bench_search.cc)
void runLiftGroup(const Options& o, std::vector<Row>& rows);  // raw MuJoCo close-lift-hold next to graspsim's trials
void runContactGroup(const Options& o, std::vector<Row>& rows);  // contact points per pair against tactile fidelity
void runViewerGroup(const Options& o, std::vector<Row>& rows);  // HTTP server: REST, SSE latency, step rate with clients

}  // namespace graspsim::bench

// Group "viewer": the embedded HTTP server (viewer/server) on a real trial directory. REST
// requests per second over one keep-alive loopback connection; SSE publish-to-receive latency
// (p50/p99) with 1 and 8 clients; and a full trial's simulation rate with 8 live clients watching
// against none, alternated run by run (ratio with/without).
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "bench/bench_common.h"
#include "grasp/trial/trial.h"
#include "viewer/server/live_channel.h"
#include "viewer/server/viewer_server.h"

// Last: httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names.
#include <httplib.h>

namespace graspsim::bench {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

double steadyNow() { return std::chrono::duration<double>(Clock::now().time_since_epoch()).count(); }

TrialConfig benchTrial() {
  TrialConfig c;
  c.object.name = "block";
  c.engine = "ode";
  c.write_report = false;
  return c;
}

// Reads an SSE stream, calling `on_frame(t)` with each frame's "t" (the publisher's clock); with
// no `on_frame` it only consumes the bytes (a viewer that costs this process nothing but the read).
void readFrames(int port, std::atomic<bool>& stop, const std::function<void(double)>& on_frame = {}) {
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(10, 0);
  c.set_tcp_nodelay(true);
  std::string buffer;
  c.Get("/api/live", [&](const char* data, size_t n) {
    if (!on_frame) return !stop.load();
    buffer.append(data, n);
    size_t pos;
    while ((pos = buffer.find("\n\n")) != std::string::npos) {
      const std::string block = buffer.substr(0, pos);
      buffer.erase(0, pos + 2);
      if (block.rfind("event: frame\n", 0) == 0) on_frame(json::parse(block.substr(block.find("data: ") + 6))["t"].get<double>());
    }
    return !stop.load();
  });
}

void latencyRows(const Options& o, std::vector<Row>& rows, int port, viewer::LiveChannel& live, const RecordedFrame& sample) {
  const int frames = o.quick ? 30 : 120;
  for (int clients : {1, 8}) {
    std::atomic<bool> stop{false};
    std::atomic<double> round_start{1e300};  // frames from before this round (the newest is replayed to new clients) do not count
    std::mutex m;
    std::vector<double> latency_ms;
    std::vector<std::thread> readers;
    for (int k = 0; k < clients; ++k)
      readers.emplace_back([&] {
        readFrames(port, stop, [&](double t) {
          if (t < round_start) return;
          const double ms = (steadyNow() - t) * 1000;
          std::lock_guard<std::mutex> lock(m);
          latency_ms.push_back(ms);
        });
      });
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // clients connected
    live.trialStarted("bench_live");
    round_start = steadyNow();
    for (int i = 0; i < frames; ++i) {
      RecordedFrame f = sample;
      f.time = steadyNow();  // the publish instant travels in the frame
      live.frame("bench_live", f);
      std::this_thread::sleep_for(std::chrono::milliseconds(40));  // 25 per second, under the 30/s limit
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    stop = true;
    live.trialFinished("bench_live", "{}");  // wakes the readers so they see `stop`
    for (auto& r : readers) r.join();
    const Stats s = Stats::of(latency_ms);
    std::vector<double> sorted = latency_ms;
    std::sort(sorted.begin(), sorted.end());
    const double p99 = sorted.empty() ? 0 : sorted[static_cast<size_t>(0.99 * (sorted.size() - 1))];
    char note[200];
    std::snprintf(note, sizeof note, "%d frames published at 25/s (a trial frame of %zu contacts, 486 cells); %zu received; p99 %.2f ms",
                  frames, sample.contacts.size(), latency_ms.size(), p99);
    rows.push_back({"viewer", "SSE publish-to-receive latency, " + std::to_string(clients) + " client(s)", "ms", s, "", {}, note});
  }
}

void stepRateRows(const Options& o, std::vector<Row>& rows, viewer::LiveChannel& live, int port) {
  const int rounds = o.quick ? 1 : 5;  // trials are seconds long and the machine is shared: pair many rounds
  std::vector<double> without, with, ratio;
  const fs::path dir = fs::temp_directory_path() / "graspsim_bench_viewer_rate";
  for (int r = 0; r < rounds; ++r) {
    double rate[2];
    for (int watched : {0, 1}) {
      TrialConfig c = benchTrial();
      std::atomic<bool> stop{false};
      std::vector<std::thread> readers;
      if (watched) {
        c.on_frame = [&live](const std::string& id, const RecordedFrame& f) { live.frame(id, f); };
        for (int k = 0; k < 8; ++k) readers.emplace_back([&] { readFrames(port, stop); });
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        live.trialStarted(c.defaultId());
      }
      fs::remove_all(dir);
      const auto t0 = Clock::now();
      const TrialResult res = runTrial(c, GRASPSIM_ASSET_DIR, dir.string());
      rate[watched] = res.simulated_time / secondsSince(t0);  // simulated seconds per wall second
      if (watched) {
        stop = true;
        live.trialFinished(res.trial, "{}");
        for (auto& th : readers) th.join();
      }
    }
    without.push_back(rate[0]), with.push_back(rate[1]), ratio.push_back(rate[1] / rate[0]);
  }
  fs::remove_all(dir);
  const std::string note = "full ODE trial (block, case 1; planning included), simulated s per wall s; live frames rate-limited to 30/s";
  rows.push_back({"viewer", "trial simulation rate, no viewer", "sim s/s", Stats::of(without), "", {}, note});
  rows.push_back({"viewer", "trial simulation rate, 8 live SSE clients", "sim s/s", Stats::of(with), "with/without clients", Stats::of(ratio), note});
}

}  // namespace

void runViewerGroup(const Options& o, std::vector<Row>& rows) {
  const fs::path dir = fs::temp_directory_path() / "graspsim_bench_viewer_trial";
  fs::remove_all(dir);
  const TrialResult trial = runTrial(benchTrial(), GRASPSIM_ASSET_DIR, dir.string());
  viewer::LiveChannel live;
  viewer::ServerOptions so;
  so.port = 0;
  viewer::ViewerServer server(viewer::ResultDirectory(dir.string()), so, &live);
  server.start();

  // REST: one keep-alive client, small JSON answers (the trial's result and plan) and a window of
  // frames (what the viewer fetches while scrubbing).
  httplib::Client client("127.0.0.1", server.port());
  client.set_keep_alive(true);
  client.set_tcp_nodelay(true);  // as browsers do
  for (const auto& [path, label] : std::vector<std::pair<std::string, std::string>>{
           {"/api/trials/" + trial.trial, "GET /api/trials/{id} (result + plan)"},
           {"/api/trials/" + trial.trial + "/frames?from=3&to=3.1", "GET /frames, 0.1 s window (11 frames)"}}) {
    auto get = [&](long n) {
      for (long i = 0; i < n; ++i)
        if (auto r = client.Get(path.c_str()); !r || r->status != 200) throw std::runtime_error("viewer bench: GET " + path + " failed");
    };
    const long n = calibrate(get, o.warmup_seconds());
    std::vector<double> rates;
    for (int r = 0; r < o.runs(); ++r) rates.push_back(1.0 / timePer(get, std::max(1L, static_cast<long>(n * o.run_seconds() / o.warmup_seconds()))));
    rows.push_back({"viewer", "REST " + label, "requests/s", Stats::of(rates), "", {}, "one keep-alive loopback connection, sequential"});
  }

  const Recording rec = readRecording((dir / "recording.gsrec").string());
  latencyRows(o, rows, server.port(), live, rec.frames[rec.frames.size() / 2]);
  stepRateRows(o, rows, live, server.port());
  server.stop();
  fs::remove_all(dir);
}

}  // namespace graspsim::bench

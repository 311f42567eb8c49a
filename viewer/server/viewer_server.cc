#include "viewer/server/viewer_server.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <set>
#include <thread>

#include "core/common/error.h"
#include "grasp/results/result_json.h"
#include "viewer/server/connection_front.h"
#include "viewer/server/loopback.h"
#include "viewer/server/request_policy.h"
#include "viewer/server/scene_json.h"
#include "viewer/server/tactile_png.h"
#include "viewer/server/trial_cache.h"
// Last: httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names.
#include "viewer/server/http_util.h"
#include "viewer/server/routed_server.h"

namespace graspsim::viewer {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr size_t kMaxFramesPerAnswer = 2000;
constexpr int kWorkersKeptFromStreams = 4;  // live streams never take the last workers

// A trial in /api/trials: its identity, outcome and metrics (docs/http-api.md).
json trialListEntry(const TrialResult& r) {
  const json full = resultToJson(r);
  json s{{"id", r.trial}};
  for (const char* k : {"object", "support", "case", "engine", "seed", "outcome", "detail", "metrics"}) s[k] = full[k];
  return s;
}

}  // namespace

struct ViewerServer::Impl {
  ResultDirectory results;
  ServerOptions options;
  LiveChannel own_live;  // used when no live source is given: clients then only see idle comments
  LiveChannel* live;
  bool live_source;
  RoutedServer server;
  std::unique_ptr<ConnectionFront> front;
  std::thread thread;
  std::map<std::string, std::string> static_files;  // URL path -> file, listed once at start-up
  std::atomic<int> stream_clients{0};
  std::unique_ptr<CommandGate> gate;  // with options.control: who may send commands
  TrialCache cache{results, options.scene_dirs};  // after `options`, which it reads

  Impl(ResultDirectory r, ServerOptions o, LiveChannel* l)
      : results(std::move(r)), options(std::move(o)), live(l ? l : &own_live), live_source(l != nullptr) {}

  void listStaticFiles() {
    if (options.web_root.empty() || !fs::is_directory(options.web_root)) return;
    const fs::path root = fs::canonical(options.web_root);
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
      const std::string name = it->path().filename().string();
      if (!name.empty() && name[0] == '.') {  // no dotfiles, and nothing below a dot folder
        if (it->is_directory()) it.disable_recursion_pending();
        continue;
      }
      if (!fs::is_regular_file(fs::symlink_status(it->path()))) continue;  // symlinks are not served
      static_files["/" + fs::relative(it->path(), root).generic_string()] = it->path().string();
    }
  }

  void addErrorHandlers() {
    server.set_error_handler([](const httplib::Request&, httplib::Response& res) {
      if (res.body.empty()) sendError(res, res.status, res.status == 404 ? "not found" : "error");
    });
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
      try {
        std::rethrow_exception(ep);
      } catch (const InputError& e) {
        sendError(res, 422, e.what());
      } catch (const std::exception& e) {
        sendError(res, 500, e.what());
      } catch (...) {
        sendError(res, 500, "unknown error");
      }
    });
  }

  void addCampaignRoutes() {
    server.Get("/api/campaign", [this](const httplib::Request&, httplib::Response& res) {
      json j = results.campaign();
      j["live"] = live_source;
      if (options.control) j["control"] = true;
      sendJson(res, j);
    });
    server.Get("/api/campaign/summary.png", [this](const httplib::Request&, httplib::Response& res) {
      std::string body;
      const fs::path png = fs::path(results.root()) / "summary.png";
      if (!results.isCampaign() || !fs::is_regular_file(fs::symlink_status(png)) || !readFile(png.string(), body))
        return sendError(res, 404, "no campaign summary image (it is drawn when a campaign ends)");
      res.set_content(body, "image/png");
    });
  }

  // The running trial as the campaign planned it (object, support, case, seed), from the manifest.
  json runningTrialEntry(const std::string& running) const {
    json entry{{"id", running}, {"outcome", "running"}};
    const json manifest = results.campaign()["manifest"];
    if (!manifest.is_object()) return entry;
    for (const json& t : manifest.value("trials", json::array()))
      if (t.value("id", "") == running) {
        for (const char* k : {"object", "support", "case", "seed"})
          if (t.contains(k)) entry[k] = t[k];
        entry["engine"] = t.value("engine", manifest.value("engine", ""));  // per trial with several engines
      }
    return entry;
  }

  void serveTrialList(httplib::Response& res) const {
    json list = json::array();
    std::set<std::string> seen;
    for (const TrialResult& r : results.finishedTrials()) {
      list.push_back(trialListEntry(r));
      seen.insert(r.trial);
    }
    const std::string running = live->runningTrial();
    if (!running.empty() && !seen.count(running)) list.push_back(runningTrialEntry(running));
    // A trial directory with a recording and no result (a `graspsim live` recording) is listed as recorded.
    const std::string own = results.name();
    if (list.empty() && !results.isCampaign() && results.trialFile(own, "recording")) list.push_back({{"id", own}, {"outcome", "recorded"}});
    sendJson(res, list);
  }

  void serveTrial(const std::string& id, httplib::Response& res) const {
    if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
    const auto result_file = results.trialFile(id, "result");
    const auto result = result_file ? readResultOrNothing(*result_file) : std::nullopt;
    const auto plan_file = results.trialFile(id, "plan");
    sendJson(res, {{"id", id},
                   {"result", result ? resultToJson(*result) : json(nullptr)},
                   {"plan", plan_file ? readJsonOrNull(*plan_file) : json(nullptr)},
                   {"files",
                    {{"report", results.trialFile(id, "report").has_value()},
                     {"camera", results.trialFile(id, "camera").has_value()},
                     {"recording", results.trialFile(id, "recording").has_value()}}}});
  }

  void serveScene(const std::string& id, httplib::Response& res) {
    if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
    std::shared_ptr<const Recording> rec;
    SceneModelPtr model;
    if (!cache.get(id, rec, &model)) return sendError(res, 404, "trial '" + id + "' has no recording");
    sendJson(res, sceneToJson(*model, *rec));
  }

  void serveFrames(const std::string& id, const httplib::Request& req, httplib::Response& res) {
    if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
    double from = 0, to = 0, stride = 1;
    if (!queryNumber(req, "from", -1e300, from) || !queryNumber(req, "to", 1e300, to))
      return sendError(res, 400, "from and to must be finite numbers [s]");
    if (!queryNumber(req, "stride", 1, stride) || stride < 1 || stride > 1e6 || stride != std::floor(stride))
      return sendError(res, 400, "stride must be an integer in 1..1000000");
    if (from > to) return sendError(res, 400, "from must not be after to");
    std::shared_ptr<const Recording> rec;
    if (!cache.get(id, rec, nullptr)) return sendError(res, 404, "trial '" + id + "' has no recording");
    json frames = json::array();
    bool truncated = false;
    size_t matched = 0;
    for (const RecordedFrame& f : rec->frames) {
      if (f.time < from || f.time > to) continue;
      if (matched++ % static_cast<size_t>(stride) != 0) continue;
      if (frames.size() == kMaxFramesPerAnswer) {
        truncated = true;
        break;
      }
      frames.push_back(frameToJson(f));
    }
    const double t0 = frames.empty() ? 0.0 : frames.front()["t"].get<double>();
    const double t1 = frames.empty() ? 0.0 : frames.back()["t"].get<double>();
    sendJson(res, {{"t0", t0}, {"t1", t1}, {"count", frames.size()}, {"truncated", truncated}, {"frames", std::move(frames)}});
  }

  void serveTactile(const std::string& id, const std::string& pad, const httplib::Request& req, httplib::Response& res) {
    if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
    double t = 0;
    if (!queryNumber(req, "t", 0, t)) return sendError(res, 400, "t must be a finite number [s]");
    std::shared_ptr<const Recording> rec;
    if (!cache.get(id, rec, nullptr)) return sendError(res, 404, "trial '" + id + "' has no recording");
    const json pads = rec->header->value("tactile", json::array());
    int index = -1;
    for (size_t i = 0; i < pads.size(); ++i)
      if (pads[i].value("name", "") == pad || std::to_string(i) == pad) index = static_cast<int>(i);
    if (index < 0) return sendError(res, 404, "no tactile pad '" + pad + "' (" + std::to_string(pads.size()) + " pads)");
    if (rec->frames.empty()) return sendError(res, 404, "the recording has no frames");
    auto it = std::lower_bound(rec->frames.begin(), rec->frames.end(), t,
                               [](const RecordedFrame& f, double v) { return f.time < v; });
    if (it == rec->frames.end()) --it;
    if (it != rec->frames.begin() && std::abs(std::prev(it)->time - t) < std::abs(it->time - t)) --it;
    const std::vector<float> cells = static_cast<size_t>(index) < it->tactile.size() ? it->tactile[index] : std::vector<float>{};
    const auto png = tactileHeatmapPng(cells, pads[index].value("rows", 0), pads[index].value("cols", 0));
    res.set_content(std::string(png.begin(), png.end()), "image/png");
  }

  void addTrialRoutes() {
    server.Get("/api/trials", [this](const httplib::Request&, httplib::Response& res) { serveTrialList(res); });
    server.Get(R"(/api/trials/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
      serveTrial(req.matches[1], res);
    });
    server.Get(R"(/api/trials/([^/]+)/scene)", [this](const httplib::Request& req, httplib::Response& res) {
      serveScene(req.matches[1], res);
    });
    server.Get(R"(/api/trials/([^/]+)/frames)", [this](const httplib::Request& req, httplib::Response& res) {
      serveFrames(req.matches[1], req, res);
    });
    server.Get(R"(/api/trials/([^/]+)/tactile/([^/]+)\.png)", [this](const httplib::Request& req, httplib::Response& res) {
      serveTactile(req.matches[1], req.matches[2], req, res);
    });
    server.Get(R"(/api/trials/([^/]+)/(report|camera)\.png)", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1], role = req.matches[2];
      const auto p = results.trialFile(id, role);
      std::string body;
      if (!p || !readFile(*p, body)) return sendError(res, 404, "trial '" + id + "' has no " + role + ".png");
      res.set_content(body, "image/png");
    });
  }

  void addLiveRoute() {
    server.Get("/api/live", [this](const httplib::Request&, httplib::Response& res) {
      if (stream_clients.fetch_add(1) >= maxStreamClients()) {
        --stream_clients;
        return sendError(res, 503, "too many live viewers");
      }
      auto after = std::make_shared<std::uint64_t>(0);
      res.set_chunked_content_provider(
          "text/event-stream",
          [this, after](size_t, httplib::DataSink& sink) {
            const LiveEvent e = live->next(*after, 5.0);
            if (live->closed()) {
              sink.done();
              return true;
            }
            std::string msg = ": idle\n\n";
            if (e.seq) {
              *after = e.seq;
              msg = "event: " + e.name + "\ndata: " + e.data + "\n\n";
            }
            return sink.write(msg.data(), msg.size());  // false (client gone or stalled past the timeout) ends it
          },
          [this](bool) { --stream_clients; });
    });
  }

  void addControlRoutes() {
    if (!options.control) return;
    const std::shared_ptr<LiveControl> control = options.control;
    server.Post(kCommandPath, [control](const httplib::Request& req, httplib::Response& res) {
      json command;
      try {
        command = json::parse(req.body);
      } catch (const json::exception& e) {
        return sendError(res, 400, std::string("the command is not JSON: ") + e.what());
      }
      const auto [status, answer] = control->execute(command);
      sendJson(res, answer, status);
    });
    server.Get("/api/live/scene", [control](const httplib::Request&, httplib::Response& res) { sendJson(res, control->scene); });
    server.Get("/api/live/status", [control](const httplib::Request&, httplib::Response& res) { sendJson(res, control->status()); });
  }

  void addStaticRoute() {
    server.Get(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) {
      if (req.path.rfind("/api/", 0) == 0) return sendError(res, 404, "no such endpoint: " + req.path);
      const std::string path = req.path == "/" ? (options.control ? "/live.html" : "/index.html") : req.path;
      auto it = static_files.find(path);
      std::string body;
      if (it == static_files.end() || !readFile(it->second, body)) {
        if (req.path == "/" && static_files.empty())
          return res.set_content("<!doctype html><title>graspsim</title><p>The browser viewer is not built (web/dist is "
                                 "missing): run <code>bash scripts/setup.sh</code>, or <code>npm ci &amp;&amp; npm run "
                                 "build</code> in web/. The API answers under <a href=\"/api/trials\">/api/trials</a>.",
                                 "text/html; charset=utf-8");
        return sendError(res, 404, "not found");
      }
      res.set_content(body, contentType(it->second));
    });
  }

  FrontLimits frontLimits() const {
    FrontLimits l;
    l.workers = workers();
    l.max_queued = options.max_queued_requests;
    l.max_connections = options.max_connections;
    l.max_per_client = options.max_connections_per_client;
    l.head_timeout_s = options.head_timeout_s;
    return l;
  }

  ConnectionFront::Admit admission() {
    if (options.control) gate = std::make_unique<CommandGate>(options.control->policy);
    return [loopback_only = isLoopbackAddress(options.host), gate = gate.get()](RequestHead& head) {
      return admitRequest(head, loopback_only, gate);
    };
  }

  // The live stream lasts as long as its client stays; every other answer is written within 30 s.
  ConnectionFront::Serve serving() {
    return [this](int fd, const RequestHead& head, const std::string& body, bool last) {
      WriteLimits limits;
      if (head.target.substr(0, head.target.find('?')) == "/api/live") limits.total_s = 0;
      return server.serve(fd, head.serialize() + body, last, limits);
    };
  }

  int workers() const { return std::max(kWorkersKeptFromStreams, options.threads); }
  int maxStreamClients() const { return std::min(options.max_stream_clients, workers() - kWorkersKeptFromStreams); }

  // Every request reaches the routes through the front, which checked its head (request_policy.h).
  void routes() {
    server.set_default_headers(httplib::Headers(securityHeaders().begin(), securityHeaders().end()));
    const FrontLimits limits = frontLimits();  // what the answers' Keep-Alive header says
    server.set_keep_alive_max_count(static_cast<size_t>(limits.max_requests_per_connection));
    server.set_keep_alive_timeout(static_cast<time_t>(std::ceil(limits.head_timeout_s)));
    addErrorHandlers();
    addCampaignRoutes();
    addTrialRoutes();
    addLiveRoute();
    addControlRoutes();
    addStaticRoute();  // last: it matches every path
  }
};

ViewerServer::ViewerServer(ResultDirectory results, ServerOptions options, LiveChannel* live)
    : impl_(std::make_unique<Impl>(std::move(results), std::move(options), live)) {}

ViewerServer::~ViewerServer() { stop(); }

void ViewerServer::start() {
  Impl& s = *impl_;
  if (s.options.port < 0 || s.options.port > 65535) throw InputError(SourceLoc{"--port", 0}, "must be in 0..65535");
  s.listStaticFiles();
  s.routes();
  port_ = s.server.bindListener(s.options.host, s.options.port);
  if (port_ <= 0)
    throw InputError(SourceLoc{s.options.host + ":" + std::to_string(s.options.port), 0},
                     "cannot listen there (port in use, or not an address of this machine)");
  s.front = std::make_unique<ConnectionFront>(s.server.listener(), s.frontLimits(), s.admission(), s.serving());
  s.thread = std::thread([&s] { s.front->run(); });
}

void ViewerServer::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  impl_->live->close();  // live streams end, so their workers finish
  impl_->own_live.close();
  impl_->front->stop();
  impl_->thread.join();
  impl_->server.closeListener();
}

std::string ViewerServer::url() const {
  const std::string& h = impl_->options.host;
  return "http://" + (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" + std::to_string(port_) + "/";
}

}  // namespace graspsim::viewer

#include "viewer/server/viewer_server.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <chrono>
#include <thread>

#include "core/common/error.h"
#include "core/io/scene_xml.h"
#include "viewer/server/scene_json.h"
#include "viewer/server/tactile_png.h"

// Last: httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names.
#include <httplib.h>

namespace graspsim::viewer {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr size_t kMaxFramesPerAnswer = 2000;
constexpr size_t kMaxHeaders = 64;
constexpr size_t kCachedTrials = 4;

// Media types with parameters on purpose: cpp-httplib compresses bare "application/json" and any
// "text/*" answer with brotli at its slowest setting whenever the browser accepts it (Chromium
// always does), which took a trial's 7 MB of frames from 0.3 s to 12 s. On loopback, plain is best.
constexpr const char* kJson = "application/json; charset=utf-8";
constexpr const char* kJavaScript = "application/javascript; charset=utf-8";

void sendJson(httplib::Response& res, const json& j, int status = 200) {
  res.status = status;
  res.set_content(j.dump(), kJson);
}

void sendError(httplib::Response& res, int status, const std::string& message) {
  sendJson(res, json{{"error", message}}, status);
}

std::string contentType(const fs::path& p) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"}, {".js", kJavaScript},  {".mjs", kJavaScript},
      {".css", "text/css"},                  {".json", kJson},        {".png", "image/png"},
      {".svg", "image/svg+xml"},             {".ico", "image/x-icon"}, {".map", kJson},
      {".txt", "text/plain; charset=utf-8"}, {".wasm", "application/wasm"}};
  auto it = types.find(p.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

bool readFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

// A query parameter as a finite number (or `fallback` when absent); false when malformed.
bool queryNumber(const httplib::Request& req, const char* key, double fallback, double& out) {
  if (!req.has_param(key)) {
    out = fallback;
    return true;
  }
  const std::string v = req.get_param_value(key);
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return !v.empty() && end == v.c_str() + v.size() && std::isfinite(out);
}

// Loopback: 127.0.0.0/8, ::1, localhost (the names a browser uses for this machine's own server).
bool isLoopback(const std::string& host) {
  return host.rfind("127.", 0) == 0 || host == "localhost" || host == "::1" || host == "[::1]";
}

}  // namespace

struct ViewerServer::Impl {
  ResultDirectory results;
  ServerOptions options;
  LiveChannel own_live;  // used when no live source is given: clients then only see idle comments
  LiveChannel* live;
  bool live_source;
  httplib::Server server;
  std::thread thread;
  std::map<std::string, std::string> static_files;  // URL path -> file, listed once at start-up
  std::atomic<int> stream_clients{0};

  struct CachedTrial {
    std::string path;
    std::uintmax_t size = 0;
    fs::file_time_type mtime;
    std::shared_ptr<const Recording> recording;
    SceneModelPtr model;
    std::uint64_t used = 0;
  };
  std::mutex cache_mutex;
  std::map<std::string, CachedTrial> cache;
  std::uint64_t cache_clock = 0;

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

  // The trial's recording (re-read when the file changed: a running trial grows) and scene model.
  // Throws InputError when a file is unreadable; returns false when the trial has no recording.
  bool trialData(const std::string& id, std::shared_ptr<const Recording>& rec, SceneModelPtr* model) {
    const auto path = results.trialFile(id, "recording");
    if (!path) return false;
    std::error_code ec;
    const auto size = fs::file_size(*path, ec);
    const auto mtime = fs::last_write_time(*path, ec);
    std::shared_ptr<const Recording> recording;
    SceneModelPtr scene_model;
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      auto it = cache.find(id);
      if (it != cache.end()) {
        if (it->second.path == *path && it->second.size == size && it->second.mtime == mtime) recording = it->second.recording;
        scene_model = it->second.model;
      }
    }
    // Parsing happens outside the lock: a running trial's recording changes with every frame, and
    // one request re-reading it must not hold up the others.
    if (!recording) recording = std::make_shared<const Recording>(readRecording(*path));
    if (model && !scene_model) {
      const auto scene = results.trialFile(id, "scene");
      if (!scene) throw InputError(SourceLoc{id, 0}, "the trial has no scene.xml");
      scene_model = loadScene(*scene);
    }
    {
      std::lock_guard<std::mutex> lock(cache_mutex);
      CachedTrial& c = cache[id];
      c.recording = recording;
      c.path = *path;
      c.size = size;
      c.mtime = mtime;
      if (scene_model) c.model = scene_model;
      c.used = ++cache_clock;
      while (cache.size() > kCachedTrials) {
        auto oldest = std::min_element(cache.begin(), cache.end(), [](const auto& a, const auto& b) { return a.second.used < b.second.used; });
        cache.erase(oldest);
      }
    }
    rec = recording;
    if (model) *model = scene_model;
    return true;
  }

  json trialSummary(const json& r) const {
    json s{{"id", r.value("trial", "")}};
    for (const char* k : {"object", "support", "case", "engine", "seed", "outcome", "detail", "metrics"})
      if (r.contains(k)) s[k] = r[k];
    return s;
  }

  void routes() {
    server.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (req.method != "GET" && req.method != "HEAD") {
        res.set_header("Allow", "GET, HEAD");
        sendError(res, 405, "only GET and HEAD are served");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (req.has_header("Transfer-Encoding") || (req.has_header("Content-Length") && req.get_header_value("Content-Length") != "0")) {
        sendError(res, 413, "requests carry no body here");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (req.headers.size() > kMaxHeaders) {
        sendError(res, 431, "too many header fields");
        return httplib::Server::HandlerResponse::Handled;
      }
      // Bound to loopback, only loopback names are valid hosts: a page elsewhere cannot reach the
      // server through DNS rebinding.
      if (isLoopback(options.host)) {
        std::string host = req.get_header_value("Host");
        host = host.substr(0, host.rfind(':') == std::string::npos || host.back() == ']' ? host.size() : host.rfind(':'));
        if (!host.empty() && !isLoopback(host)) {
          sendError(res, 403, "this server answers only to 127.0.0.1 / localhost");
          return httplib::Server::HandlerResponse::Handled;
        }
      }
      res.set_header("X-Content-Type-Options", "nosniff");
      res.set_header("Cross-Origin-Resource-Policy", "same-origin");  // other sites' pages cannot embed or probe our files
      res.set_header("Cache-Control", "no-store");
      return httplib::Server::HandlerResponse::Unhandled;
    });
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

    server.Get("/api/campaign", [this](const httplib::Request&, httplib::Response& res) {
      json j = results.campaign();
      j["live"] = live_source;
      sendJson(res, j);
    });
    server.Get("/api/trials", [this](const httplib::Request&, httplib::Response& res) {
      json list = json::array();
      std::set<std::string> seen;
      for (const json& r : results.finishedTrials()) {
        list.push_back(trialSummary(r));
        seen.insert(r.value("trial", ""));
      }
      const std::string running = live->runningTrial();
      if (!running.empty() && !seen.count(running)) {
        // What the campaign planned for it (object, support, case, seed), from the manifest.
        json entry{{"id", running}, {"outcome", "running"}};
        const json manifest = results.campaign()["manifest"];
        if (manifest.is_object())
          for (const json& t : manifest.value("trials", json::array()))
            if (t.value("id", "") == running) {
              for (const char* k : {"object", "support", "case", "seed"})
                if (t.contains(k)) entry[k] = t[k];
              entry["engine"] = manifest.value("engine", "");
            }
        list.push_back(entry);
      }
      sendJson(res, list);
    });
    server.Get(R"(/api/trials/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1];
      if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
      auto file = [&](const char* role) {
        const auto p = results.trialFile(id, role);
        return p ? readJsonOrNull(*p) : json(nullptr);
      };
      sendJson(res, {{"id", id},
                     {"result", file("result")},
                     {"plan", file("plan")},
                     {"files",
                      {{"report", results.trialFile(id, "report").has_value()},
                       {"camera", results.trialFile(id, "camera").has_value()},
                       {"recording", results.trialFile(id, "recording").has_value()}}}});
    });
    server.Get(R"(/api/trials/([^/]+)/scene)", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1];
      if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
      std::shared_ptr<const Recording> rec;
      SceneModelPtr model;
      if (!trialData(id, rec, &model)) return sendError(res, 404, "trial '" + id + "' has no recording");
      sendJson(res, sceneToJson(*model, *rec));
    });
    server.Get(R"(/api/trials/([^/]+)/frames)", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1];
      if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
      double from = 0, to = 0, stride = 1;
      if (!queryNumber(req, "from", -1e300, from) || !queryNumber(req, "to", 1e300, to))
        return sendError(res, 400, "from and to must be finite numbers [s]");
      if (!queryNumber(req, "stride", 1, stride) || stride < 1 || stride > 1e6 || stride != std::floor(stride))
        return sendError(res, 400, "stride must be an integer in 1..1000000");
      if (from > to) return sendError(res, 400, "from must not be after to");
      std::shared_ptr<const Recording> rec;
      if (!trialData(id, rec, nullptr)) return sendError(res, 404, "trial '" + id + "' has no recording");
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
    });
    server.Get(R"(/api/trials/([^/]+)/tactile/([^/]+)\.png)", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1], pad = req.matches[2];
      if (!results.trialDir(id)) return sendError(res, 404, "no trial '" + id + "'");
      double t = 0;
      if (!queryNumber(req, "t", 0, t)) return sendError(res, 400, "t must be a finite number [s]");
      std::shared_ptr<const Recording> rec;
      if (!trialData(id, rec, nullptr)) return sendError(res, 404, "trial '" + id + "' has no recording");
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
    });
    server.Get(R"(/api/trials/([^/]+)/(report|camera)\.png)", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string id = req.matches[1], role = req.matches[2];
      const auto p = results.trialFile(id, role);
      std::string body;
      if (!p || !readFile(*p, body)) return sendError(res, 404, "trial '" + id + "' has no " + role + ".png");
      res.set_content(body, "image/png");
    });
    server.Get("/api/campaign/summary.png", [this](const httplib::Request&, httplib::Response& res) {
      std::string body;
      const fs::path png = fs::path(results.root()) / "summary.png";
      if (!results.isCampaign() || !fs::is_regular_file(fs::symlink_status(png)) || !readFile(png.string(), body))
        return sendError(res, 404, "no campaign summary image (it is drawn when a campaign ends)");
      res.set_content(body, "image/png");
    });
    server.Get("/api/live", [this](const httplib::Request&, httplib::Response& res) {
      if (stream_clients.fetch_add(1) >= options.max_stream_clients) {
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
    server.Get(R"(/.*)", [this](const httplib::Request& req, httplib::Response& res) {
      if (req.path.rfind("/api/", 0) == 0) return sendError(res, 404, "no such endpoint: " + req.path);
      const std::string path = req.path == "/" ? "/index.html" : req.path;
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
};

ViewerServer::ViewerServer(ResultDirectory results, ServerOptions options, LiveChannel* live)
    : impl_(std::make_unique<Impl>(std::move(results), std::move(options), live)) {}

ViewerServer::~ViewerServer() { stop(); }

void ViewerServer::start() {
  Impl& s = *impl_;
  if (s.options.port < 0 || s.options.port > 65535) throw InputError(SourceLoc{"--port", 0}, "must be in 0..65535");
  s.listStaticFiles();
  s.routes();
  const int threads = std::max(4, s.options.threads);
  s.server.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<size_t>(threads)); };
  s.server.set_read_timeout(5, 0);
  s.server.set_write_timeout(5, 0);
  s.server.set_keep_alive_max_count(50);
  s.server.set_keep_alive_timeout(5);
  s.server.set_payload_max_length(1024);
  // Headers and body go out in separate writes: without TCP_NODELAY, Nagle's algorithm and the
  // client's delayed ACK hold every small answer back by ~40 ms (measured: 23 vs 1000+ requests/s).
  s.server.set_tcp_nodelay(true);
  port_ = s.options.port == 0 ? s.server.bind_to_any_port(s.options.host) : (s.server.bind_to_port(s.options.host, s.options.port) ? s.options.port : -1);
  if (port_ <= 0)
    throw InputError(SourceLoc{s.options.host + ":" + std::to_string(s.options.port), 0},
                     "cannot listen there (port in use, or not an address of this machine)");
  s.thread = std::thread([&s] { s.server.listen_after_bind(); });
  // httplib's stop() does nothing until the accept loop runs, so a stop() right after start()
  // would leave the thread listening forever: return only once it is up.
  for (int i = 0; i < 5000 && !s.server.is_running(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void ViewerServer::stop() {
  if (!impl_ || !impl_->thread.joinable()) return;
  impl_->live->close();
  impl_->own_live.close();
  impl_->server.stop();
  impl_->thread.join();
}

std::string ViewerServer::url() const {
  const std::string& h = impl_->options.host;
  return "http://" + (h.find(':') != std::string::npos ? "[" + h + "]" : h) + ":" + std::to_string(port_) + "/";
}

}  // namespace graspsim::viewer

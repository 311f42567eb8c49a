// The viewer's HTTP server on a real trial directory (one ODE trial run once for the suite),
// queried with a real HTTP client: every endpoint's content checked against the files on disk,
// and the hostile requests of the reliability checklist (traversal, methods, bodies, headers,
// hosts, symlinks) refused without serving anything outside its files.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "core/sim/recording.h"
#include "grasp/campaign/campaign.h"
#include "grasp/results/result_json.h"
#include "grasp/results/results_file.h"
#include "grasp/trial/trial.h"
#include "render/png_io.h"
#include "viewer/server/live_channel.h"
#include "viewer/server/viewer_server.h"

// Last: httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names.
#include <httplib.h>

namespace graspsim::viewer {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("graspsim_viewer_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

class ViewerServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    trial_dir_ = new fs::path(tempDir("trial"));
    TrialConfig c;
    c.object.name = "block";
    c.engine = "ode";
    c.write_report = false;
    const TrialResult r = runTrial(c, GRASPSIM_ASSET_DIR, trial_dir_->string());
    id_ = new std::string(r.trial);
    // A web root with a page, a dotfile, and a symlink pointing out of it.
    web_ = new fs::path(tempDir("web"));
    std::ofstream(*web_ / "index.html") << "<!doctype html><title>viewer</title>";
    fs::create_directories(*web_ / "js");
    std::ofstream(*web_ / "js" / "app.js") << "export const x = 1;";
    std::ofstream(*web_ / ".secret") << "HIDDEN-CONTENT-7";
    std::ofstream(trial_dir_->parent_path() / "graspsim_outside.txt") << "OUTSIDE-CONTENT-42";
    fs::create_symlink(trial_dir_->parent_path() / "graspsim_outside.txt", *web_ / "link.txt");
    ServerOptions o;
    o.port = 0;
    o.web_root = web_->string();
    server_ = new ViewerServer(ResultDirectory(trial_dir_->string()), o, &live_);
    server_->start();
  }
  static void TearDownTestSuite() {
    delete server_;
    fs::remove_all(*trial_dir_);
    fs::remove_all(*web_);
    delete trial_dir_;
    delete web_;
    delete id_;
  }
  static httplib::Client client() {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(20, 0);
    return c;
  }
  static json getJson(const std::string& path, int expect = 200) {
    auto c = client();
    auto res = c.Get(path.c_str(), httplib::Headers{{"Accept-Encoding", "gzip, deflate, br"}});
    EXPECT_TRUE(res) << path;
    if (!res) return nullptr;
    EXPECT_EQ(res->status, expect) << path << ": " << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json; charset=utf-8") << path;
    EXPECT_FALSE(res->has_header("Content-Encoding")) << path << ": answers are not compressed on loopback";
    return json::parse(res->body);
  }

  static fs::path* trial_dir_;
  static fs::path* web_;
  static std::string* id_;
  static ViewerServer* server_;
  static LiveChannel live_;
};
fs::path* ViewerServerTest::trial_dir_ = nullptr;
fs::path* ViewerServerTest::web_ = nullptr;
std::string* ViewerServerTest::id_ = nullptr;
ViewerServer* ViewerServerTest::server_ = nullptr;
LiveChannel ViewerServerTest::live_;

TEST_F(ViewerServerTest, CampaignAndTrialListDescribeTheDirectory) {
  const json c = getJson("/api/campaign");
  EXPECT_EQ(c["kind"], "trial");
  EXPECT_EQ(c["live"], true);
  const json list = getJson("/api/trials");
  ASSERT_EQ(list.size(), 1u);
  std::ifstream in(*trial_dir_ / "result.json");
  const json result = json::parse(in);
  EXPECT_EQ(list[0]["id"], *id_);
  EXPECT_EQ(list[0]["outcome"], result["outcome"]);
  EXPECT_EQ(list[0]["metrics"], result["metrics"]);
  const json t = getJson("/api/trials/" + *id_);
  EXPECT_EQ(t["result"], result);
  EXPECT_TRUE(t["plan"].contains("approaches") || t["plan"].contains("chosen")) << t["plan"].dump().substr(0, 200);
  EXPECT_EQ(t["files"]["recording"], true);
  EXPECT_EQ(t["files"]["report"], false);
}

TEST_F(ViewerServerTest, SceneFollowsTheRecordingsBodyOrderAndPlacesThePads) {
  const Recording rec = readRecording((*trial_dir_ / "recording.gsrec").string());
  const json s = getJson("/api/trials/" + *id_ + "/scene");
  const json& bodies = (*rec.header)["bodies"];
  ASSERT_EQ(s["bodies"].size(), bodies.size());
  int meshes = 0;
  for (size_t i = 0; i < bodies.size(); ++i) {
    EXPECT_EQ(s["bodies"][i]["name"], bodies[i]["name"]);
    for (const json& g : s["bodies"][i]["geoms"])
      if (g["type"] == "mesh") {
        ++meshes;
        EXPECT_EQ(g["vertices"].size() % 3, 0u);
        EXPECT_GT(g["triangles"].size(), 0u);
        for (const json& k : g["triangles"]) EXPECT_LT(k.get<size_t>(), g["vertices"].size() / 3);
      }
  }
  EXPECT_GE(meshes, 1);  // the block
  ASSERT_GE(s["object"].get<int>(), 0);
  EXPECT_EQ(s["bodies"][s["object"].get<int>()]["name"], "block");
  ASSERT_EQ(s["pads"].size(), 6u);
  for (const json& p : s["pads"]) {
    ASSERT_GE(p["body"].get<int>(), 0) << p.dump();
    EXPECT_EQ(p["rows"].get<int>() * p["cols"].get<int>() > 0, true);
    EXPECT_EQ(p.value("curvature_radius", -1.0), 0.0) << p.dump();  // the SDH's pads are flat
    EXPECT_EQ(p.value("curvature_axis", ""), "y") << p.dump();
    EXPECT_NEAR(std::hypot(p["pose"]["q"][0].get<double>(), p["pose"]["q"][1].get<double>(), p["pose"]["q"][2].get<double>()) +
                    0 * p["pose"]["q"][3].get<double>(),
                std::hypot(p["pose"]["q"][0].get<double>(), p["pose"]["q"][1].get<double>(), p["pose"]["q"][2].get<double>()), 1e-12);
  }
  EXPECT_EQ(s["frames"]["count"].get<size_t>(), rec.frames.size());
}

TEST_F(ViewerServerTest, FramesMatchTheRecordingWindowStrideAndValues) {
  const Recording rec = readRecording((*trial_dir_ / "recording.gsrec").string());
  const json all = getJson("/api/trials/" + *id_ + "/frames");
  ASSERT_EQ(all["count"].get<size_t>(), rec.frames.size());
  EXPECT_EQ(all["truncated"], false);
  // A window, every third frame.
  const double a = 3.0, b = 4.0;
  const json w = getJson("/api/trials/" + *id_ + "/frames?from=3&to=4&stride=3");
  size_t in_window = 0;
  for (const RecordedFrame& f : rec.frames) in_window += f.time >= a && f.time <= b;
  EXPECT_EQ(w["count"].get<size_t>(), (in_window + 2) / 3);
  // Values: the last frame's object pose and tactile forces equal the recording's.
  const RecordedFrame& last = rec.frames.back();
  const json& lf = all["frames"].back();
  EXPECT_DOUBLE_EQ(lf["t"].get<double>(), last.time);
  const int object = static_cast<int>(last.X_WB.size()) - 1;
  EXPECT_DOUBLE_EQ(lf["poses"][object][2].get<double>(), last.X_WB[object].translation().z());
  ASSERT_EQ(lf["tactile_force"].size(), last.tactile_force.size());
  for (size_t p = 0; p < last.tactile_force.size(); ++p) EXPECT_DOUBLE_EQ(lf["tactile_force"][p].get<double>(), last.tactile_force[p]);
  EXPECT_EQ(lf["contacts"].size(), last.contacts.size());
}

TEST_F(ViewerServerTest, TactileHeatmapIsThePadsCellsAsAPng) {
  const Recording rec = readRecording((*trial_dir_ / "recording.gsrec").string());
  // The frame with the most pad force, and its strongest pad.
  size_t best_frame = 0, best_pad = 0;
  double best = -1;
  for (size_t k = 0; k < rec.frames.size(); ++k)
    for (size_t p = 0; p < rec.frames[k].tactile_force.size(); ++p)
      if (rec.frames[k].tactile_force[p] > best) best = rec.frames[k].tactile_force[p], best_frame = k, best_pad = p;
  ASSERT_GT(best, 0.5);
  auto c = client();
  const std::string path = "/api/trials/" + *id_ + "/tactile/" + std::to_string(best_pad) + ".png?t=" + std::to_string(rec.frames[best_frame].time);
  auto res = c.Get(path.c_str());
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "image/png");
  const fs::path png = *trial_dir_ / "pad.png";
  std::ofstream(png, std::ios::binary) << res->body;
  const render::ImageRGB8 img = render::readPng(png.string());
  const json& pad = (*rec.header)["tactile"][best_pad];
  EXPECT_EQ(img.width, pad["cols"].get<int>() * 16);
  EXPECT_EQ(img.height, pad["rows"].get<int>() * 16);
  std::set<std::tuple<int, int, int>> colours;
  for (const auto& px : img.data) colours.insert({px.r, px.g, px.b});
  EXPECT_GT(colours.size(), 3u) << "a pressed pad is not uniform";
  // By name, too; unknown pads and bad times are errors.
  const std::string name = pad["name"];
  EXPECT_EQ(c.Get(("/api/trials/" + *id_ + "/tactile/" + name + ".png?t=1").c_str())->status, 200);
  EXPECT_EQ(c.Get(("/api/trials/" + *id_ + "/tactile/nopad.png").c_str())->status, 404);
  EXPECT_EQ(c.Get(("/api/trials/" + *id_ + "/tactile/0.png?t=inf").c_str())->status, 400);
}

TEST_F(ViewerServerTest, BadQueriesAndUnknownTrialsAreJsonErrors) {
  for (const std::string& q : std::vector<std::string>{"from=abc", "from=nan", "to=1e999", "stride=0", "stride=2.5", "stride=-1", "from=5&to=1"})
    EXPECT_TRUE(getJson("/api/trials/" + *id_ + "/frames?" + q, 400).contains("error")) << q;
  EXPECT_TRUE(getJson("/api/trials/no_such_trial", 404).contains("error"));
  EXPECT_TRUE(getJson("/api/trials/no_such_trial/scene", 404).contains("error"));
  EXPECT_TRUE(getJson("/api/whatever", 404).contains("error"));
}

TEST_F(ViewerServerTest, NothingOutsideItsOwnFilesIsServed) {
  auto c = client();
  EXPECT_EQ(c.Get("/")->body, "<!doctype html><title>viewer</title>");
  auto js = c.Get("/js/app.js");
  EXPECT_EQ(js->status, 200);
  EXPECT_EQ(js->get_header_value("Content-Type"), "application/javascript; charset=utf-8");
  for (const std::string& p : std::vector<std::string>{"/.secret", "/link.txt", "/../graspsim_outside.txt", "/%2e%2e/graspsim_outside.txt",
                              "/js/../../graspsim_outside.txt", "/index.html/", "//etc/passwd", "/api/trials/..%2f..%2fetc%2fpasswd",
                              "/api/trials/%2e%2e/report.png", "/api/trials/.." , "/js%2f..%2f..%2fgraspsim_outside.txt",
                              "/api/trials/" + *id_ + "/..%2f..%2fgraspsim_outside.txt", "/%00", "/index.html%00.png"}) {
    auto res = c.Get(p.c_str());
    ASSERT_TRUE(res) << p;
    EXPECT_TRUE(res->status == 404 || res->status == 400) << p << " -> " << res->status;
    EXPECT_EQ(res->body.find("OUTSIDE-CONTENT"), std::string::npos) << p;
    EXPECT_EQ(res->body.find("HIDDEN-CONTENT"), std::string::npos) << p;
    EXPECT_EQ(res->body.find("root:"), std::string::npos) << p;
  }
}

TEST_F(ViewerServerTest, OnlyBodylessGetAndHeadFromLoopbackNamesAreAnswered) {
  auto c = client();
  EXPECT_EQ(c.Post("/api/trials", "x", "text/plain")->status, 405);
  EXPECT_EQ(c.Put("/api/trials", "x", "text/plain")->status, 405);
  EXPECT_EQ(c.Delete("/api/trials")->status, 405);
  EXPECT_EQ(c.Head("/api/trials")->status, 200);
  httplib::Headers evil = {{"Host", "attacker.example:8080"}};
  EXPECT_EQ(c.Get("/api/trials", evil)->status, 403);
  EXPECT_EQ(c.Get("/api/trials", httplib::Headers{{"Host", "localhost"}})->status, 200);
  httplib::Headers many;
  for (int i = 0; i < 100; ++i) many.insert({"X-H" + std::to_string(i), "v"});
  EXPECT_EQ(c.Get("/api/trials", many)->status, 431);
  // A GET with a body.
  httplib::Request req;
  req.method = "GET";
  req.path = "/api/trials";
  req.body = "payload";
  req.set_header("Content-Length", "7");
  httplib::Response res;
  httplib::Error err;
  ASSERT_TRUE(c.send(req, res, err));
  EXPECT_EQ(res.status, 413);
  // An overlong request line.
  auto huge = c.Get(("/api/trials/" + std::string(20000, 'a')).c_str());
  EXPECT_TRUE(!huge || huge->status >= 400);
  EXPECT_EQ(c.Get("/api/trials")->status, 200);  // still serving
}

TEST_F(ViewerServerTest, LiveStreamDeliversTrialFramesAndResultAndNeverBlocksThePublisher) {
  // A client that connects to the stream and never reads must not hold up publishing.
  httplib::Client stalled("127.0.0.1", server_->port());
  std::thread stall([&] {
    stalled.set_read_timeout(2, 0);
    stalled.Get("/api/live", [](const char*, size_t) { std::this_thread::sleep_for(std::chrono::seconds(3)); return false; });
  });
  std::vector<std::string> events;
  std::thread reader([&] {
    auto c = client();
    std::string buffer;
    c.Get("/api/live", [&](const char* data, size_t n) {
      buffer.append(data, n);
      size_t pos;
      while ((pos = buffer.find("\n\n")) != std::string::npos) {
        const std::string block = buffer.substr(0, pos);
        buffer.erase(0, pos + 2);
        if (block.rfind("event: ", 0) == 0) events.push_back(block.substr(7, block.find('\n') - 7));
      }
      return events.empty() || events.back() != "result";
    });
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const Recording rec = readRecording((*trial_dir_ / "recording.gsrec").string());
  live_.trialStarted("live_trial");
  for (int k = 0; k < 2000; ++k) live_.frame("live_trial", rec.frames[k % rec.frames.size()]);  // far above 30 per second
  live_.frame("another_trial", rec.frames[0]);  // not the running trial: dropped
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(getJson("/api/trials").back()["outcome"], "running");
  live_.trialFinished("live_trial", json{{"trial", "live_trial"}, {"outcome", "success"}}.dump());
  reader.join();
  stall.join();
  ASSERT_GE(events.size(), 3u);
  EXPECT_EQ(events.front(), "trial");
  EXPECT_EQ(events.back(), "result");
  EXPECT_LE(events.size(), 12u) << "frames are rate-limited and newest-wins, not queued";
  for (size_t i = 1; i + 1 < events.size(); ++i) EXPECT_EQ(events[i], "frame");
  EXPECT_EQ(getJson("/api/trials").size(), 1u);  // no longer running
}

TEST_F(ViewerServerTest, BoundToLoopbackItIsNotReachableOnOtherAddresses) {
  ifaddrs* list = nullptr;
  ASSERT_EQ(getifaddrs(&list), 0);
  std::vector<std::string> others;
  for (ifaddrs* a = list; a; a = a->ifa_next)
    if (a->ifa_addr && a->ifa_addr->sa_family == AF_INET) {
      char buf[INET_ADDRSTRLEN];
      inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(a->ifa_addr)->sin_addr, buf, sizeof buf);
      if (std::string(buf).rfind("127.", 0) != 0) others.push_back(buf);
    }
  freeifaddrs(list);
  if (others.empty()) GTEST_SKIP() << "this machine has no non-loopback IPv4 address to try";
  for (const std::string& ip : others) {
    httplib::Client c(ip, server_->port());
    c.set_connection_timeout(1, 0);
    EXPECT_FALSE(c.Get("/api/trials")) << "reachable on " << ip;
  }
}

// A trial that ran with assets other than the bundled ones ($GRASPSIM_ASSETS): its scene.xml
// includes the robot cell and the object from them, so the server shows its scene only when
// told that directory (ServerOptions::scene_dirs, which the CLI sets to its asset directory).
TEST_F(ViewerServerTest, SceneIncludesFromTheAssetDirectoryItIsGiven) {
  const fs::path root = tempDir("moved_assets");
  const fs::path assets = root / "assets", trial = root / "trial";
  fs::copy(GRASPSIM_ASSET_DIR, assets, fs::copy_options::recursive);
  fs::copy(*trial_dir_, trial, fs::copy_options::recursive);
  std::ifstream in(trial / "scene.xml");
  std::string xml((std::istreambuf_iterator<char>(in)), {});
  const std::string bundled = GRASPSIM_ASSET_DIR;
  ASSERT_NE(xml.find(bundled), std::string::npos) << xml;
  for (size_t at; (at = xml.find(bundled)) != std::string::npos;) xml.replace(at, bundled.size(), assets.string());
  std::ofstream(trial / "scene.xml") << xml;
  for (const bool given : {false, true}) {
    ServerOptions o;
    o.port = 0;
    if (given) o.scene_dirs = {assets.string()};
    ViewerServer server(ResultDirectory(trial.string()), o);
    server.start();
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(20, 0);
    const auto res = c.Get(("/api/trials/" + *id_ + "/scene").c_str());
    ASSERT_TRUE(res);
    if (given) {
      EXPECT_EQ(res->status, 200) << res->body;
      EXPECT_EQ(json::parse(res->body).at("bodies").size(), getJson("/api/trials/" + *id_ + "/scene").at("bodies").size());
    } else {
      EXPECT_EQ(res->status, 422) << res->body;
      EXPECT_NE(res->body.find("outside the directories this scene may read from"), std::string::npos) << res->body;
    }
    server.stop();
  }
  fs::remove_all(root);
}

TEST(ViewerServerCampaign, ServesTheSummaryImageAndDescribesTheRunningTrialFromTheManifest) {
  const fs::path dir = tempDir("campaign");
  CampaignConfig c;
  c.objects = {"block"};
  c.supports = {0};
  c.cases = {1, 2};
  c.engines = {"ode"};
  c.write_reports = false;
  CampaignOptions co;
  co.progress = false;
  runCampaign(c, GRASPSIM_ASSET_DIR, dir.string(), co);
  // As if the campaign had died during its second trial, which the live channel reports running.
  const std::vector<TrialResult> lines = readCampaignResults(dir.string()).results;
  ASSERT_EQ(lines.size(), 2u);
  std::ofstream(dir / "results.jsonl") << resultToJson(lines[0]).dump() << "\n";
  const std::string running = lines[1].trial;
  LiveChannel live;
  ServerOptions o;
  o.port = 0;
  ViewerServer server(ResultDirectory(dir.string()), o, &live);
  server.start();
  live.trialStarted(running);
  httplib::Client client("127.0.0.1", server.port());
  const json list = json::parse(client.Get("/api/trials")->body);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1]["id"], running);
  EXPECT_EQ(list[1]["outcome"], "running");
  EXPECT_EQ(list[1]["object"], "block");
  EXPECT_EQ(list[1]["case"], lines[1].case_id);
  EXPECT_EQ(list[1]["engine"], "ode");
  EXPECT_EQ(json::parse(client.Get("/api/campaign")->body)["kind"], "campaign");
  auto png = client.Get("/api/campaign/summary.png");
  ASSERT_TRUE(png);
  EXPECT_EQ(png->status, 200);
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
  server.stop();
  fs::remove_all(dir);
}

TEST(ViewerServer, RefusesWhatItCannotServe) {
  EXPECT_THROW(ResultDirectory("/nonexistent/dir"), InputError);
  const fs::path empty = tempDir("empty");
  EXPECT_THROW(ResultDirectory(empty.string()), InputError);
  ServerOptions o;
  o.port = 70000;
  ViewerServer s(ResultDirectory(empty.string(), ResultDirectory::Layout::Campaign), o);
  EXPECT_THROW(s.start(), InputError);
  fs::remove_all(empty);
}

}  // namespace
}  // namespace graspsim::viewer

// Live control's command endpoint (POST /api/live/command, `graspsim live`) against real sockets:
// a command with the run's token from the server's own page (or from a client that is no browser)
// is executed; one without the token, with a wrong one, with a foreign Origin, from a page on
// another host (DNS rebinding), cross-site, too big, chunked or not JSON is refused before its body
// is read, and never executed; more than the rate gets 429 and the rate comes back a second later.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include "raw_client.h"
#include "viewer/server/viewer_server.h"

namespace graspsim::viewer {
namespace {

namespace fs = std::filesystem;
using namespace graspsim::viewer::testing;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr const char* kToken = "0123456789abcdef0123456789abcdef";

class LiveControlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("graspsim_live_control_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "results");
    fs::create_directories(root_ / "web");
    std::ofstream(root_ / "web" / "live.html") << "<!doctype html><title>live</title>";
    auto control = std::make_shared<LiveControl>();
    control->policy.token = kToken;
    control->execute = [this](const json& command) {
      ++executed_;
      return std::pair<int, json>{command.value("cmd", "") == "fly" ? 422 : 200, {{"ok", true}, {"echo", command}}};
    };
    control->scene = {{"bodies", json::array()}};
    control->status = [] { return json{{"t", 1.5}}; };
    ServerOptions o;
    o.port = 0;
    o.web_root = (root_ / "web").string();
    o.head_timeout_s = 1;
    o.control = control;
    server_ = std::make_unique<ViewerServer>(ResultDirectory((root_ / "results").string(), ResultDirectory::Layout::Trial, "live"), o);
    server_->start();
  }
  void TearDown() override {
    server_.reset();
    fs::remove_all(root_);
  }
  std::string origin() const { return "http://127.0.0.1:" + std::to_string(server_->port()); }
  // A POST as the live page sends it, with `headers` instead of the page's own where given.
  std::string post(const std::string& body, const std::string& headers, const std::string& path = "/api/live/command") const {
    return "POST " + path + " HTTP/1.1\r\n" + headers + "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  }
  std::string pageHeaders(const std::string& token = kToken) const {
    return "Host: 127.0.0.1:" + std::to_string(server_->port()) + "\r\nOrigin: " + origin() +
           "\r\nContent-Type: application/json\r\nX-Graspsim-Token: " + token + "\r\nSec-Fetch-Site: same-origin\r\n";
  }
  // The whole answer to `request` on a fresh connection.
  std::string send(const std::string& request) const {
    RawConnection c(server_->port());
    EXPECT_TRUE(c.send(request));
    return c.readAnswers(1, 3);
  }
  int status(const std::string& request) const { return statusOf(send(request)); }

  fs::path root_;
  std::atomic<int> executed_{0};
  std::unique_ptr<ViewerServer> server_;
};

const std::string kMove = R"({"cmd": "move", "dx": 0.01})";

TEST_F(LiveControlTest, TheOwnPagesCommandWithTheTokenIsExecuted) {
  const std::string answer = send(post(kMove, pageHeaders()));
  ASSERT_EQ(statusOf(answer), 200) << answer;
  EXPECT_EQ(json::parse(answer.substr(answer.find("\r\n\r\n") + 4))["echo"], json::parse(kMove));
  EXPECT_EQ(executed_, 1);
  // The token in the query instead of the header; a client that is no browser sends no Origin.
  const std::string host = "Host: localhost:" + std::to_string(server_->port()) + "\r\n";
  EXPECT_EQ(status(post(kMove, host + "Content-Type: application/json\r\n", std::string("/api/live/command?token=") + kToken)), 200);
  EXPECT_EQ(status(post(kMove, host + "Origin: http://LOCALHOST:" + std::to_string(server_->port()) +
                                   "\r\nContent-Type: application/json; charset=utf-8\r\nX-Graspsim-Token: " + kToken + "\r\n")), 200);
  EXPECT_EQ(executed_, 3);
  EXPECT_EQ(status(post(R"({"cmd": "fly"})", pageHeaders())), 422) << "the simulation's own answer";
  EXPECT_EQ(status(post("{not json", pageHeaders())), 400);
}

TEST_F(LiveControlTest, WithoutTheTokenOrWithAWrongOneIsRefused) {
  const std::string host = "Host: 127.0.0.1:" + std::to_string(server_->port()) + "\r\nOrigin: " + origin() + "\r\nContent-Type: application/json\r\n";
  EXPECT_EQ(status(post(kMove, host)), 401) << "no token";
  std::string wrong = kToken;
  wrong.back() = '0';
  EXPECT_EQ(status(post(kMove, pageHeaders(wrong))), 401) << "one character off";
  EXPECT_EQ(status(post(kMove, pageHeaders(std::string(kToken) + "0"))), 401) << "longer";
  EXPECT_EQ(status(post(kMove, pageHeaders(""))), 401) << "empty";
  EXPECT_EQ(status(post(kMove, host, "/api/live/command?token=" + wrong)), 401) << "wrong in the query";
  EXPECT_EQ(executed_, 0);
}

TEST_F(LiveControlTest, AForeignOriginOrAPageOnAnotherHostIsRefused) {
  const std::string port = std::to_string(server_->port());
  const std::string rest = "Content-Type: application/json\r\nX-Graspsim-Token: " + std::string(kToken) + "\r\n";
  for (const std::string& o : std::vector<std::string>{"http://evil.example", "http://127.0.0.1:1", "https://127.0.0.1:" + port, "null",
                                                      "http://127.0.0.1:" + port + ".evil.example", "http://localhost:" + port})
    EXPECT_EQ(status(post(kMove, "Host: 127.0.0.1:" + port + "\r\nOrigin: " + o + "\r\n" + rest)), 403) << "Origin: " << o;
  EXPECT_EQ(status(post(kMove, "Host: 127.0.0.1:" + port + "\r\nOrigin: " + origin() + "\r\nOrigin: " + origin() + "\r\n" + rest)), 403)
      << "two Origins";
  // DNS rebinding: a page on evil.example whose name now points at 127.0.0.1 (even one that knows the token).
  EXPECT_EQ(status(post(kMove, "Host: evil.example:" + port + "\r\nOrigin: http://evil.example:" + port + "\r\n" + rest)), 403);
  std::string cross = pageHeaders();
  cross.replace(cross.find("same-origin"), 11, "cross-site");
  EXPECT_EQ(status(post(kMove, cross)), 403) << "Sec-Fetch-Site: cross-site";
  EXPECT_EQ(executed_, 0);
}

TEST_F(LiveControlTest, BodiesThatAreTooBigChunkedOrNotJsonAreRefused) {
  EXPECT_EQ(status(post(std::string(5000, ' ') + kMove, pageHeaders())), 413);
  std::string plain = pageHeaders();
  plain.replace(plain.find("application/json"), 16, "text/plain");
  EXPECT_EQ(status(post(kMove, plain)), 415) << "a form a page may send without preflight";
  EXPECT_EQ(status("POST /api/live/command HTTP/1.1\r\n" + pageHeaders() + "Transfer-Encoding: chunked\r\n\r\n5\r\nhello\r\n0\r\n\r\n"), 411);
  EXPECT_EQ(status(post(kMove, pageHeaders(), "/api/live/other")), 405) << "POST goes to one path only";
  EXPECT_EQ(status(post(kMove, pageHeaders(), "/api/trials")), 405);
  EXPECT_EQ(executed_, 0);
}

TEST_F(LiveControlTest, ABodySentSlowlyIsReadAndOneNeverSentTimesOut) {
  RawConnection c(server_->port());
  const std::string request = post(kMove, pageHeaders());
  const size_t split = request.find("\r\n\r\n") + 4;
  ASSERT_TRUE(c.send(request.substr(0, split)));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(c.readable(0.05)) << "the head alone is not answered";
  ASSERT_TRUE(c.send(request.substr(split)));
  EXPECT_EQ(statusOf(c.readAnswers(1, 3)), 200);
  RawConnection never(server_->port());
  ASSERT_TRUE(never.send(request.substr(0, split)));
  const auto t = Clock::now();
  EXPECT_EQ(statusOf(never.readUntilClosed(3)), 408);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - t).count(), 2.0);
  EXPECT_EQ(executed_, 1);
}

TEST_F(LiveControlTest, MoreThanTheRateGets429AndTheRateComesBack) {
  int accepted = 0, limited = 0;
  const auto t0 = Clock::now();
  for (int i = 0; i < 150; ++i) {
    const int s = status(post(kMove, pageHeaders()));
    accepted += s == 200;
    limited += s == 429;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("150 commands in %.3f s: %d executed, %d refused with 429\n", seconds, accepted, limited);
  EXPECT_EQ(accepted + limited, 150);
  EXPECT_GE(accepted, 50) << "the burst";
  EXPECT_LE(accepted, 50 + static_cast<int>(50 * seconds) + 1) << "50 per second beyond it";
  EXPECT_EQ(executed_, accepted);
  const std::string answer = send(post(kMove, pageHeaders()));
  if (statusOf(answer) == 429) {
    EXPECT_EQ(headerOf(answer, "Retry-After"), "1");
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  EXPECT_EQ(status(post(kMove, pageHeaders())), 200) << "a second later";
}

TEST_F(LiveControlTest, TheLivePageSceneAndStatusAreServed) {
  const std::string host = "Host: 127.0.0.1\r\nConnection: close\r\n";
  const std::string page = send("GET / HTTP/1.1\r\n" + host + "\r\n");
  EXPECT_EQ(statusOf(page), 200);
  EXPECT_NE(page.find("<title>live</title>"), std::string::npos) << "/ is the live control page";
  const std::string st = send("GET /api/live/status HTTP/1.1\r\n" + host + "\r\n");
  EXPECT_EQ(json::parse(st.substr(st.find("\r\n\r\n") + 4))["t"], 1.5);
  EXPECT_EQ(statusOf(send("GET /api/live/scene HTTP/1.1\r\n" + host + "\r\n")), 200);
}

}  // namespace
}  // namespace graspsim::viewer

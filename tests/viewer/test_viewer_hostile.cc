// The viewer server against a hostile page or local process (each attack of the reliability
// checklist, on a real server on an ephemeral loopback port): DNS-rebound Host names, byte-range
// amplification, idle and trickling connections, an endless header line, and a refused request's
// body sent as a second request. Each test shows the refusal, or a normal request answered within
// a second while the attack is on, with this process's memory (it hosts the server) bounded.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>
#include <vector>

#include "raw_client.h"
#include "viewer/server/viewer_server.h"

// Last: httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names.
#include <httplib.h>

namespace graspsim::viewer {
namespace {

namespace fs = std::filesystem;
using namespace graspsim::viewer::testing;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string get(const std::string& path, const std::string& more_headers = "") {
  return "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + more_headers + "\r\n";
}

class HostileClientsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("graspsim_hostile_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "results");
    fs::create_directories(root_ / "web");
    std::ofstream(root_ / "web" / "index.html") << "<!doctype html><title>viewer</title>";
    for (size_t i = 0; i < big_.size(); ++i) big_[i] = static_cast<char>(i * 7 % 251);  // 512 KiB, like a report image
    std::ofstream(root_ / "web" / "big.bin", std::ios::binary) << big_;
  }
  void TearDown() override {
    server_.reset();
    fs::remove_all(root_);
  }
  void start(ServerOptions o = {}) {
    o.port = 0;
    o.web_root = (root_ / "web").string();
    server_ = std::make_unique<ViewerServer>(ResultDirectory((root_ / "results").string(), ResultDirectory::Layout::Trial, "t"), o);
    server_->start();
  }
  int port() const { return server_->port(); }
  // A request as the viewer makes it, on a fresh connection: its status and how long it took [s].
  std::pair<int, double> normalRequest() const {
    httplib::Client c("127.0.0.1", port());
    c.set_connection_timeout(3, 0);
    c.set_read_timeout(3, 0);
    const auto t = Clock::now();
    auto res = c.Get("/api/campaign");
    return {res ? res->status : 0, secondsSince(t)};
  }
  // How many of `connections` the server has closed.
  static int closedCount(const std::vector<std::unique_ptr<RawConnection>>& connections) {
    int closed = 0;
    for (const auto& c : connections) closed += c->closedByServer(0.02);
    return closed;
  }

  fs::path root_;
  std::string big_ = std::string(512 * 1024, '\0');
  std::unique_ptr<ViewerServer> server_;
};

TEST_F(HostileClientsTest, OnlyExactLoopbackHostNamesAreAnswered) {
  start();
  // A page whose domain is rebound to 127.0.0.1 sends its own name as Host.
  for (const std::string host : {"127.evil.example", "127.0.0.1.evil.example", "127.1", "127.0.0.01", "0x7f.0.0.1", "0177.0.0.1",
                                 "2130706433", "localhost.evil.example", "evil.localhost", "localhost.", "[::1].evil", "[::2]",
                                 "::1", "127.0.0.1:", "127.0.0.1:99999", "127.0.0.1:80:80", "127.0.0.1:8a", "[::1]x", ""}) {
    RawConnection c(port());
    ASSERT_TRUE(c.send("GET /api/campaign HTTP/1.1\r\nHost: " + host + "\r\n\r\n"));
    const std::string answer = c.readUntilClosed(2);
    EXPECT_EQ(statusOf(answer), 403) << "Host: " << host;
    EXPECT_EQ(headerOf(answer, "Connection"), "close") << host;
  }
  for (const std::string host : {"localhost", "LocalHost:8080", "127.0.0.1", "127.0.0.1:8080", "127.255.255.254:1", "[::1]", "[::1]:65535"}) {
    RawConnection c(port());
    ASSERT_TRUE(c.send("GET /api/campaign HTTP/1.1\r\nHost: " + host + "\r\nConnection: close\r\n\r\n"));
    EXPECT_EQ(statusOf(c.readUntilClosed(2)), 200) << "Host: " << host;
  }
  for (const std::string head : {"GET /api/campaign HTTP/1.1\r\n\r\n", "GET /api/campaign HTTP/1.1\r\nHost: 127.0.0.1\r\nHost: evil\r\n\r\n"}) {
    RawConnection c(port());
    ASSERT_TRUE(c.send(head));
    EXPECT_EQ(statusOf(c.readUntilClosed(2)), 400) << "no Host, or two";
  }
}

TEST_F(HostileClientsTest, ManyByteRangesGetTheWholeBodyOnceAndOneRangeItsBytes) {
  start();
  std::string ranges = "bytes=0-";
  for (int i = 1; i < 2500; ++i) ranges += ",0-";  // each the whole file: 2500 x 512 KiB = 1.3 GB on cpp-httplib 0.11.4
  ASSERT_TRUE(resetPeak());
  const Memory before = memoryNow();
  {
    RawConnection c(port());
    ASSERT_TRUE(c.send(get("/big.bin", "Range: " + ranges + "\r\n")));
    const std::string answer = c.readAnswers(1, 5);
    ASSERT_EQ(statusOf(answer), 200);
    ASSERT_EQ(headerOf(answer, "Content-Length"), std::to_string(big_.size()));
    EXPECT_EQ(answer.substr(answer.find("\r\n\r\n") + 4), big_);
  }
  EXPECT_LT(memoryNow().peak_mib - before.rss_mib, 16) << "the answer is built once";
  auto one = [&](const std::string& range) {
    RawConnection c(port());
    EXPECT_TRUE(c.send(get("/big.bin", range)));
    return c.readAnswers(1, 5);
  };
  const std::string part = one("Range: bytes=100-199\r\n");
  EXPECT_EQ(statusOf(part), 206);
  EXPECT_EQ(headerOf(part, "Content-Range"), "bytes 100-199/" + std::to_string(big_.size()));
  EXPECT_EQ(part.substr(part.find("\r\n\r\n") + 4), big_.substr(100, 100));
  const std::string tail = one("Range: bytes=-10\r\n");
  EXPECT_EQ(statusOf(tail), 206);
  EXPECT_EQ(tail.substr(tail.find("\r\n\r\n") + 4), big_.substr(big_.size() - 10));
  for (const std::string several : {"Range: bytes=1-2,4-5\r\n", "Range: bytes=1-2\r\nRange: bytes=4-5\r\n", "Range: bytes=5-1\r\n", "Range: pages=1\r\n"}) {
    const std::string whole = one(several);
    EXPECT_EQ(statusOf(whole), 200) << several;
    EXPECT_EQ(headerOf(whole, "Content-Length"), std::to_string(big_.size())) << several;
  }
}

TEST_F(HostileClientsTest, IdleAndHalfSentConnectionsOfOneClientDoNotDelayAnother) {
  start();
  const Memory before = memoryNow();
  std::vector<std::unique_ptr<RawConnection>> attack;
  for (int i = 0; i < 200; ++i) {
    attack.push_back(std::make_unique<RawConnection>(port()));
    ASSERT_TRUE(attack.back()->ok());
    if (i % 2) attack.back()->send("GET /api/campaign HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ");  // never finished
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto [status, seconds] = normalRequest();
  EXPECT_EQ(status, 200);
  EXPECT_LT(seconds, 1.0) << "with 200 idle and half-sent connections open (cpp-httplib 0.11.4's own accept loop: 2-3 s with 40, no answer within 3 s with 200)";
  // The server holds at most 32 connections per client: the oldest waiting ones made room.
  EXPECT_GE(closedCount(attack), 200 - 32);
  EXPECT_LT(memoryNow().rss_mib - before.rss_mib, 8);
}

TEST_F(HostileClientsTest, ConnectionsAreBoundedInAllAcrossClients) {
  ServerOptions o;
  o.max_connections = 24;
  o.max_connections_per_client = 8;
  start(o);
  std::vector<std::unique_ptr<RawConnection>> attack;
  for (int client = 2; client < 12; ++client)  // ten local clients: 127.0.0.2 .. 127.0.0.11
    for (int i = 0; i < 8; ++i) {
      attack.push_back(std::make_unique<RawConnection>(port(), "127.0.0." + std::to_string(client)));
      ASSERT_TRUE(attack.back()->ok());
    }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto [status, seconds] = normalRequest();
  EXPECT_EQ(status, 200);
  EXPECT_LT(seconds, 1.0);
  EXPECT_GE(closedCount(attack), 80 - 24);
}

// Live streams each hold a worker for as long as their client stays.
std::vector<std::unique_ptr<RawConnection>> openStreams(int port, int count) {
  std::vector<std::unique_ptr<RawConnection>> streams;
  for (int i = 0; i < count; ++i) {
    streams.push_back(std::make_unique<RawConnection>(port));
    EXPECT_TRUE(streams.back()->send(get("/api/live")));
    EXPECT_TRUE(streams.back()->readable(2)) << "stream " << i << " answered";
  }
  return streams;
}

TEST_F(HostileClientsTest, LiveStreamsAreLimitedAndLeaveWorkersForOtherRequests) {
  ServerOptions o;
  o.threads = 8;  // live streams: at most 8 - 4
  start(o);
  const auto streams = openStreams(port(), 4);
  RawConnection fifth(port());
  ASSERT_TRUE(fifth.send(get("/api/live")));
  EXPECT_EQ(statusOf(fifth.readAnswers(1, 2)), 503) << "refused, not queued";
  const auto [status, seconds] = normalRequest();
  EXPECT_EQ(status, 200);
  EXPECT_LT(seconds, 1.0);
}

TEST_F(HostileClientsTest, WhenEveryConnectionIsBusyANewOneGets503AndIsClosed) {
  ServerOptions o;
  o.threads = 8;
  o.max_connections = 4;
  start(o);
  const auto streams = openStreams(port(), 4);  // nothing waiting that could make room
  RawConnection late(port());
  bool closed = false;
  const std::string answer = late.readUntilClosed(2, &closed);
  EXPECT_EQ(statusOf(answer), 503);
  EXPECT_EQ(headerOf(answer, "Connection"), "close");
  EXPECT_TRUE(closed);
}

TEST_F(HostileClientsTest, ARequestHeadMustArriveWholeWithinItsDeadline) {
  ServerOptions o;
  o.head_timeout_s = 1;
  start(o);
  RawConnection trickle(port());
  const auto t = Clock::now();
  const std::string head = get("/api/campaign", "X-Slow: " + std::string(100, 'a') + "\r\n");
  for (size_t i = 0; i < head.size() && !trickle.readable(0.05); ++i) ASSERT_TRUE(trickle.send(head.substr(i, 1)));  // one byte per 50 ms
  bool closed = false;
  const std::string answer = trickle.readUntilClosed(2, &closed);
  EXPECT_EQ(statusOf(answer), 408);
  EXPECT_TRUE(closed);
  // Sending the whole head would take 7 s; the deadline counts from the accept, not the last byte.
  EXPECT_GE(secondsSince(t), 0.9);
  EXPECT_LT(secondsSince(t), 2.5) << "cut at the deadline although bytes kept coming";
  RawConnection idle(port());
  const auto t_idle = Clock::now();
  EXPECT_EQ(idle.readUntilClosed(3, &closed), "") << "an idle connection is closed without an answer";
  EXPECT_TRUE(closed);
  EXPECT_GE(secondsSince(t_idle), 0.9);
  EXPECT_LT(secondsSince(t_idle), 2.5);
}

TEST_F(HostileClientsTest, AnEndlessHeaderLineIsRefusedAfterTheHeadLimitWithMemoryBounded) {
  start();
  ASSERT_TRUE(resetPeak());
  const Memory before = memoryNow();
  RawConnection c(port());
  ASSERT_TRUE(c.send("GET /api/campaign HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Long: "));
  const std::string chunk(64 * 1024, 'a');
  size_t sent = 0;
  // Up to 64 MiB, until the server answers (or closes). The kernel's socket buffers take a few
  // MiB before the server reads any of it, so `sent` says only that it was cut off early.
  while (sent < (64u << 20) && !c.readable(0.001) && c.send(chunk)) sent += chunk.size();
  const std::string answer = c.readUntilClosed(2);
  EXPECT_EQ(statusOf(answer), 431);
  EXPECT_LT(sent, 16u << 20) << "cut off long before 64 MiB (cpp-httplib 0.11.4 reads and buffers it all)";
  EXPECT_LT(memoryNow().peak_mib - before.rss_mib, 8);
  // Too many fields, and an overlong request line, are refused the same way.
  std::string fields;
  for (int i = 0; i < 65; ++i) fields += "X-H" + std::to_string(i) + ": v\r\n";
  RawConnection many(port());
  ASSERT_TRUE(many.send(get("/api/campaign", fields)));
  EXPECT_EQ(statusOf(many.readUntilClosed(2)), 431);
  RawConnection line(port());
  ASSERT_TRUE(line.send(get("/api/" + std::string(9000, 'a'))));
  EXPECT_EQ(statusOf(line.readUntilClosed(2)), 414);
  EXPECT_EQ(normalRequest().first, 200);
}

TEST_F(HostileClientsTest, ARefusedRequestsBodyIsNeverReadAsTheNextRequest) {
  start();
  const std::string smuggled = get("/api/smuggled");
  const std::string length = "Content-Length: " + std::to_string(smuggled.size()) + "\r\n";
  for (const std::string& head : std::vector<std::string>{"GET /api/campaign HTTP/1.1\r\nHost: 127.0.0.1\r\n" + length + "\r\n",
                                 "POST /api/campaign HTTP/1.1\r\nHost: 127.0.0.1\r\n" + length + "\r\n",
                                 "GET /api/campaign HTTP/1.1\r\nHost: 127.0.0.1\r\nTransfer-Encoding: chunked\r\n\r\n"}) {
    RawConnection c(port());
    ASSERT_TRUE(c.send(head));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the body in its own segment, after the head was read
    c.send(smuggled);
    bool closed = false;
    const auto t = Clock::now();
    const std::string answer = c.readUntilClosed(3, &closed);
    EXPECT_EQ(answerCount(answer), 1) << head << answer;
    EXPECT_TRUE(statusOf(answer) == 413 || statusOf(answer) == 405) << answer;
    EXPECT_EQ(headerOf(answer, "Connection"), "close");
    EXPECT_TRUE(closed) << "the server closes the connection";
    EXPECT_LT(secondsSince(t), 1.5);
  }
}

TEST_F(HostileClientsTest, KeptAliveAndPipelinedRequestsAreStillServedInOrder) {
  start();
  RawConnection c(port());
  ASSERT_TRUE(c.send(get("/api/campaign") + get("/index.html")));  // two requests in one write
  const std::string two = c.readAnswers(2, 3);
  ASSERT_EQ(answerCount(two), 2) << two;
  EXPECT_EQ(statusOf(two), 200);
  EXPECT_NE(two.find("<!doctype html><title>viewer</title>"), std::string::npos);
  EXPECT_LT(two.find("\"kind\""), two.find("<!doctype html>")) << "answers in request order";
  ASSERT_TRUE(c.send(get("/api/nothing")));  // the connection stays open after them, and after a 404
  EXPECT_EQ(statusOf(c.readAnswers(1, 3)), 404);
  ASSERT_TRUE(c.send(get("/api/campaign")));
  EXPECT_EQ(statusOf(c.readAnswers(1, 3)), 200);
}

}  // namespace
}  // namespace graspsim::viewer

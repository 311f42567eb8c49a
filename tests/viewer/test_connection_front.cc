// The viewer server's own request reading, piece by piece: the head scanner's limits as bytes
// arrive, the head parser, graspsim's admission rules, loopback names, and the connection front's
// bounded queue and per-connection request limit with a worker that waits on the test.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "raw_client.h"
#include "viewer/server/connection_front.h"
#include "viewer/server/loopback.h"
#include "viewer/server/request_head.h"
#include "viewer/server/request_policy.h"

namespace graspsim::viewer {
namespace {

using namespace graspsim::viewer::testing;

// Feeds `bytes` to a scanner `step` bytes at a time: the head's length, or the refusal's status.
std::pair<size_t, int> scanInSteps(const std::string& bytes, size_t step, HeadLimits limits = {}) {
  HeadScanner scanner(limits);
  std::optional<HeadError> error;
  for (size_t n = step; ; n += step) {
    const size_t length = scanner.scan(std::string_view(bytes).substr(0, std::min(n, bytes.size())), error);
    if (error) return {0, error->status};
    if (length || n >= bytes.size()) return {length, 0};
  }
}

TEST(HeadScanner, FindsTheHeadsEndHoweverTheBytesAreSplit) {
  const std::string head = "GET /api/trials HTTP/1.1\r\nHost: 127.0.0.1\r\nAccept: */*\r\n\r\n";
  for (size_t step : {1, 2, 7, 1000}) EXPECT_EQ(scanInSteps(head + "GET /next", step).first, head.size()) << step;
  EXPECT_EQ(scanInSteps("GET / HTTP/1.1\r\nHost: x\r\n", 1).first, 0u) << "incomplete";
}

TEST(HeadScanner, RefusesAsSoonAsALimitIsPassedBeforeTheRestArrives) {
  HeadLimits small;
  small.max_request_line = 64;
  small.max_field_line = 32;
  small.max_head = 256;
  small.max_fields = 4;
  // No line end yet: the limits apply to the partial line already.
  EXPECT_EQ(scanInSteps("GET /" + std::string(100, 'a'), 1, small).second, 414);
  EXPECT_EQ(scanInSteps("GET / HTTP/1.1\r\nX-Long: " + std::string(100, 'a'), 1, small).second, 431);
  std::string fields = "GET / HTTP/1.1\r\n";
  for (int i = 0; i < 5; ++i) fields += "X-" + std::to_string(i) + ": v\r\n";
  EXPECT_EQ(scanInSteps(fields + "\r\n", 1, small).second, 431) << "five fields, four allowed";
  std::string big = "GET / HTTP/1.1\r\n";
  while (big.size() < 300) big += "X: " + std::string(20, 'v') + "\r\n";
  small.max_fields = 100;
  EXPECT_EQ(scanInSteps(big, 1, small).second, 431) << "the head as a whole";
  EXPECT_EQ(scanInSteps("GET / HTTP/1.1\nHost: x\n\n", 1).second, 400) << "bare LF";
  EXPECT_EQ(scanInSteps("\r\nGET / HTTP/1.1\r\n\r\n", 1).second, 400) << "no request line";
}

TEST(ParseHead, AcceptsWellFormedHeadsAndWritesThemBackTheSame) {
  HeadError error;
  const std::string text = "GET /api/trials?x=1 HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nX-Empty: \r\nAccept:  text/html \r\n\r\n";
  const auto head = parseHead(text, error);
  ASSERT_TRUE(head) << error.message;
  EXPECT_EQ(head->method, "GET");
  EXPECT_EQ(head->target, "/api/trials?x=1");
  EXPECT_EQ(head->values("host"), std::vector<std::string>{"127.0.0.1:8080"});
  EXPECT_EQ(head->values("Accept"), std::vector<std::string>{"text/html"});
  EXPECT_EQ(head->serialize(), "GET /api/trials?x=1 HTTP/1.1\r\nHost: 127.0.0.1:8080\r\nX-Empty: \r\nAccept: text/html\r\n\r\n");
}

TEST(ParseHead, RefusesMalformedRequestLinesAndFields) {
  const std::vector<std::pair<std::string, int>> bad = {
      {"GET  / HTTP/1.1\r\n\r\n", 400},            {"GET / HTTP/1.1 x\r\n\r\n", 400},
      {"GET http://evil/ HTTP/1.1\r\n\r\n", 400},  {"GE(T / HTTP/1.1\r\n\r\n", 400},
      {"GET / HTTP/2.0\r\n\r\n", 505},             {"GET / FTP\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\n Folded: x\r\n\r\n", 400}, {"GET / HTTP/1.1\r\nNo Colon\r\n\r\n", 400},
      {"GET / HTTP/1.1\r\nBad Name: x\r\n\r\n", 400}, {std::string("GET / HTTP/1.1\r\nX: a\0b\r\n\r\n", 27), 400},
      {"GET /\x7f HTTP/1.1\r\n\r\n", 400}};
  for (const auto& [text, status] : bad) {
    HeadError error;
    EXPECT_FALSE(parseHead(text, error)) << text;
    EXPECT_EQ(error.status, status) << text;
  }
}

RequestHead headOf(const std::string& text) {
  HeadError error;
  auto head = parseHead(text, error);
  EXPECT_TRUE(head) << error.message;
  return head ? *head : RequestHead{};
}

TEST(AdmitRequest, ServesBodylessGetAndHeadAndRewritesWhatTheRouterMustNotTrust) {
  RequestHead h = headOf("GET /x HTTP/1.1\r\nHost: localhost\r\nContent-Length: 0\r\nREMOTE_ADDR: 10.0.0.1\r\nExpect: 100-continue\r\nRange: bytes=0-9\r\n\r\n");
  EXPECT_FALSE(admitRequest(h, true));
  EXPECT_EQ(h.serialize(), "GET /x HTTP/1.1\r\nHost: localhost\r\nRange: bytes=0-9\r\n\r\n");
  for (const std::string range : {"bytes=0-1,2-3", "bytes=3-2", "bytes=a-", "bytes=-", "bytes = 0-1", "bytes=1234567890123456-"}) {
    RequestHead r = headOf("HEAD /x HTTP/1.1\r\nHost: localhost\r\nRange: " + range + "\r\n\r\n");
    EXPECT_FALSE(admitRequest(r, true));
    EXPECT_TRUE(r.values("Range").empty()) << range << ": not one byte range, so the whole answer";
  }
  const std::vector<std::pair<std::string, int>> refused = {
      {"POST /x HTTP/1.1\r\nHost: localhost\r\n\r\n", 405},
      {"OPTIONS /x HTTP/1.1\r\nHost: localhost\r\n\r\n", 405},
      {"GET /x HTTP/1.1\r\nHost: localhost\r\nContent-Length: 5\r\n\r\n", 413},
      {"GET /x HTTP/1.1\r\nHost: localhost\r\nContent-Length: 0\r\nContent-Length: 5\r\n\r\n", 413},
      {"GET /x HTTP/1.1\r\nHost: localhost\r\nTransfer-Encoding: chunked\r\n\r\n", 413},
      {"GET /x HTTP/1.1\r\nHost: 127.evil.example\r\n\r\n", 403},
      {"GET /x HTTP/1.1\r\n\r\n", 400}};
  for (const auto& [text, status] : refused) {
    RequestHead r = headOf(text);
    const auto refusal = admitRequest(r, true);
    ASSERT_TRUE(refusal) << text;
    EXPECT_EQ(refusal->status, status) << text;
  }
  RequestHead any = headOf("GET /x HTTP/1.1\r\nHost: my-laptop.example:8080\r\n\r\n");
  EXPECT_FALSE(admitRequest(any, false)) << "bound elsewhere (--host), any name";
}

TEST(AdmitRequest, RefusalsCloseTheConnectionAndSayWhy) {
  const std::string answer = refusalAnswer({405, "only GET and HEAD are served"});
  EXPECT_EQ(statusOf(answer), 405);
  EXPECT_EQ(headerOf(answer, "Connection"), "close");
  EXPECT_EQ(headerOf(answer, "Allow"), "GET, HEAD");
  EXPECT_EQ(headerOf(answer, "X-Content-Type-Options"), "nosniff");
  const std::string body = answer.substr(answer.find("\r\n\r\n") + 4);
  EXPECT_EQ(body, "{\"error\":\"only GET and HEAD are served\"}");
  EXPECT_EQ(headerOf(answer, "Content-Length"), std::to_string(body.size()));
}

TEST(Loopback, BindAddressesAreLoopbackOnlyWhenExactlySo) {
  for (const std::string a : {"127.0.0.1", "127.8.9.10", "localhost", "::1", "0:0:0:0:0:0:0:1", "::ffff:127.0.0.1"})
    EXPECT_TRUE(isLoopbackAddress(a)) << a;
  for (const std::string a : {"0.0.0.0", "::", "10.0.0.1", "127.1", "127.0.0.1.nip.io", "::ffff:10.0.0.1", "localhost.", ""})
    EXPECT_FALSE(isLoopbackAddress(a)) << a;
  EXPECT_FALSE(isLoopbackHost("[::ffff:127.0.0.1]")) << "a Host names loopback as [::1] only";
}

// A connection front on its own listening socket whose worker answers with the request's target,
// each request waiting until the test opens the gate.
class FrontTest : public ::testing::Test {
 protected:
  void start(FrontLimits limits) {
    listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    ASSERT_EQ(::bind(listen_fd_, reinterpret_cast<sockaddr*>(&a), len), 0);
    ASSERT_EQ(::listen(listen_fd_, 16), 0);
    ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    front_ = std::make_unique<ConnectionFront>(
        listen_fd_, limits, [](RequestHead& h) { return admitRequest(h, true); },
        [this](int fd, const RequestHead& head, const std::string&, bool last) { return answer(fd, head, last); });
    thread_ = std::thread([this] { front_->run(); });
  }
  void TearDown() override {
    openGate();
    if (front_) front_->stop();
    if (thread_.joinable()) thread_.join();
    front_.reset();
    if (listen_fd_ >= 0) ::close(listen_fd_);
  }
  bool answer(int fd, const RequestHead& head, bool last) {
    std::unique_lock<std::mutex> lock(mutex_);
    ++entered_;
    cv_.notify_all();
    cv_.wait(lock, [&] { return open_; });
    const std::string text = "HTTP/1.1 200 OK\r\nContent-Length: " + std::to_string(head.target.size()) + "\r\n" +
                             (last ? "Connection: close\r\n" : "") + "\r\n" + head.target;
    return ::send(fd, text.data(), text.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(text.size());
  }
  void waitEntered(int n) {
    std::unique_lock<std::mutex> lock(mutex_);
    ASSERT_TRUE(cv_.wait_for(lock, std::chrono::seconds(2), [&] { return entered_ >= n; }));
  }
  void openGate() {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = true;
    cv_.notify_all();
  }
  static std::string request(const std::string& path) { return "GET " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n"; }

  int listen_fd_ = -1, port_ = 0;
  std::unique_ptr<ConnectionFront> front_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  int entered_ = 0;
  bool open_ = false;
};

TEST_F(FrontTest, ABusyServersQueueRefusesWith503InsteadOfGrowing) {
  FrontLimits l;
  l.workers = 1;
  l.max_queued = 1;
  start(l);
  RawConnection served(port_), queued(port_), refused(port_);
  ASSERT_TRUE(served.send(request("/first")));
  waitEntered(1);  // the only worker holds it
  ASSERT_TRUE(queued.send(request("/second")));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(refused.send(request("/third")));
  bool closed = false;
  const std::string no = refused.readUntilClosed(2, &closed);
  EXPECT_EQ(statusOf(no), 503);
  EXPECT_EQ(headerOf(no, "Connection"), "close");
  EXPECT_TRUE(closed);
  openGate();
  const std::string first = served.readAnswers(1, 2), second = queued.readAnswers(1, 2);
  EXPECT_EQ(first.substr(first.find("\r\n\r\n") + 4), "/first");
  EXPECT_EQ(second.substr(second.find("\r\n\r\n") + 4), "/second");
}

TEST_F(FrontTest, AConnectionCarriesAtMostItsRequestLimitThenCloses) {
  FrontLimits l;
  l.max_requests_per_connection = 2;
  start(l);
  openGate();
  {
    RawConnection c(port_);
    ASSERT_TRUE(c.send(request("/a") + request("/b") + request("/c")));
    bool closed = false;
    const std::string answers = c.readUntilClosed(2, &closed);
    EXPECT_EQ(answerCount(answers), 2) << answers;
    EXPECT_NE(answers.find("Connection: close\r\n\r\n/b"), std::string::npos) << "the last one says so";
    EXPECT_TRUE(closed);
  }
  // Once the client has closed its end, the server holds nothing for it.
  for (int i = 0; i < 200 && front_->openConnections() > 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(front_->openConnections(), 0u);
}

}  // namespace
}  // namespace graspsim::viewer

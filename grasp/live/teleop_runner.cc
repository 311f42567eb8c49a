#include "grasp/live/teleop_runner.h"

#include <algorithm>
#include <chrono>

namespace graspsim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr long kMaxStepsPerSlice = 20;  // between two looks at the command queue: commands wait at most this long
constexpr double kMaxLag = 0.1;         // [s] behind the wall clock by more, the simulation stops trying to catch up

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

TeleopRunner::TeleopRunner(TeleopSession& session, double speed, Publish publish)
    : session_(session), speed_(speed), publish_(std::move(publish)) {
  session_.setFrameSink([this](const RecordedFrame& frame) {
    nlohmann::json s = session_.status();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      s["real_time_factor"] = real_time_factor_;
      status_ = s;
    }
    if (publish_) publish_(frame, s);
  });
  status_ = session_.status();
}

TeleopRunner::~TeleopRunner() {
  stop();
  session_.setFrameSink({});
}

void TeleopRunner::start() { thread_ = std::thread([this] { loop(); }); }

void TeleopRunner::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  for (Pending& p : pending_) p.reply.set_value({false, "the live simulation has stopped", nlohmann::json::object()});
  pending_.clear();
}

TeleopReply TeleopRunner::execute(const TeleopCommand& command) {
  std::future<TeleopReply> reply;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return {false, "the live simulation has stopped", nlohmann::json::object()};
    pending_.push_back({command, {}});
    reply = pending_.back().reply.get_future();
  }
  wake_.notify_all();
  return reply.get();
}

nlohmann::json TeleopRunner::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

bool TeleopRunner::applyPending() {
  std::deque<Pending> now;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    now.swap(pending_);
  }
  bool reset = false;
  for (Pending& p : now) {
    reset = reset || p.command.verb == TeleopVerb::Reset;
    try {
      p.reply.set_value(session_.apply(p.command));
    } catch (...) {  // a recording that cannot be created (disk full): the command fails, the run goes on
      p.reply.set_exception(std::current_exception());
    }
  }
  return reset;
}

void TeleopRunner::loop() {
  auto wall0 = Clock::now();
  double sim0 = session_.time();
  auto rate_wall = wall0;
  double rate_sim = sim0;
  bool failed = false;  // the simulation failed: it waits for a reset
  for (;;) {
    if (applyPending()) {  // a reset: the simulation starts again
      sim0 = session_.time(), wall0 = Clock::now(), failed = false;
      rate_sim = sim0, rate_wall = wall0;
    }
    const double t = session_.time();
    const double target = sim0 + speed_ * seconds(Clock::now() - wall0);
    if (target - t > kMaxLag) sim0 = t - kMaxLag, wall0 = Clock::now();  // too slow: stop catching up
    for (long i = 0; !failed && i < kMaxStepsPerSlice && session_.time() < target; ++i) failed = !session_.step();
    const auto now = Clock::now();
    if (seconds(now - rate_wall) >= 1.0) {
      std::lock_guard<std::mutex> lock(mutex_);
      real_time_factor_ = std::max(0.0, (session_.time() - rate_sim) / seconds(now - rate_wall));
      rate_wall = now;
      rate_sim = session_.time();
    }
    std::unique_lock<std::mutex> lock(mutex_);
    if (stopping_) return;
    // Ahead of the wall clock (or failed): wait for the next step's time, or a command.
    if (failed || session_.time() >= target)
      wake_.wait_for(lock, std::chrono::duration<double>(failed ? 0.1 : session_.dt() / speed_), [this] { return stopping_ || !pending_.empty(); });
  }
}

}  // namespace graspsim

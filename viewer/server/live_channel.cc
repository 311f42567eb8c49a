#include "viewer/server/live_channel.h"

#include <chrono>

#include "viewer/server/scene_json.h"

namespace graspsim::viewer {

namespace {
constexpr size_t kKeptEvents = 16;
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

void LiveChannel::trialStarted(const std::string& id) {
  std::lock_guard<std::mutex> lock(mutex_);
  current_trial_ = running_ = id;
  last_frame_time_ = -1e9;
  events_.push_back({++seq_, "trial", nlohmann::json{{"id", id}}.dump()});
  if (events_.size() > kKeptEvents) events_.pop_front();
  cv_.notify_all();
}

void LiveChannel::frame(const std::string& id, const RecordedFrame& f) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const double t = now();
    if (id != current_trial_ || t - last_frame_time_ < 1.0 / kMaxFrameRate) return;
    last_frame_time_ = t;
  }
  nlohmann::json j = frameToJson(f);  // encoded outside the lock: publishers never wait on readers
  j["trial"] = id;
  std::string data = j.dump();
  std::lock_guard<std::mutex> lock(mutex_);
  if (id != current_trial_) return;  // another trial started while this frame was encoded
  latest_frame_ = {++seq_, "frame", std::move(data)};
  cv_.notify_all();
}

void LiveChannel::trialFinished(const std::string& id, const std::string& result_line) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_ == id) running_.clear();
  events_.push_back({++seq_, "result", result_line});
  if (events_.size() > kKeptEvents) events_.pop_front();
  cv_.notify_all();
}

void LiveChannel::status(const std::string& status_line) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double t = now();
  if (t - last_status_time_ < 1.0 / kMaxFrameRate) return;
  last_status_time_ = t;
  latest_status_ = {++seq_, "status", status_line};
  cv_.notify_all();
}

void LiveChannel::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  cv_.notify_all();
}

std::string LiveChannel::runningTrial() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_;
}

bool LiveChannel::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closed_;
}

LiveEvent LiveChannel::next(std::uint64_t after, double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  // The oldest event the client has not seen, in publishing order: a frame published before a
  // "trial" event must not arrive after it (it would be drawn on the new trial's scene).
  auto pending = [&]() -> const LiveEvent* {
    const LiveEvent* first = nullptr;
    for (const LiveEvent& e : events_)
      if (e.seq > after) {
        first = &e;
        break;
      }
    for (const LiveEvent* newest : {&latest_frame_, &latest_status_})
      if (newest->seq > after && (!first || newest->seq < first->seq)) first = newest;
    return first;
  };
  cv_.wait_for(lock, std::chrono::duration<double>(timeout_s), [&] { return closed_ || pending() != nullptr; });
  if (closed_) return {};
  const LiveEvent* e = pending();
  return e ? *e : LiveEvent{};
}

}  // namespace graspsim::viewer

// The live stream of a running trial (GET /api/live): the simulation publishes, any number of SSE
// clients read. Publishing never blocks on clients: the channel keeps only the newest frame and
// the last few trial/result events, and each client picks up whatever is newest when it is ready
// (a slow client skips frames; the simulation is never held up).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>

#include "core/sim/recording.h"

namespace graspsim::viewer {

struct LiveEvent {
  std::uint64_t seq = 0;  // increasing; 0 = none
  std::string name;       // "trial", "frame", "result", "status"
  std::string data;       // one line of JSON
};

class LiveChannel {
 public:
  // The simulation side (any thread). Frames of trials other than the newest started one are
  // dropped: the stream shows one trial at a time.
  void trialStarted(const std::string& id);
  void frame(const std::string& id, const RecordedFrame& frame);
  void trialFinished(const std::string& id, const std::string& result_line);
  // A live simulation's status (one line of JSON, `graspsim live`): like frames, only the newest is
  // kept, at most kMaxFrameRate per second.
  void status(const std::string& status_line);
  void close();  // wakes every client; they end their streams

  // The client side: the next event after `after` (events of type trial/result are kept in order;
  // frames only the newest), waiting up to `timeout_s`. Returns an event with seq 0 on timeout or
  // when closed (closed() tells which).
  LiveEvent next(std::uint64_t after, double timeout_s);
  bool closed() const;
  // The newest started trial while it runs; empty between trials.
  std::string runningTrial() const;
  // Frames published at most this often (per second); more are dropped before they are encoded.
  static constexpr double kMaxFrameRate = 30;

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t seq_ = 0;
  std::deque<LiveEvent> events_;  // trial and result events, the last few
  LiveEvent latest_frame_;
  LiveEvent latest_status_;
  std::string current_trial_;  // newest started (its frames are streamed)
  std::string running_;        // current_trial_ until it finishes
  double last_frame_time_ = -1e9;  // steady clock [s] of the last accepted frame
  double last_status_time_ = -1e9;  // and status
  bool closed_ = false;
};

}  // namespace graspsim::viewer

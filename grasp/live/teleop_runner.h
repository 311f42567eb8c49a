// A TeleopSession run on its own thread at real time (or a multiple of it): it steps the
// simulation at its fixed dt as fast as the wall clock allows, and applies commands handed in from
// other threads (the HTTP workers) at the next step boundary, answering each with its reply. When
// the simulation cannot keep up it runs as fast as it can and says so (real_time_factor < 1).
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "grasp/live/teleop_session.h"

namespace graspsim {

class TeleopRunner {
 public:
  using Publish = std::function<void(const RecordedFrame& frame, const nlohmann::json& status)>;
  // `speed`: simulated seconds per wall-clock second. `publish` (may be empty) gets every frame at
  // the session's record rate and the status after it, on the runner's thread.
  TeleopRunner(TeleopSession& session, double speed, Publish publish);
  ~TeleopRunner();  // stops
  TeleopRunner(const TeleopRunner&) = delete;
  TeleopRunner& operator=(const TeleopRunner&) = delete;

  void start();
  void stop();
  // Applies `command` at the next step boundary and returns its reply (any thread). After stop(),
  // refused.
  TeleopReply execute(const TeleopCommand& command);
  // The session's status at the last published frame, with "real_time_factor" (simulated over wall
  // time in the last second).
  nlohmann::json status() const;

 private:
  struct Pending {
    TeleopCommand command;
    std::promise<TeleopReply> reply;
  };
  void loop();
  bool applyPending();  // true when one of them was a reset

  TeleopSession& session_;
  double speed_;
  Publish publish_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Pending> pending_;
  bool stopping_ = false;
  nlohmann::json status_;
  double real_time_factor_ = 0;
  std::thread thread_;
};

}  // namespace graspsim

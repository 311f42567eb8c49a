// A fixed set of worker threads with a bounded queue that refuses work when it is full, instead
// of growing (cpp-httplib's ThreadPool queues every accepted connection without limit).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace graspsim::viewer {

class BoundedPool {
 public:
  BoundedPool(int workers, std::size_t max_queued);
  ~BoundedPool();  // finishes the queued and running tasks, then joins
  BoundedPool(const BoundedPool&) = delete;
  BoundedPool& operator=(const BoundedPool&) = delete;

  // Queues `task`; false (and nothing queued) when `max_queued` tasks already wait.
  bool tryPush(std::function<void()> task);

 private:
  void work();
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> queue_;
  std::size_t max_queued_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace graspsim::viewer

#include "grasp/search/evaluation_threads.h"

namespace graspsim {

EvaluationThreads::EvaluationThreads(int threads, std::string asset_dir) : asset_dir_(std::move(asset_dir)) {
  for (int t = 0; t < threads; ++t) threads_.emplace_back([this, t] { loop(t); });
}

EvaluationThreads::~EvaluationThreads() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void EvaluationThreads::run(size_t items, int at_once, const Task& task) {
  std::unique_lock<std::mutex> lock(mutex_);
  task_ = &task;
  items_ = items;
  next_ = 0;
  at_once_ = at_once;
  busy_ = 0;
  failure_ = nullptr;
  ++round_;
  wake_.notify_all();
  // Done when every item is taken (or a failure stopped the taking) and no thread is still in one.
  done_.wait(lock, [&] { return (next_ >= items_ || failure_) && busy_ == 0; });
  task_ = nullptr;
  if (failure_) std::rethrow_exception(failure_);
}

void EvaluationThreads::loop(int thread_index) {
  TrialWorker worker("", asset_dir_);  // its process starts at its first trial, on this thread
  unsigned long seen = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return quit_ || round_ != seen; });
    if (quit_) return;
    seen = round_;
    if (thread_index >= at_once_) continue;  // this run uses fewer threads
    while (next_ < items_ && !failure_) {
      const size_t item = next_++;
      ++busy_;
      lock.unlock();
      std::exception_ptr failed;
      try {
        (*task_)(item, worker);
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      --busy_;
      if (failed && !failure_) failure_ = failed;
    }
    done_.notify_all();
  }
}

}  // namespace graspsim

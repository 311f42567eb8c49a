// The threads a parameter search runs its evaluation campaigns on, kept for the whole search, each
// with a campaign worker process it keeps from one evaluation to the next (TrialWorker, used on
// its own thread only, as a worker must be: it dies with the thread that started it). A kept
// worker's process stays warm (renderer, imports) and remembers the approaches it planned, which
// every evaluation plans again for the same trials (grasp/trial/shared_approach.h).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "grasp/campaign/trial_worker.h"

namespace graspsim {

class EvaluationThreads {
 public:
  // A task: index of the item to do, and the running thread's kept worker.
  using Task = std::function<void(size_t item, TrialWorker& worker)>;

  EvaluationThreads(int threads, std::string asset_dir);
  ~EvaluationThreads();  // lets the threads end (their workers' processes exit with them)
  EvaluationThreads(const EvaluationThreads&) = delete;
  EvaluationThreads& operator=(const EvaluationThreads&) = delete;

  int size() const { return static_cast<int>(threads_.size()); }
  // Runs task(i, worker) for every i in [0, items) on up to `at_once` of the threads, and returns
  // once every started task has ended; the first exception stops further items and is rethrown.
  void run(size_t items, int at_once, const Task& task);

 private:
  void loop(int thread_index);

  std::string asset_dir_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // The current run, under mutex_:
  const Task* task_ = nullptr;
  size_t items_ = 0, next_ = 0;
  int at_once_ = 0, busy_ = 0;
  unsigned long round_ = 0;  // counts runs, so that each thread joins each one once
  std::exception_ptr failure_;
  bool quit_ = false;
};

}  // namespace graspsim

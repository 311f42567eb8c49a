// The order in which a campaign's threads take its trials. Trials come in groups that share an
// approach (shared_approach.h): a thread that starts a group runs its trials one after another, so
// its worker perceives and plans once. When no group is left to start, an idle thread takes the
// next trial of the group with the most trials left instead of waiting: otherwise the last group
// runs alone on one core while the others idle (in the default campaign, the last two trials ran
// on one of the two cores for ~2 s). The taken trial plans its approach again in the idle
// thread's worker; its result is the same either way (a shared approach is only a saving).
#pragma once

#include <cstddef>
#include <mutex>
#include <vector>

namespace graspsim {

struct PlannedTrial;

class TrialQueue {
 public:
  using Group = std::vector<const PlannedTrial*>;
  explicit TrialQueue(std::vector<Group> groups);

  // Where a thread is: the group it started (its trials are its to run first), if any.
  struct Cursor {
    size_t group = kNoGroup;
  };
  // The next trial for the thread at `cursor`, or nullptr when every trial has been taken.
  // Thread-safe.
  const PlannedTrial* take(Cursor& cursor);

  size_t trials() const { return trials_; }

 private:
  static constexpr size_t kNoGroup = static_cast<size_t>(-1);
  const PlannedTrial* next(size_t group) { return groups_[group][taken_[group]++]; }
  size_t left(size_t group) const { return groups_[group].size() - taken_[group]; }

  const std::vector<Group> groups_;
  std::vector<size_t> taken_;  // trials taken from each group
  size_t next_group_ = 0;      // the first group no thread has started
  size_t trials_ = 0;          // in all groups
  std::mutex mutex_;
};

}  // namespace graspsim

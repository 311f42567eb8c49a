#include "grasp/campaign/trial_queue.h"

namespace graspsim {

TrialQueue::TrialQueue(std::vector<Group> groups) : groups_(std::move(groups)), taken_(groups_.size(), 0) {
  for (const Group& g : groups_) trials_ += g.size();
}

const PlannedTrial* TrialQueue::take(Cursor& cursor) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (cursor.group != kNoGroup && left(cursor.group) > 0) return next(cursor.group);
  while (next_group_ < groups_.size()) {
    cursor.group = next_group_++;
    if (left(cursor.group) > 0) return next(cursor.group);
  }
  // Nothing left to start: help the group with the most trials left (the first such one).
  size_t most = kNoGroup;
  for (size_t g = 0; g < groups_.size(); ++g)
    if (left(g) > 0 && (most == kNoGroup || left(g) > left(most))) most = g;
  cursor.group = kNoGroup;
  return most == kNoGroup ? nullptr : next(most);
}

}  // namespace graspsim

// The campaign's trial queue (grasp/campaign/trial_queue.h): a thread runs the group it started to
// its end, groups start in planned order, an idle thread helps the group with the most trials left
// once none is left to start, and every trial is taken exactly once, also by threads racing.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <thread>
#include <vector>

#include "grasp/campaign/campaign.h"
#include "grasp/campaign/trial_queue.h"

namespace graspsim {
namespace {

class TrialQueueTest : public ::testing::Test {
 protected:
  // Groups of the given sizes; trial ids "g<group>t<index>".
  std::vector<TrialQueue::Group> groups(const std::vector<int>& sizes) {
    std::vector<TrialQueue::Group> out;
    trials_.clear();
    size_t total = 0;
    for (int n : sizes) total += static_cast<size_t>(n);
    trials_.reserve(total);  // the groups point into it
    for (size_t g = 0; g < sizes.size(); ++g) {
      out.emplace_back();
      for (int t = 0; t < sizes[g]; ++t) {
        trials_.push_back(PlannedTrial{"g" + std::to_string(g) + "t" + std::to_string(t), TrialConfig{}});
        out.back().push_back(&trials_.back());
      }
    }
    return out;
  }
  static std::string id(const PlannedTrial* t) { return t ? t->id : "none"; }
  std::vector<PlannedTrial> trials_;
};

TEST_F(TrialQueueTest, OneThreadRunsEveryGroupInOrder) {
  TrialQueue queue(groups({2, 1, 3}));
  EXPECT_EQ(queue.trials(), 6u);
  TrialQueue::Cursor me;
  std::vector<std::string> got;
  while (const PlannedTrial* t = queue.take(me)) got.push_back(t->id);
  EXPECT_EQ(got, (std::vector<std::string>{"g0t0", "g0t1", "g1t0", "g2t0", "g2t1", "g2t2"}));
  EXPECT_EQ(queue.take(me), nullptr);
}

TEST_F(TrialQueueTest, AThreadKeepsItsGroupAndAnIdleOneHelpsTheLongestGroupLeft) {
  TrialQueue queue(groups({2, 4, 1}));
  TrialQueue::Cursor a, b;
  EXPECT_EQ(id(queue.take(a)), "g0t0");
  EXPECT_EQ(id(queue.take(b)), "g1t0");
  EXPECT_EQ(id(queue.take(a)), "g0t1") << "a finishes the group it started";
  EXPECT_EQ(id(queue.take(a)), "g2t0") << "then starts the next one";
  EXPECT_EQ(id(queue.take(a)), "g1t1") << "nothing left to start: a helps b's group";
  EXPECT_EQ(id(queue.take(b)), "g1t2") << "b goes on with its group";
  EXPECT_EQ(id(queue.take(a)), "g1t3");
  EXPECT_EQ(queue.take(b), nullptr);
  EXPECT_EQ(queue.take(a), nullptr);
}

TEST_F(TrialQueueTest, RacingThreadsTakeEveryTrialExactlyOnce) {
  std::vector<int> sizes;
  for (int g = 0; g < 40; ++g) sizes.push_back(1 + g % 3);
  TrialQueue queue(groups(sizes));
  std::vector<std::vector<const PlannedTrial*>> taken(4);
  std::vector<std::thread> threads;
  for (auto& mine : taken)
    threads.emplace_back([&queue, &mine] {
      TrialQueue::Cursor cursor;
      while (const PlannedTrial* t = queue.take(cursor)) mine.push_back(t);
    });
  for (auto& t : threads) t.join();
  std::map<const PlannedTrial*, int> count;
  for (const auto& mine : taken)
    for (const PlannedTrial* t : mine) ++count[t];
  EXPECT_EQ(count.size(), trials_.size());
  for (const auto& [t, n] : count) EXPECT_EQ(n, 1) << t->id;
}

}  // namespace
}  // namespace graspsim

// The lift the arm cannot make is its own outcome (lift_unreachable), never a success at zero lift.
#include <gtest/gtest.h>

#include "grasp/results/outcome.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {
namespace {

// A lift of `pieces` waypoints planned, of which the IK solved the first `solved`.
LiftPath liftWithSolvedWaypoints(int pieces, int solved) {
  LiftPath lift;
  lift.pieces = pieces;
  lift.height = 0.10;
  lift.piece_time = 0.2;
  for (int k = 0; k <= solved; ++k) lift.waypoints.push_back(VecX::Constant(7, 0.01 * k));
  return lift;
}

TEST(LiftOutcome, IkFailureOnTheFirstWaypointIsLiftUnreachable) {
  const LiftPath lift = liftWithSolvedWaypoints(10, 0);
  EXPECT_DOUBLE_EQ(reachableLift(lift), 0.0);
  const auto stop = liftUnreachableStop(lift);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->outcome, Outcome::LiftUnreachable);
  EXPECT_STREQ(outcomeName(stop->outcome), "lift_unreachable");
  EXPECT_NE(stop->detail.find("0 mm of the 100 mm"), std::string::npos) << stop->detail;
}

TEST(LiftOutcome, UnderHalfTheLiftIsUnreachableFromHalfOnItGoesAhead) {
  EXPECT_TRUE(liftUnreachableStop(liftWithSolvedWaypoints(10, 4)).has_value());
  EXPECT_NEAR(reachableLift(liftWithSolvedWaypoints(10, 4)), 0.04, 1e-12);
  EXPECT_FALSE(liftUnreachableStop(liftWithSolvedWaypoints(10, 5)).has_value());
  EXPECT_FALSE(liftUnreachableStop(liftWithSolvedWaypoints(10, 10)).has_value());
}

TEST(LiftOutcome, NameRoundTrips) {
  EXPECT_EQ(parseOutcome("lift_unreachable"), Outcome::LiftUnreachable);
}

}  // namespace
}  // namespace graspsim

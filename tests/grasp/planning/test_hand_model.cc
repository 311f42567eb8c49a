// HandModel::closingForTravel against the whole hand's forward kinematics: the closing it returns
// moves the finger's touch point by the asked travel along its closing direction, and it leaves
// the scratch state as the whole hand placed at the last closing it tried (its bisection moves
// only the finger's own chain).
#include <gtest/gtest.h>

#include <cmath>

#include "core/io/scene_xml.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {
namespace {

const SceneModelPtr& robotCell() {
  static SceneModelPtr m = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/robot_cell.xml");
  return m;
}

// The touch point of `finger` with the hand placed whole at closing c (the other fingers open).
Vec3 touchAt(const HandModel& hand, double phi, int finger, double c, const Pose& X_W_palm) {
  SimState s = makeInitialState(*robotCell());
  std::vector<double> closing(hand.numFingers(), 0.0);
  closing[finger] = c;
  hand.setHandJoints(s, phi, closing);
  hand.placeHand(s, X_W_palm);
  return hand.touchPoint(s, finger);
}

// Every frame of `s` as placing the whole hand at its joint values gives it, bit for bit.
void expectWholeHandPlaced(const HandModel& hand, const SimState& s, const Pose& X_W_palm) {
  SimState whole = s;
  hand.placeHand(whole, X_W_palm);
  ASSERT_EQ(whole.X_WF.size(), s.X_WF.size());
  for (size_t f = 0; f < s.X_WF.size(); ++f)
    EXPECT_TRUE(whole.X_WF[f].matrix() == s.X_WF[f].matrix()) << "frame " << robotCell()->frames[f].name << " is stale";
}

TEST(HandModelClosing, ClosingForTravelMovesTheTouchPointByTheTravel) {
  const HandModel hand(robotCell());
  const Pose X = HandModel::handDownPose(0.08, -0.05, 0.3, 0.7);
  const double phi = 0.4;
  for (int finger = 0; finger < hand.numFingers(); ++finger) {
    for (double travel : {0.005, 0.02, 0.04}) {
      SimState s = makeInitialState(*robotCell());
      const double c = hand.closingForTravel(s, X, phi, finger, travel);
      ASSERT_TRUE(std::isfinite(c)) << "finger " << finger << ", travel " << travel;
      const Vec3 open = touchAt(hand, phi, finger, 0.0, X), closed = touchAt(hand, phi, finger, c, X);
      // The travel is measured in the table plane along the pad's closing direction, which for a
      // hand pointing down is where the touch point goes: its horizontal displacement.
      EXPECT_NEAR((closed - open).head<2>().norm(), travel, 2e-3 * travel + 1e-9) << "finger " << finger;
      expectWholeHandPlaced(hand, s, X);
    }
  }
}

TEST(HandModelClosing, TravelBeyondReachIsNaNAndLeavesTheWholeHandPlaced) {
  const HandModel hand(robotCell());
  const Pose X = HandModel::handDownPose(0.0, 0.0, 0.4, 0.0);
  SimState s = makeInitialState(*robotCell());
  EXPECT_TRUE(std::isnan(hand.closingForTravel(s, X, 0.0, 1, 1.0)));
  expectWholeHandPlaced(hand, s, X);
}

}  // namespace
}  // namespace graspsim

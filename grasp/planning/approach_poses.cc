// The hand's poses along the chosen approach, written to plan.json for the viewer's approach
// inspector: where the descent starts, the open hand at grasp height, and each closing step up to
// the planned touch. The same kinematics as verification (HandModel), so what is drawn is what
// was checked.
#include "grasp/planning/approach_planner.h"

#include <cmath>
#include <string>

namespace graspsim {

namespace {
HandPose snapshot(const SceneModel& m, const HandModel& hand, const SimState& s, std::string label) {
  HandPose pose;
  pose.label = std::move(label);
  pose.palm_W = s.X_WF[hand.palmFrame()].translation();
  for (const Body& b : m.bodies)
    if (b.device == hand.device()) pose.bodies.emplace_back(b.name, s.X_WF[b.frame]);
  return pose;
}
}  // namespace

std::vector<HandPose> ApproachPlanner::handPoses(const Approach& a, double zmax) const {
  const SceneModel& m = *model_;
  const int nf = hand_.numFingers();
  SimState s = makeInitialState(m);
  std::vector<HandPose> poses;
  hand_.setHandJoints(s, a.phi, std::vector<double>(nf, 0.0));
  hand_.placeHand(s, HandModel::handDownPose(a.x, a.y, descentStartHeight(a, zmax), a.theta));
  poses.push_back(snapshot(m, hand_, s, "descent start"));
  const Pose X_grasp = HandModel::handDownPose(a.x, a.y, a.z, a.theta);
  hand_.placeHand(s, X_grasp);
  poses.push_back(snapshot(m, hand_, s, "grasp height"));
  // Closing as verification steps it (each finger a fraction k/N of its travel), ending at the
  // closing parameters at touch.
  SimState scratch = s;
  for (int k = 1; k <= config_.closing_steps; ++k) {
    std::vector<double> c(nf);
    for (int i = 0; i < nf && i < static_cast<int>(a.closing.size()); ++i) {
      c[i] = k == config_.closing_steps ? a.closing[i]
                                        : hand_.closingForTravel(scratch, X_grasp, a.phi, i,
                                                                 a.objective.touches[i].travel * k / config_.closing_steps);
      if (!std::isfinite(c[i])) c[i] = a.closing[i];
    }
    hand_.setHandJoints(s, a.phi, c);
    hand_.placeHand(s, X_grasp);
    const std::string n = std::to_string(config_.closing_steps);
    poses.push_back(snapshot(m, hand_, s, k == config_.closing_steps ? "touch" : "closing " + std::to_string(k) + "/" + n));
  }
  return poses;
}

}  // namespace graspsim

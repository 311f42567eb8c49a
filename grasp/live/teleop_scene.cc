#include "grasp/live/teleop_scene.h"

#include <algorithm>
#include <filesystem>

#include "core/common/error.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/support/body_points.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

VecX toVec(const std::vector<double>& v) { return Eigen::Map<const VecX>(v.data(), static_cast<Eigen::Index>(v.size())); }

// [m] the highest point of `body` in `state`.
double topOf(const SceneModel& m, const SimState& state, int body) {
  const Pose& X_WB = state.X_WF[m.bodies[body].frame];
  double top = -1e9;
  for (const Vec3& p : bodyHullPoints(m, body)) top = std::max(top, (X_WB * p).z());
  return top;
}

// The arm put so that the palm points straight down above the object; the state unchanged when
// the IK cannot (the arm then starts at home).
void handAboveObject(const TeleopScene& s, SimState& state, double clearance) {
  const SceneModel& m = *s.model;
  const Vec3 centre = state.X_WF[m.bodies[s.object].frame].translation();
  const double z = s.hand.palmHeightForTouch(topOf(m, state, s.object) + clearance);  // the open fingers' touch points that high
  const Pose X_W_palm = HandModel::handDownPose(centre.x(), centre.y(), z, 0.0);
  const Pose X_palm_flange = state.X_WF[s.hand.palmFrame()].inverse() * state.X_WF[s.flange];
  const IkResult ik = solveIk(m, state, s.arm, s.flange, X_W_palm * X_palm_flange, deviceDofs(m, state, s.arm));
  if (ik.success) setDeviceDofs(m, state, s.arm, ik.q);
}

// The object of a scene file: its only free rigid body (a floating frame), -1 when there is none or several.
int freeRigidBody(const SceneModel& m) {
  int found = -1;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const Body& body = m.bodies[b];
    if (body.kind != BodyKind::Rigid || m.frames[body.frame].motion != FrameMotion::Floating) continue;
    if (found >= 0) return -1;
    found = static_cast<int>(b);
  }
  return found;
}

}  // namespace

TeleopScene teleopSceneForObject(const TrialConfig& cfg, const std::string& asset_dir, const std::string& out_dir,
                                 double clearance) {
  const TrialSetup setup = setupTrial(cfg, asset_dir, out_dir);
  const SceneModel& m = *setup.scene.model;
  TeleopScene s{setup.scene.model, (fs::path(out_dir) / "scene.xml").string(), setup.object, setup.arm,
                m.frame(cfg.planner.arm_flange), setup.hand, homeState(setup, cfg)};
  forwardKinematics(m, s.start);
  handAboveObject(s, s.start, clearance);
  return s;
}

TeleopScene teleopSceneFromFile(SceneModelPtr model, const std::string& scene_file, const PlannerConfig& planner) {
  const SceneModel& m = *model;
  const int arm = m.findDevice(planner.arm_device), flange = m.findFrame(planner.arm_flange);
  if (arm < 0 || flange < 0)
    throw InputError(SourceLoc{scene_file, 0}, "the scene has no arm '" + planner.arm_device + "' with a frame '" +
                                                   planner.arm_flange + "' (live control drives the LWA3 and the SDH)");
  if (m.findDevice(HandNames{}.device) < 0) throw InputError(SourceLoc{scene_file, 0}, "the scene has no hand 'sdh'");
  HandModel hand(model, HandNames{}, planner.closing);
  SimState start = makeInitialState(m);
  setDeviceDofs(m, start, arm, toVec(planner.arm_home));
  hand.setHandJoints(start, 0.0, std::vector<double>(hand.numFingers(), 0.0));
  forwardKinematics(m, start);
  return {std::move(model), scene_file, freeRigidBody(m), arm, flange, std::move(hand), std::move(start)};
}

}  // namespace graspsim

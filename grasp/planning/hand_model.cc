#include "grasp/planning/hand_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/kinematics/forward.h"

namespace graspsim {

HandModel::HandModel(SceneModelPtr model, HandNames names, ClosingConfig closing)
    : model_(std::move(model)), names_(std::move(names)), closing_(closing) {
  const SceneModel& m = *model_;
  device_ = m.device(names_.device);
  palm_frame_ = m.frame(names_.palm);
  knuckle_ = m.joint(names_.knuckle);
  for (const auto& f : names_.fingers) {
    Finger finger;
    finger.proximal = m.joint(f.proximal_joint);
    finger.distal = m.joint(f.distal_joint);
    finger.distal_frame = m.joints[finger.distal].frame;
    const Sensor& pad = m.sensors[m.sensor(f.distal_pad)];
    if (pad.frame != finger.distal_frame)
      throw InputError(pad.loc, "pad '" + pad.name + "' must be mounted on the distal link of its finger");
    finger.pad_normal_D = pad.X_FS.linear().col(2);
    finger.pad_origin_D = pad.X_FS.translation();
    finger.chain = framesAbove(m, {finger.distal_frame});
    fingers_.push_back(finger);
  }
  for (int f = 0; f < static_cast<int>(m.frames.size()); ++f)
    if (m.isAtOrBelow(f, palm_frame_)) below_palm_.push_back(f);
  reference_ = makeInitialState(m);
}

Pose HandModel::handDownPose(double x, double y, double z, double theta) {
  // Rz(theta) then flip about x so the palm's z points down.
  return makePose(Vec3(x, y, z), Mat3(axisAngle(Vec3::UnitZ(), theta) * axisAngle(Vec3::UnitX(), kPi)));
}

void HandModel::setHandJoints(SimState& s, double phi, const std::vector<double>& closing) const {
  s.q[knuckle_] = phi;
  for (size_t i = 0; i < fingers_.size(); ++i) {
    const double c = i < closing.size() ? closing[i] : 0.0;
    s.q[fingers_[i].proximal] = closing_.b_open + c;
    s.q[fingers_[i].distal] = -closing_.b_open + closing_.distal_ratio * c;
  }
  applyCouplings(*model_, s);
}

Vec3 HandModel::touchPoint(const SimState& s, int i) const {
  const Finger& f = fingers_[i];
  // On the pad surface line, `touch_along_pad` from the distal joint along the link.
  const Vec3 p_D = f.pad_origin_D + Vec3(0, 0, closing_.touch_along_pad - f.pad_origin_D.z());
  return s.X_WF[f.distal_frame] * p_D;
}

// Places only the hand (the palm frame's world pose is imposed by rebasing its frames).
void HandModel::placeWholeHand(SimState& s, const Pose& X_W_palm) const {
  forwardKinematics(*model_, s);
  const Pose correction = X_W_palm * s.X_WF[palm_frame_].inverse();
  for (int f : below_palm_) s.X_WF[f] = correction * s.X_WF[f];
}

void HandModel::placeFingerTip(SimState& s, const Pose& X_W_palm, const Finger& finger) const {
  if (s.X_WF.size() != model_->frames.size()) forwardKinematics(*model_, s);  // a state without frames yet
  forwardKinematics(*model_, s, finger.chain);
  const Pose correction = X_W_palm * s.X_WF[palm_frame_].inverse();
  if (std::binary_search(below_palm_.begin(), below_palm_.end(), finger.distal_frame))
    s.X_WF[finger.distal_frame] = correction * s.X_WF[finger.distal_frame];
}

std::vector<FingerPath> HandModel::fingerPaths(double x, double y, double theta, double phi) const {
  SimState s = reference_;
  setHandJoints(s, phi, std::vector<double>(fingers_.size(), 0.0));
  const Pose X = handDownPose(x, y, 1.0, theta);
  placeWholeHand(s, X);
  std::vector<FingerPath> paths;
  for (size_t i = 0; i < fingers_.size(); ++i) {
    FingerPath p;
    const Vec3 t = touchPoint(s, static_cast<int>(i));
    p.open_point = t.head<2>();
    // The pad faces the closing direction (its outward normal, horizontal in the pre-shape).
    const Vec3 n = s.X_WF[fingers_[i].distal_frame].linear() * fingers_[i].pad_normal_D;
    p.direction = n.head<2>().normalized();
    paths.push_back(p);
  }
  return paths;
}

double HandModel::palmHeightForTouch(double h_touch) const {
  SimState s = reference_;
  setHandJoints(s, 0.0, std::vector<double>(fingers_.size(), 0.0));
  const Pose X = handDownPose(0, 0, 1.0, 0);
  placeWholeHand(s, X);
  return 1.0 - (touchPoint(s, 0).z() - h_touch);
}

double HandModel::closingForTravel(SimState& s, const Pose& X_W_palm, double phi, int finger, double travel) const {
  std::vector<double> closing(fingers_.size(), 0.0);
  // A try moves only the finger's own chain (placeFingerTip): the touch point depends on nothing
  // else. The bisection's 42 tries of the whole scene's kinematics were 40 % of the planner.
  auto moved = [&](double c) {
    closing[finger] = c;
    setHandJoints(s, phi, closing);
    placeFingerTip(s, X_W_palm, fingers_[finger]);
    return touchPoint(s, finger);
  };
  // `s` is left as the whole hand at the last closing tried (its joints are set already), as
  // callers may read any frame.
  auto leaveWholeHand = [&](double result) {
    placeWholeHand(s, X_W_palm);
    return result;
  };
  const Vec3 p0 = moved(0.0);
  const Vec3 dir3 = s.X_WF[fingers_[finger].distal_frame].linear() * fingers_[finger].pad_normal_D;
  const Vec2 dir = dir3.head<2>().normalized();
  auto progress = [&](double c) { return (moved(c).head<2>() - p0.head<2>()).dot(dir); };
  double lo = 0, hi = closing_.s_max;
  if (progress(hi) < travel) return leaveWholeHand(std::numeric_limits<double>::quiet_NaN());
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (progress(mid) < travel ? lo : hi) = mid;
  }
  return leaveWholeHand(0.5 * (lo + hi));
}

}  // namespace graspsim

namespace graspsim {
void HandModel::placeHand(SimState& state, const Pose& X_W_palm) const { placeWholeHand(state, X_W_palm); }
}  // namespace graspsim

namespace graspsim {
std::vector<int> HandModel::fingerPads(int finger) const {
  const SceneModel& m = *model_;
  const int prox_body = m.frames[m.joints[fingers_[finger].proximal].frame].body;
  const int dist_body = m.frames[m.joints[fingers_[finger].distal].frame].body;
  std::vector<int> pads;
  for (size_t s = 0; s < m.sensors.size(); ++s)
    if (m.sensors[s].kind == SensorKind::Tactile && (m.sensors[s].body == prox_body || m.sensors[s].body == dist_body))
      pads.push_back(static_cast<int>(s));
  return pads;
}
}  // namespace graspsim

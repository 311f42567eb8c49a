// Inverse kinematics by damped least squares (Levenberg–Marquardt) on the chain from a device's
// base to one of its frames.
//
// Why it is built this way:
// - Only the joints between the device base and the frame move the frame, so a solve first reduces
//   the scene to that chain: constant offsets between the device's joints, the world pose of the
//   chain root (everything above it, other devices included, is frozen from the state). Forward
//   kinematics of the chain is then a handful of products, and nothing allocates while iterating.
// - The step solves the 6 x 6 system (J J^T + lambda I) y = e, dq = J^T y, whatever the number of
//   dofs: redundant arms get the minimum-norm step and there is no dynamic-size factorisation.
// - Damping adapts (Levenberg–Marquardt): a step that lowers the error is taken and the damping
//   shrinks towards Gauss–Newton, which converges quadratically near the answer; a step that does
//   not is rejected and the damping grows, which shortens and bends the step towards the gradient.
// - Limits: every trial configuration is clamped into the limits, and joints that a step pushes
//   against a limit are frozen for that step so the others make up for them (a projected step).
// - Restarts draw configurations from a std::mt19937_64 seeded by the options, mapped to doubles
//   by our own arithmetic, so answers are bit-identical across standard libraries.
#include "core/kinematics/ik.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

#include "core/kinematics/forward.h"

namespace graspsim {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Damping bounds: below kMinDamping the step is Gauss–Newton to machine precision; above
// kMaxDamping the steps are too short to matter, so the attempt sits in a local minimum.
constexpr double kMinDamping = 1e-12;
constexpr double kMaxDamping = 1e6;
constexpr double kDampingDecrease = 0.25;
constexpr double kDampingIncrease = 8.0;
// Largest change of any joint in one step [rad | m]: keeps the linearisation honest far from the
// answer (the error function is periodic in revolute joints).
constexpr double kMaxStep = 0.6;
// An attempt that has not halved its error within this many iterations is crawling along a
// valley or towards an unreachable target; a fresh start is cheaper.
constexpr int kProgressWindow = 30;

// Rotation vector (axis * angle, angle in [0, pi]) of a rotation matrix, via the quaternion, which
// stays accurate both near the identity and near half turns.
Vec3 rotationVector(const Mat3& R) {
  Quat q(R);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s == 0) return Vec3::Zero();
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

// Desired twist, in the world: position difference and the rotation taking the current
// orientation to the target one.
Vec6 poseError(const Pose& X_WT, const Pose& X_WF) {
  Vec6 e;
  e.head<3>() = X_WT.translation() - X_WF.translation();
  e.tail<3>() = rotationVector(X_WT.linear() * X_WF.linear().transpose());
  return e;
}

// The frame's pose relative to its parent with the state's joint positions and floating poses.
Pose localPose(const SceneModel& model, const SimState& state, const Frame& f) {
  switch (f.motion) {
    case FrameMotion::Welded: return f.X_PF;
    case FrameMotion::Joint: return f.X_PF * jointMotion(model.joints[f.joint], state.q[f.joint]);
    case FrameMotion::Floating: return state.X_W_floating[f.floating];
  }
  return f.X_PF;
}

std::string num(double v) {
  std::ostringstream out;
  out.precision(3);
  out << v;
  return out.str();
}

// A joint of the device on the path from the chain root to the target frame.
struct ChainJoint {
  Pose X_PJ;  // from the previous chain joint's moved frame (or the root) to this joint's frame at zero
  Vec3 axis;  // unit, in the joint's frame
  bool revolute = true;
  int dof = 0;  // column in Device::dofs of the joint that drives it
  double gain = 1, offset = 0;  // its position: gain * q[dof] + offset
};

struct Chain {
  Pose X_WR = Pose::Identity();  // root: the parent of the topmost device joint on the path
  std::vector<ChainJoint> joints;  // root to tip
  Pose X_LF = Pose::Identity();  // from the last chain joint's moved frame to the target frame
};

class IkSolver {
 public:
  IkSolver(const SceneModel& model, const SimState& state, int device, int frame, const Pose& X_WT,
           const IkOptions& options)
      : model_(model), state_(state), device_(model.devices[device]), device_index_(device), frame_(frame),
        X_WT_(X_WT), options_(options), n_(static_cast<int>(device_.dofs.size())) {
    findLimits();
    buildChain();
    axes_W_.resize(chain_.joints.size());
    origins_W_.resize(chain_.joints.size());
    J_.resize(6, n_);
    J_try_.resize(6, n_);
    dq_.resize(n_);
    q_try_.resize(n_);
    frozen_.assign(n_, false);
  }

  IkResult solve(const VecX& q_start) {
    VecX q = clampToLimits(q_start.size() ? q_start : deviceDofs(model_, state_, device_index_));
    if (!X_WT_.matrix().allFinite()) return finish(q, Vec6::Constant(std::numeric_limits<double>::quiet_NaN()), 0,
                                                   "target pose is not finite");
    if (chain_.joints.empty()) return notMoved(q);

    std::mt19937_64 rng(options_.seed);
    const std::string reach_problem = reachProblem();
    VecX best_q = q;
    Vec6 best_e = Vec6::Constant(std::numeric_limits<double>::infinity());
    int iterations = 0, attempts = 0;
    for (int attempt = 0; attempt <= std::max(options_.restarts, 0); ++attempt) {
      if (attempt > 0) randomConfiguration(rng, q);
      ++attempts;
      Vec6 e;
      const bool ok = descend(q, e, iterations);
      if (ok || e.squaredNorm() < best_e.squaredNorm()) {
        best_q = q;
        best_e = e;
      }
      if (ok) return finish(best_q, best_e, iterations, "");
      // Restarting cannot help a target out of reach; one attempt gives the closest configuration.
      if (!reach_problem.empty()) break;
    }
    return finish(best_q, best_e, iterations,
                  reach_problem.empty() ? convergenceProblem(best_q, best_e, attempts) : reach_problem);
  }

 private:
  // Device dofs limits, narrowed so that joints coupled to a dof stay inside their own limits too.
  void findLimits() {
    lower_.resize(n_);
    upper_.resize(n_);
    for (int i = 0; i < n_; ++i) {
      lower_[i] = model_.joints[device_.dofs[i]].limits.lower;
      upper_[i] = model_.joints[device_.dofs[i]].limits.upper;
    }
    for (int j : device_.joints) {
      const Joint& joint = model_.joints[j];
      if (joint.mimic < 0 || joint.gain == 0) continue;
      const int i = dofOf(joint.mimic);
      if (i < 0) continue;
      double lo = (joint.limits.lower - joint.offset) / joint.gain;
      double hi = (joint.limits.upper - joint.offset) / joint.gain;
      if (joint.gain < 0) std::swap(lo, hi);
      // Contradictory limits cannot both hold; the driving joint's own limits win.
      if (std::max(lower_[i], lo) <= std::min(upper_[i], hi)) {
        lower_[i] = std::max(lower_[i], lo);
        upper_[i] = std::min(upper_[i], hi);
      }
    }
  }

  int dofOf(int joint) const {
    const auto it = std::find(device_.dofs.begin(), device_.dofs.end(), joint);
    return it == device_.dofs.end() ? -1 : static_cast<int>(it - device_.dofs.begin());
  }

  bool isChainJoint(const Frame& f) const {
    return f.motion == FrameMotion::Joint && model_.joints[f.joint].device == device_index_;
  }

  void buildChain() {
    std::vector<int> path;  // root to frame
    for (int f = frame_; f > 0; f = model_.frames[f].parent) path.push_back(f);
    std::reverse(path.begin(), path.end());
    const auto first = std::find_if(path.begin(), path.end(), [&](int f) { return isChainJoint(model_.frames[f]); });
    if (first == path.end()) return;
    chain_.X_WR = framePose(model_, state_, model_.frames[*first].parent);
    Pose X_accumulated = Pose::Identity();  // constant motion since the last chain joint
    for (auto it = first; it != path.end(); ++it) {
      const Frame& f = model_.frames[*it];
      if (!isChainJoint(f)) {
        X_accumulated = X_accumulated * localPose(model_, state_, f);
        continue;
      }
      const Joint& joint = model_.joints[f.joint];
      ChainJoint cj;
      cj.X_PJ = X_accumulated * f.X_PF;
      cj.axis = joint.axis;
      cj.revolute = joint.type == JointType::Revolute;
      cj.dof = dofOf(joint.mimic >= 0 ? joint.mimic : f.joint);
      if (joint.mimic >= 0) {
        cj.gain = joint.gain;
        cj.offset = joint.offset;
      }
      GRASPSIM_CHECK(cj.dof >= 0, "device joint is driven by no dof of its device");
      chain_.joints.push_back(cj);
      X_accumulated = Pose::Identity();
    }
    chain_.X_LF = X_accumulated;
  }

  // Pose of the target frame at q; with a Jacobian, also its geometric Jacobian (as frameJacobian).
  Pose chainPose(const VecX& q, Mat6X* J) {
    Pose X = chain_.X_WR;
    for (size_t k = 0; k < chain_.joints.size(); ++k) {
      const ChainJoint& cj = chain_.joints[k];
      X = X * cj.X_PJ;
      const double qj = cj.gain * q[cj.dof] + cj.offset;
      axes_W_[k] = X.linear() * cj.axis;
      origins_W_[k] = X.translation();
      if (cj.revolute) X.linear() = X.linear() * Eigen::AngleAxisd(qj, cj.axis).toRotationMatrix();
      else X.translation() += axes_W_[k] * qj;
    }
    X = X * chain_.X_LF;
    if (J) fillJacobian(X.translation(), *J);
    return X;
  }

  void fillJacobian(const Vec3& p_WF, Mat6X& J) const {
    J.setZero();
    for (size_t k = 0; k < chain_.joints.size(); ++k) {
      const ChainJoint& cj = chain_.joints[k];
      const Vec3& a = axes_W_[k];
      if (cj.revolute) {
        J.col(cj.dof).head<3>() += cj.gain * a.cross(p_WF - origins_W_[k]);
        J.col(cj.dof).tail<3>() += cj.gain * a;
      } else {
        J.col(cj.dof).head<3>() += cj.gain * a;
      }
    }
  }

  bool converged(const Vec6& e) const {
    return e.head<3>().norm() <= options_.position_tolerance && e.tail<3>().norm() <= options_.rotation_tolerance;
  }

  // One Levenberg–Marquardt descent from q. On return q and e are the attempt's end point and error.
  bool descend(VecX& q, Vec6& e, int& iterations) {
    e = poseError(X_WT_, chainPose(q, &J_));
    double cost = e.squaredNorm();
    double damping = options_.damping > 0 ? options_.damping : kMinDamping;
    double window_cost = cost;
    for (int it = 0; it < options_.max_iterations; ++it) {
      if (converged(e)) return true;
      if (it > 0 && it % kProgressWindow == 0) {
        if (cost > 0.5 * window_cost) return false;
        window_cost = cost;
      }
      ++iterations;
      dampedStep(q, e, damping);
      for (int i = 0; i < n_; ++i) q_try_[i] = std::clamp(q[i] + dq_[i], lower_[i], upper_[i]);
      const Vec6 e_try = poseError(X_WT_, chainPose(q_try_, &J_try_));
      const double cost_try = e_try.squaredNorm();
      if (cost_try < cost) {
        q.swap(q_try_);
        J_.swap(J_try_);
        e = e_try;
        cost = cost_try;
        damping = std::max(damping * kDampingDecrease, kMinDamping);
      } else {
        damping *= kDampingIncrease;
        if (damping > kMaxDamping) return false;
      }
    }
    return converged(e);
  }

  // dq_ = J^T (J J^T + damping I)^-1 e over the joints not pressed against a limit, capped in size.
  void dampedStep(const VecX& q, const Vec6& e, double damping) {
    std::fill(frozen_.begin(), frozen_.end(), false);
    for (int pass = 0; pass <= n_; ++pass) {
      Mat6 A = damping * Mat6::Identity();
      for (int i = 0; i < n_; ++i)
        if (!frozen_[i]) A.noalias() += J_.col(i) * J_.col(i).transpose();
      ldlt_.compute(A);
      const Vec6 y = ldlt_.solve(e);
      bool newly_frozen = false;
      for (int i = 0; i < n_; ++i) {
        dq_[i] = frozen_[i] ? 0.0 : J_.col(i).dot(y);
        // A joint at a limit that the step drives further would only be clamped back, and the
        // others would not know; take it out and let them make up for it.
        if (!frozen_[i] && ((q[i] <= lower_[i] && dq_[i] < 0) || (q[i] >= upper_[i] && dq_[i] > 0))) {
          frozen_[i] = true;
          newly_frozen = true;
        }
      }
      if (!newly_frozen) break;
    }
    const double largest = n_ > 0 ? dq_.cwiseAbs().maxCoeff() : 0.0;
    if (largest > kMaxStep) dq_ *= kMaxStep / largest;
  }

  // Uniform in the limits. The top 53 bits of a raw draw give a double in [0, 1) exactly, with no
  // library-specific distribution code in between.
  void randomConfiguration(std::mt19937_64& rng, VecX& q) const {
    for (int i = 0; i < n_; ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      q[i] = lower_[i] + u * (upper_[i] - lower_[i]);
    }
  }

  VecX clampToLimits(const VecX& q_in) const {
    GRASPSIM_CHECK(q_in.size() == n_, "IK start configuration does not match the device's dofs");
    VecX q(n_);
    for (int i = 0; i < n_; ++i) q[i] = std::clamp(q_in[i], lower_[i], upper_[i]);
    return q;
  }

  // A target farther from the first joint than the chain's total length cannot be reached in any
  // configuration; saying so beats "did not converge". Empty when the target may be in reach.
  std::string reachProblem() const {
    const Vec3 p_W1 = (chain_.X_WR * chain_.joints.front().X_PJ).translation();
    double reach = chain_.X_LF.translation().norm();
    for (size_t k = 0; k < chain_.joints.size(); ++k) {
      const ChainJoint& cj = chain_.joints[k];
      if (k > 0) reach += cj.X_PJ.translation().norm();
      if (!cj.revolute)
        reach += std::max(std::abs(cj.gain * lower_[cj.dof] + cj.offset), std::abs(cj.gain * upper_[cj.dof] + cj.offset));
    }
    const double distance = (X_WT_.translation() - p_W1).norm();
    if (distance <= reach + options_.position_tolerance) return "";
    return "target " + num(distance) + " m from the base of device '" + device_.name + "', beyond its reach of " +
           num(reach) + " m";
  }

  std::string convergenceProblem(const VecX& q, const Vec6& e, int attempts) const {
    std::string why = "did not converge: best error " + num(e.head<3>().norm()) + " m / " + num(e.tail<3>().norm()) +
                      " rad after " + std::to_string(attempts) + (attempts == 1 ? " attempt" : " attempts");
    std::string at_limits;
    for (int i = 0; i < n_; ++i)
      if (q[i] <= lower_[i] || q[i] >= upper_[i])
        at_limits += (at_limits.empty() ? "" : ", ") + model_.joints[device_.dofs[i]].name;
    if (!at_limits.empty()) why += " (at joint limits: " + at_limits + ")";
    return why;
  }

  IkResult notMoved(const VecX& q) {
    const Vec6 e = poseError(X_WT_, framePose(model_, state_, frame_));
    if (converged(e)) return finish(q, e, 0, "");
    return finish(q, e, 0,
                  "frame '" + model_.frames[frame_].name + "' is not moved by device '" + device_.name + "' and is " +
                      num(e.head<3>().norm()) + " m / " + num(e.tail<3>().norm()) + " rad from the target");
  }

  IkResult finish(const VecX& q, const Vec6& e, int iterations, const std::string& failure) const {
    IkResult r;
    r.q = q;
    r.position_error = e.head<3>().norm();
    r.rotation_error = e.tail<3>().norm();
    r.iterations = iterations;
    r.success = failure.empty() && converged(e);
    r.failure = failure;
    return r;
  }

  const SceneModel& model_;
  const SimState& state_;
  const Device& device_;
  const int device_index_;
  const int frame_;
  const Pose X_WT_;
  const IkOptions options_;
  const int n_;
  VecX lower_, upper_;
  Chain chain_;
  // Workspace, sized once so that iterating does not allocate.
  std::vector<Vec3> axes_W_, origins_W_;
  Mat6X J_, J_try_;
  VecX dq_, q_try_;
  std::vector<bool> frozen_;
  Eigen::LDLT<Mat6> ldlt_;
};

}  // namespace

IkResult solveIk(const SceneModel& model, const SimState& state, int device, int frame, const Pose& X_W_target,
                 const VecX& q_start, const IkOptions& options) {
  GRASPSIM_CHECK(device >= 0 && device < static_cast<int>(model.devices.size()), "device index out of range");
  GRASPSIM_CHECK(frame >= 0 && frame < static_cast<int>(model.frames.size()), "frame index out of range");
  GRASPSIM_CHECK(state.q.size() == static_cast<Eigen::Index>(model.joints.size()), "state does not match model (joints)");
  return IkSolver(model, state, device, frame, X_W_target, options).solve(q_start);
}

void setDeviceDofs(const SceneModel& model, SimState& state, int device, const VecX& q) {
  GRASPSIM_CHECK(device >= 0 && device < static_cast<int>(model.devices.size()), "device index out of range");
  const Device& d = model.devices[device];
  GRASPSIM_CHECK(q.size() == static_cast<Eigen::Index>(d.dofs.size()), "q does not match the device's dofs");
  for (size_t i = 0; i < d.dofs.size(); ++i) state.q[d.dofs[i]] = q[static_cast<Eigen::Index>(i)];
  for (int j : d.joints) {
    const Joint& joint = model.joints[j];
    if (joint.mimic >= 0) state.q[j] = joint.gain * state.q[joint.mimic] + joint.offset;
  }
  forwardKinematics(model, state);
}

VecX deviceDofs(const SceneModel& model, const SimState& state, int device) {
  GRASPSIM_CHECK(device >= 0 && device < static_cast<int>(model.devices.size()), "device index out of range");
  const Device& d = model.devices[device];
  VecX q(static_cast<Eigen::Index>(d.dofs.size()));
  for (size_t i = 0; i < d.dofs.size(); ++i) q[static_cast<Eigen::Index>(i)] = state.q[d.dofs[i]];
  return q;
}

}  // namespace graspsim

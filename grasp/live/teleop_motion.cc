// TeleopSession's hand motions: Cartesian paths of the palm by arm IK, the knuckle pre-shape, and
// the fingers opened or closed by the trial's grasp controllers.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/collision/collision_world.h"
#include "core/kinematics/ik.h"
#include "grasp/control/grasp_controller.h"
#include "grasp/control/sim_robot.h"
#include "grasp/live/teleop_session_rig.h"
#include "grasp/trial/trial_config.h"

namespace graspsim {

using json = nlohmann::json;

namespace {

constexpr double kPieceLength = 0.01;  // [m] IK waypoints along a Cartesian path at most this far apart
constexpr double kPieceYaw = 0.05;     // [rad] and turning at most this much
// [rad] a joint moving more than this between two neighbouring waypoints means the IK jumped to
// another arm configuration: the straight path is not reachable without a sudden swing.
constexpr double kMaxJointJump = 0.3;

std::string position(const Vec3& p) {
  std::ostringstream out;
  out.precision(3);
  out << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return out.str();
}

std::string millimetres(double metres) { return std::to_string(std::lround(metres * 1000)) + " mm"; }

TeleopReply refused(std::string why) { return {false, std::move(why), json::object()}; }

// The palm poses along the straight line from `from` to `to`, `pieces` of them after `from`.
std::vector<Pose> straightLine(const Pose& from, const Pose& to, int pieces) {
  const Quat q0(from.linear()), q1(to.linear());
  std::vector<Pose> poses;
  for (int k = 1; k <= pieces; ++k) {
    const double s = static_cast<double>(k) / pieces;
    Pose X = Pose::Identity();
    X.linear() = q0.slerp(s, q1).toRotationMatrix();
    X.translation() = (1 - s) * from.translation() + s * to.translation();
    poses.push_back(X);
  }
  return poses;
}

}  // namespace

VecX TeleopSession::commandedArm() const {
  VecX q, qd;
  path_->sample(time(), q, qd);
  return q;
}

TeleopReply TeleopSession::move(const Pose& goal, double speed, const char* what) {
  const SceneModel& m = *scene_.model;
  SimState scratch = rig_->sim.state();
  std::vector<VecX> waypoints{commandedArm()};
  setDeviceDofs(m, scratch, scene_.arm, waypoints.front());
  const Pose from = scratch.X_WF[scene_.hand.palmFrame()];
  const double length = (goal.translation() - from.translation()).norm();
  const double turn = Eigen::AngleAxisd(goal.linear() * from.linear().transpose()).angle();
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::max(length / kPieceLength, turn / kPieceYaw))));
  IkOptions ik;
  ik.restarts = 0;  // from the arm as it is: a restart could swing it into another configuration
  const std::vector<Pose> line = straightLine(from, goal, pieces);
  for (size_t k = 0; k < line.size(); ++k) {
    const IkResult res = solveIk(m, scratch, scene_.arm, scene_.flange, line[k] * X_palm_flange_, waypoints.back(), ik);
    const double jump = res.success ? (res.q - waypoints.back()).cwiseAbs().maxCoeff() : 0;
    if (!res.success || jump > kMaxJointJump) {
      const std::string reason = !res.success ? res.failure : "a joint would have to turn " + std::to_string(jump) + " rad at once";
      return refused(std::string(what) + " unreachable: the arm cannot put the palm at " + position(line[k].translation()) +
                     " (" + millimetres(length * k / pieces) + " of the " + millimetres(length) + " path reachable): " + reason);
    }
    waypoints.push_back(res.q);
  }
  if (const std::string hit = collisionAt(waypoints.back()); !hit.empty())
    return refused(std::string(what) + " refused: at " + position(goal.translation()) + " the hand would hit " + hit);
  return startPath(std::move(waypoints), length / pieces / speed, turn / pieces / options_.yaw_speed, goal);
}

TeleopReply TeleopSession::startPath(std::vector<VecX> waypoints, double piece_time_cartesian, double piece_time_turn,
                                     const Pose& goal) {
  const SceneModel& m = *scene_.model;
  const Device& arm = m.devices[scene_.arm];
  double piece_time = std::max({piece_time_cartesian, piece_time_turn, 1e-3});
  for (size_t k = 1; k < waypoints.size(); ++k)
    for (size_t d = 0; d < arm.dofs.size(); ++d)  // never faster than the joints' speed limits
      piece_time = std::max(piece_time, std::abs(waypoints[k][d] - waypoints[k - 1][d]) / m.joints[arm.dofs[d]].limits.velocity);
  path_ = std::make_unique<ArmPath>();
  path_->waypoints = std::move(waypoints);
  path_->piece_time = piece_time;
  path_->t0 = time();
  palm_goal_ = goal;
  TeleopReply r;
  const Vec3 p = goal.translation();
  r.detail = {{"duration", path_->duration()}, {"palm_goal", {p.x(), p.y(), p.z()}}};
  return r;
}

std::string TeleopSession::collisionAt(const VecX& q_arm) const {
  SimState scratch = rig_->sim.state();
  setDeviceDofs(*scene_.model, scratch, scene_.arm, q_arm);
  world_->update(scratch);
  for (const int body : fixed_bodies_)
    if (world_->inCollision(hand_set_, BodySet::ofBody(body))) return "'" + scene_.model->bodies[body].name + "'";
  return "";
}

TeleopReply TeleopSession::preshape(double phi) {
  const int knuckle = scene_.hand.knuckleJoint();
  const JointLimits& L = scene_.model->joints[knuckle].limits;
  if (phi < L.lower || phi > L.upper)
    return refused("pre-shape " + std::to_string(phi) + " rad is outside the knuckle's range [" + std::to_string(L.lower) +
                   ", " + std::to_string(L.upper) + "] rad");
  rig_->hand.commandJoint(knuckle, phi, 0);
  return {};
}

void TeleopSession::openFingers() {
  rig_->controller.reset();
  const HandModel& h = scene_.hand;
  const double b_open = h.closing().b_open;
  for (int i = 0; i < h.numFingers(); ++i) {
    rig_->hand.commandJoint(h.proximalJoint(i), b_open, 0);
    rig_->hand.commandJoint(h.distalJoint(i), -b_open, 0);
  }
}

TeleopReply TeleopSession::startController(bool tactile) {
  if (rig_->controller && rig_->tactile_controller == tactile && !rig_->controller->finished())
    return refused(std::string("the ") + (tactile ? "tactile controller" : "closing motion") + " is already running");
  rig_->controller = makeGraspController(scene_.hand, rig_->tactile_io, controlCase(tactile ? 2 : 1));
  rig_->tactile_controller = tactile;
  rig_->controller->start(rig_->hand);
  return {};
}

}  // namespace graspsim

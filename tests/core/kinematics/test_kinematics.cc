// Forward kinematics, Jacobian and IK on scenes built in code: the LWA3 arm (extended
// configuration, sdh-lwa3-facts §3.1), a small tree device with a prismatic and coupled joints,
// a one-joint device, and an SDH-like mirrored knuckle.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <iostream>
#include <random>
#include <vector>

#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "core/kinematics/jacobian.h"
#include "core/scene/compile.h"
#include "core/scene/spec.h"
#include "core/scene/state.h"

namespace graspsim {
namespace {

// ---- scene building ------------------------------------------------------------------------------

JointSpec revolute(const std::string& name, const Vec3& axis, double lower, double upper) {
  JointSpec j;
  j.name = name;
  j.type = JointType::Revolute;
  j.axis = axis;
  j.limits.lower = lower;
  j.limits.upper = upper;
  return j;
}

JointSpec prismatic(const std::string& name, const Vec3& axis, double lower, double upper) {
  JointSpec j = revolute(name, axis, lower, upper);
  j.type = JointType::Prismatic;
  return j;
}

JointSpec mimic(JointSpec j, const std::string& of, double gain, double offset) {
  j.mimic = of;
  j.gain = gain;
  j.offset = offset;
  return j;
}

// A kinematic link with one capsule of the given length along its z (none when length is 0).
BodySpec link(const std::string& name, const std::string& parent, const Pose& X_PB, std::optional<JointSpec> joint,
              const std::string& device, double capsule_length = 0) {
  BodySpec b;
  b.name = name;
  b.kind = BodyKind::Kinematic;
  b.parent = parent;
  b.pose = X_PB;
  b.joint = std::move(joint);
  b.device = device;
  if (capsule_length > 0) {
    GeometrySpec g;
    g.shape = CapsuleShape{0.04, capsule_length};
    g.pose = makePose(Vec3(0, 0, capsule_length / 2));
    b.geometries.push_back(g);
  }
  return b;
}

constexpr double kRoll = 3.1;    // roll joints: ±6.25 on the real arm; narrower is the harder test
constexpr double kPitch = 1.97;  // pitch joints

// LWA3, extended configuration: spherical shoulder at 0.30, upper arm 0.328, forearm 0.2765, flange
// 0.2374 beyond the wrist pitch joint.
SceneModelPtr makeLwa3() {
  SceneSpec spec;
  spec.name = "lwa3";
  spec.devices.push_back({"arm", {}});
  BodySpec base;
  base.name = "base";
  base.kind = BodyKind::Fixed;
  spec.bodies.push_back(base);
  const Vec3 z = Vec3::UnitZ(), y = Vec3::UnitY();
  spec.bodies.push_back(link("link1", "base", makePose(Vec3(0, 0, 0.30)), revolute("j1", z, -kRoll, kRoll), "arm"));
  spec.bodies.push_back(link("link2", "link1", Pose::Identity(), revolute("j2", y, -kPitch, kPitch), "arm"));
  spec.bodies.push_back(link("link3", "link2", Pose::Identity(), revolute("j3", z, -kRoll, kRoll), "arm", 0.328));
  spec.bodies.push_back(link("link4", "link3", makePose(Vec3(0, 0, 0.328)), revolute("j4", y, -kPitch, kPitch), "arm"));
  spec.bodies.push_back(link("link5", "link4", Pose::Identity(), revolute("j5", z, -kRoll, kRoll), "arm", 0.2765));
  spec.bodies.push_back(link("link6", "link5", makePose(Vec3(0, 0, 0.2765)), revolute("j6", y, -kPitch, kPitch), "arm"));
  spec.bodies.push_back(link("link7", "link6", Pose::Identity(), revolute("j7", z, -kRoll, kRoll), "arm", 0.2374));
  spec.frames.push_back({"flange", "link7", makePose(Vec3(0, 0, 0.2374)), {}});
  return compileScene(spec);
}

// A tree device mixing joint types, on a base that is itself turned (so nothing is axis-aligned):
//   base -A(rev)-> la -P(prism)-> lp -R(rev)-> lr -E(prism, mimic P x0.5)-> le -> "tip"
//   base -C(rev, mimic A x-1 +0.1)-> lc -D(rev)-> ld -> "tip2"
SceneModelPtr makeTree() {
  SceneSpec spec;
  spec.name = "tree";
  spec.devices.push_back({"tree", {}});
  BodySpec base;
  base.name = "base";
  base.kind = BodyKind::Fixed;
  base.pose = makePose(Vec3(0.1, -0.2, 0.3), Vec3(0.3, -0.2, 0.5));
  spec.bodies.push_back(base);
  const Vec3 tilted = Vec3(0.2, 0.9, -0.4).normalized();
  spec.bodies.push_back(link("la", "base", makePose(Vec3(0.05, 0, 0.1), Vec3(0, 0.3, 0)),
                             revolute("A", Vec3::UnitZ(), -1.5, 1.5), "tree", 0.1));
  spec.bodies.push_back(link("lp", "la", makePose(Vec3(0, 0.02, 0.1)), prismatic("P", Vec3(1, 0, 1).normalized(), -0.1, 0.2), "tree"));
  spec.bodies.push_back(link("lr", "lp", makePose(Vec3(0.1, 0, 0.05), Vec3(0.4, 0, -0.2)), revolute("R", tilted, -2, 2), "tree"));
  spec.bodies.push_back(link("le", "lr", makePose(Vec3(0, 0.1, 0)),
                             mimic(prismatic("E", Vec3::UnitY(), -1, 1), "P", 0.5, 0), "tree"));
  spec.frames.push_back({"tip", "le", makePose(Vec3(0.03, 0.01, 0.08), Vec3(0.1, 0.2, 0.3)), {}});
  spec.bodies.push_back(link("lc", "base", makePose(Vec3(-0.05, 0, 0.1)),
                             mimic(revolute("C", Vec3::UnitX(), -2, 2), "A", -1, 0.1), "tree"));
  spec.bodies.push_back(link("ld", "lc", makePose(Vec3(0, 0, 0.12)), revolute("D", Vec3::UnitY(), -2, 2), "tree"));
  spec.frames.push_back({"tip2", "ld", makePose(Vec3(0.02, 0, 0.1)), {}});
  return compileScene(spec);
}

// One revolute joint with narrow limits carrying a point 0.1 m out.
SceneModelPtr makeOneJoint() {
  SceneSpec spec;
  spec.devices.push_back({"dial", {}});
  spec.bodies.push_back(link("needle", "", makePose(Vec3(0, 0, 0.2)), revolute("turn", Vec3::UnitZ(), -0.5, 0.5), "dial"));
  spec.frames.push_back({"point", "needle", makePose(Vec3(0.1, 0, 0)), {}});
  return compileScene(spec);
}

// SDH-like knuckle: two finger bases mirrored about the palm's xz plane, B = -A.
SceneModelPtr makeKnuckle() {
  SceneSpec spec;
  spec.devices.push_back({"hand", {}});
  BodySpec palm;
  palm.name = "palm";
  palm.kind = BodyKind::Fixed;
  spec.bodies.push_back(palm);
  spec.bodies.push_back(link("fa", "palm", makePose(Vec3(0.019, 0.033, 0.0745)), revolute("A", Vec3::UnitZ(), 0, kPi / 2), "hand"));
  spec.bodies.push_back(link("fb", "palm", makePose(Vec3(0.019, -0.033, 0.0745)),
                             mimic(revolute("B", Vec3::UnitZ(), -kPi / 2, 0), "A", -1, 0), "hand"));
  spec.frames.push_back({"tip_a", "fa", makePose(Vec3(0.05, 0.0, 0.08)), {}});
  spec.frames.push_back({"tip_b", "fb", makePose(Vec3(0.05, 0.0, 0.08)), {}});
  return compileScene(spec);
}

// ---- helpers ------------------------------------------------------------------------------------

double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Independent joints' limits of a device.
void dofLimits(const SceneModel& m, int device, VecX& lower, VecX& upper) {
  const auto& dofs = m.devices[device].dofs;
  lower.resize(dofs.size());
  upper.resize(dofs.size());
  for (size_t i = 0; i < dofs.size(); ++i) {
    lower[i] = m.joints[dofs[i]].limits.lower;
    upper[i] = m.joints[dofs[i]].limits.upper;
  }
}

VecX randomDofs(const SceneModel& m, int device, std::mt19937_64& rng, double margin = 0) {
  VecX lo, hi;
  dofLimits(m, device, lo, hi);
  VecX q(lo.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = lo[i] + margin + uniform(rng) * (hi[i] - lo[i] - 2 * margin);
  return q;
}

Pose poseAt(const SceneModel& m, SimState s, int device, int frame, const VecX& q) {
  setDeviceDofs(m, s, device, q);
  return s.X_WF[frame];
}

Vec3 rotationVector(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

// Every joint of the device (coupled ones too) inside its limits when q is applied.
void expectWithinLimits(const SceneModel& m, int device, const VecX& q) {
  SimState s = makeInitialState(m);
  setDeviceDofs(m, s, device, q);
  for (int j : m.devices[device].joints) {
    EXPECT_GE(s.q[j], m.joints[j].limits.lower - 1e-12) << m.joints[j].name;
    EXPECT_LE(s.q[j], m.joints[j].limits.upper + 1e-12) << m.joints[j].name;
  }
}

// Central differences of forward kinematics: linear velocity of p_F, angular velocity of F.
MatX numericJacobian(const SceneModel& m, const SimState& s0, int device, int frame, const Vec3& p_F, const VecX& q) {
  const double h = 1e-6;
  MatX J(6, q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    VecX qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Pose Xp = poseAt(m, s0, device, frame, qp), Xm = poseAt(m, s0, device, frame, qm);
    J.block<3, 1>(0, i) = (Xp * p_F - Xm * p_F) / (2 * h);
    J.block<3, 1>(3, i) = rotationVector(Xp.linear() * Xm.linear().transpose()) / (2 * h);
  }
  return J;
}

void expectJacobianMatchesFiniteDifferences(const SceneModel& m, int device, int frame, const Vec3& p_F, int samples,
                                            uint64_t seed) {
  std::mt19937_64 rng(seed);
  SimState s = makeInitialState(m);
  for (int k = 0; k < samples; ++k) {
    const VecX q = randomDofs(m, device, rng);
    setDeviceDofs(m, s, device, q);
    const MatX J = frameJacobian(m, s, device, frame, p_F);
    const MatX J_fd = numericJacobian(m, s, device, frame, p_F, q);
    ASSERT_EQ(J.rows(), 6);
    ASSERT_EQ(J.cols(), q.size());
    EXPECT_LT((J - J_fd).cwiseAbs().maxCoeff(), 1e-6) << "q = " << q.transpose() << "\nJ =\n" << J << "\nJ_fd =\n" << J_fd;
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// ---- device dofs ---------------------------------------------------------------------------------

TEST(DeviceDofs, RoundTripDerivesCoupledJoints) {
  const auto m = makeTree();
  const int dev = m->device("tree");
  const auto& dofs = m->devices[dev].dofs;
  ASSERT_EQ(dofs.size(), 4u);  // A, P, R, D; C and E are coupled
  SimState s = makeInitialState(*m);
  const VecX q = (VecX(4) << 0.3, 0.05, -0.7, 1.1).finished();
  setDeviceDofs(*m, s, dev, q);
  EXPECT_EQ(deviceDofs(*m, s, dev), q);
  EXPECT_DOUBLE_EQ(s.q[m->joint("C")], -0.3 + 0.1);
  EXPECT_DOUBLE_EQ(s.q[m->joint("E")], 0.5 * 0.05);
  // World poses are current after setting.
  EXPECT_TRUE(s.X_WF[m->frame("tip")].isApprox(framePose(*m, s, m->frame("tip")), 1e-14));
}

// ---- Jacobian ------------------------------------------------------------------------------------

TEST(Jacobian, RevoluteArmMatchesFiniteDifferences) {
  const auto m = makeLwa3();
  expectJacobianMatchesFiniteDifferences(*m, m->device("arm"), m->frame("flange"), Vec3(0.01, -0.02, 0.05), 25, 11);
}

TEST(Jacobian, PrismaticAndCoupledJointsMatchFiniteDifferences) {
  const auto m = makeTree();
  const int dev = m->device("tree");
  expectJacobianMatchesFiniteDifferences(*m, dev, m->frame("tip"), Vec3(0.02, 0.0, -0.01), 25, 12);
  expectJacobianMatchesFiniteDifferences(*m, dev, m->frame("tip2"), Vec3(0.0, 0.03, 0.01), 25, 13);
}

TEST(Jacobian, ColumnsFollowTheChain) {
  const auto m = makeTree();
  const int dev = m->device("tree");
  SimState s = makeInitialState(*m);
  setDeviceDofs(*m, s, dev, (VecX(4) << 0.2, 0.1, 0.3, -0.4).finished());
  // tip2 hangs off C (driven by A, gain -1) and D: P and R do not move it; A does, through C.
  const MatX J = frameJacobian(*m, s, dev, m->frame("tip2"));
  EXPECT_EQ(J.col(1).norm(), 0.0);
  EXPECT_EQ(J.col(2).norm(), 0.0);
  const Vec3 a_W = s.X_WF[m->frame("lc")].linear() * Vec3::UnitX();
  const Vec3 w_A = J.block<3, 1>(3, 0);
  EXPECT_TRUE(w_A.isApprox(-a_W, 1e-14));
  // The world frame is moved by nothing.
  EXPECT_EQ(frameJacobian(*m, s, dev, 0).norm(), 0.0);
}

// ---- coupled knuckle -----------------------------------------------------------------------------

TEST(ForwardKinematics, CoupledKnuckleMirrors) {
  const auto m = makeKnuckle();
  const int dev = m->device("hand");
  ASSERT_EQ(m->devices[dev].dofs.size(), 1u);
  SimState s = makeInitialState(*m);
  const Mat3 M = Vec3(1, -1, 1).asDiagonal();  // reflection in the palm's xz plane
  for (double a : {0.0, 0.3, kPi / 3, kPi / 2}) {
    setDeviceDofs(*m, s, dev, VecX::Constant(1, a));
    EXPECT_DOUBLE_EQ(s.q[m->joint("B")], -a);
    const Pose& X_A = s.X_WF[m->frame("tip_a")];
    const Pose& X_B = s.X_WF[m->frame("tip_b")];
    EXPECT_TRUE((M * X_A.translation()).isApprox(X_B.translation(), 1e-14)) << "a = " << a;
    EXPECT_TRUE((M * X_A.linear() * M).isApprox(X_B.linear(), 1e-14)) << "a = " << a;
  }
  // At 0 both fingers point their +x the same way, across the palm.
  setDeviceDofs(*m, s, dev, VecX::Constant(1, 0.0));
  EXPECT_NEAR(s.X_WF[m->frame("tip_a")].translation().x(), s.X_WF[m->frame("tip_b")].translation().x(), 1e-15);
}

// ---- IK: reachable targets -----------------------------------------------------------------------

struct Lwa3 {
  SceneModelPtr model = makeLwa3();
  int arm = model->device("arm");
  int flange = model->frame("flange");
  SimState state = makeInitialState(*model);
};

TEST(Ik, ReachesRandomReachablePoses) {
  Lwa3 r;
  std::mt19937_64 rng(42);
  int total_iterations = 0;
  for (int k = 0; k < 100; ++k) {
    const VecX q_true = randomDofs(*r.model, r.arm, rng);
    const Pose X_WT = poseAt(*r.model, r.state, r.arm, r.flange, q_true);
    IkOptions opt;
    opt.seed = static_cast<uint64_t>(k) + 1;
    const IkResult res = solveIk(*r.model, r.state, r.arm, r.flange, X_WT, VecX(), opt);
    ASSERT_TRUE(res.success) << "pose " << k << ": " << res.failure;
    EXPECT_TRUE(res.failure.empty());
    total_iterations += res.iterations;
    // Checked independently of the solver, by forward kinematics.
    const Pose X = poseAt(*r.model, r.state, r.arm, r.flange, res.q);
    EXPECT_LE((X.translation() - X_WT.translation()).norm(), 1e-6);
    EXPECT_LE(rotationDistance(X.linear(), X_WT.linear()), 1e-6);
    EXPECT_LE(res.position_error, opt.position_tolerance);
    EXPECT_LE(res.rotation_error, opt.rotation_tolerance);
    expectWithinLimits(*r.model, r.arm, res.q);
  }
  std::cout << "[ info ] mean iterations per solve from the zero start: " << total_iterations / 100.0 << "\n";
}

TEST(Ik, ReachesPosesOnACoupledTreeBranch) {
  const auto m = makeTree();
  const int dev = m->device("tree");
  const SimState s = makeInitialState(*m);
  std::mt19937_64 rng(7);
  for (const char* frame_name : {"tip", "tip2"}) {
    const int frame = m->frame(frame_name);
    for (int k = 0; k < 30; ++k) {
      const VecX q_true = randomDofs(*m, dev, rng);
      const Pose X_WT = poseAt(*m, s, dev, frame, q_true);
      const IkResult res = solveIk(*m, s, dev, frame, X_WT);
      ASSERT_TRUE(res.success) << frame_name << " pose " << k << ": " << res.failure;
      const Pose X = poseAt(*m, s, dev, frame, res.q);
      EXPECT_LE((X.translation() - X_WT.translation()).norm(), 1e-6);
      EXPECT_LE(rotationDistance(X.linear(), X_WT.linear()), 1e-6);
      expectWithinLimits(*m, dev, res.q);
    }
  }
}

TEST(Ik, StartAtTheAnswerTakesNoIterations) {
  Lwa3 r;
  const VecX q = (VecX(7) << 0.1, 0.5, -0.3, 1.0, 0.2, -0.8, 0.4).finished();
  const Pose X_WT = poseAt(*r.model, r.state, r.arm, r.flange, q);
  const IkResult res = solveIk(*r.model, r.state, r.arm, r.flange, X_WT, q);
  EXPECT_TRUE(res.success);
  EXPECT_EQ(res.iterations, 0);
  EXPECT_EQ(res.q, q);
}

// ---- IK: unreachable targets ---------------------------------------------------------------------

TEST(Ik, ReportsTargetBeyondReach) {
  Lwa3 r;
  const Pose X_WT = makePose(Vec3(2.0, 0.3, 0.5), Vec3(0.2, 0.1, 0));
  const IkResult res = solveIk(*r.model, r.state, r.arm, r.flange, X_WT);
  EXPECT_FALSE(res.success);
  EXPECT_NE(res.failure.find("beyond its reach"), std::string::npos) << res.failure;
  EXPECT_GT(res.position_error, 1.0);
  ASSERT_EQ(res.q.size(), 7);
  expectWithinLimits(*r.model, r.arm, res.q);
  std::cout << "[ info ] " << res.failure << "\n";
}

TEST(Ik, ReportsTargetInsideTheArmsDeadZone) {
  // The wrist cannot come closer than ~0.34 m to the shoulder (pitch limits), so the flange cannot
  // sit on the shoulder, though the target is well inside the reach sphere.
  Lwa3 r;
  const Pose X_WT = makePose(Vec3(0, 0, 0.30));
  const IkResult res = solveIk(*r.model, r.state, r.arm, r.flange, X_WT);
  EXPECT_FALSE(res.success);
  EXPECT_NE(res.failure.find("did not converge"), std::string::npos) << res.failure;
  EXPECT_NE(res.failure.find("21 attempts"), std::string::npos) << res.failure;
  EXPECT_GT(res.position_error, 0.05);
  expectWithinLimits(*r.model, r.arm, res.q);
  std::cout << "[ info ] " << res.failure << "\n";
}

TEST(Ik, ReportsPoseBeyondAJointLimit) {
  const auto m = makeOneJoint();
  const int dev = m->device("dial"), frame = m->frame("point");
  const SimState s = makeInitialState(*m);
  SimState unlimited = s;
  unlimited.q[0] = 1.0;  // past the upper limit 0.5
  forwardKinematics(*m, unlimited);
  const IkResult res = solveIk(*m, s, dev, frame, unlimited.X_WF[frame]);
  EXPECT_FALSE(res.success);
  EXPECT_NE(res.failure.find("did not converge"), std::string::npos) << res.failure;
  EXPECT_NE(res.failure.find("at joint limits: turn"), std::string::npos) << res.failure;
  ASSERT_EQ(res.q.size(), 1);
  EXPECT_EQ(res.q[0], 0.5);  // the closest it can get
  EXPECT_NEAR(res.rotation_error, 0.5, 1e-9);
  std::cout << "[ info ] " << res.failure << "\n";

  // And inside the limit it is found.
  SimState inside = s;
  inside.q[0] = -0.4;
  forwardKinematics(*m, inside);
  const IkResult ok = solveIk(*m, s, dev, frame, inside.X_WF[frame]);
  EXPECT_TRUE(ok.success) << ok.failure;
  EXPECT_NEAR(ok.q[0], -0.4, 1e-7);
}

TEST(Ik, ClampsAStartOutsideTheLimits) {
  Lwa3 r;
  const VecX q_true = (VecX(7) << 0.3, 0.4, 0.5, -1.0, 0.2, 0.6, -0.1).finished();
  const Pose X_WT = poseAt(*r.model, r.state, r.arm, r.flange, q_true);
  const VecX q_start = VecX::Constant(7, 10.0);
  const IkResult res = solveIk(*r.model, r.state, r.arm, r.flange, X_WT, q_start);
  EXPECT_TRUE(res.success) << res.failure;
  expectWithinLimits(*r.model, r.arm, res.q);
}

TEST(Ik, FrameNotMovedByTheDevice) {
  Lwa3 r;
  const IkResult res = solveIk(*r.model, r.state, r.arm, r.model->frame("base"), makePose(Vec3(0.5, 0, 0)));
  EXPECT_FALSE(res.success);
  EXPECT_NE(res.failure.find("not moved by device 'arm'"), std::string::npos) << res.failure;
}

// ---- IK: determinism -----------------------------------------------------------------------------

bool bitIdentical(const VecX& a, const VecX& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
}

TEST(Ik, SameSeedSameAnswerBitForBit) {
  Lwa3 r;
  IkOptions opt;
  opt.seed = 1234;
  // Reachable, from a far start; and unreachable, so that every restart runs.
  const VecX q_true = (VecX(7) << -2.0, 1.2, 2.5, -1.5, -2.8, 1.0, 3.0).finished();
  const Pose reachable = poseAt(*r.model, r.state, r.arm, r.flange, q_true);
  const Pose dead_zone = makePose(Vec3(0, 0, 0.30));
  for (const Pose& X_WT : {reachable, dead_zone}) {
    const IkResult a = solveIk(*r.model, r.state, r.arm, r.flange, X_WT, VecX(), opt);
    const IkResult b = solveIk(*r.model, r.state, r.arm, r.flange, X_WT, VecX(), opt);
    EXPECT_EQ(a.success, b.success);
    EXPECT_TRUE(bitIdentical(a.q, b.q));
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.failure, b.failure);
  }
  // Another seed explores other restarts (the unreachable case runs all of them).
  IkOptions other = opt;
  other.seed = 99;
  const IkResult a = solveIk(*r.model, r.state, r.arm, r.flange, dead_zone, VecX(), opt);
  const IkResult c = solveIk(*r.model, r.state, r.arm, r.flange, dead_zone, VecX(), other);
  EXPECT_FALSE(bitIdentical(a.q, c.q));
}

// ---- IK: timing ----------------------------------------------------------------------------------

TEST(Ik, Timing) {
  Lwa3 r;
  std::mt19937_64 rng(5);
  std::vector<double> near_us, random_us;
  int near_fail = 0, random_fail = 0;
  for (int k = 0; k < 300; ++k) {
    const VecX q_true = randomDofs(*r.model, r.arm, rng);
    const Pose X_WT = poseAt(*r.model, r.state, r.arm, r.flange, q_true);
    VecX q_near = q_true;
    for (Eigen::Index i = 0; i < q_near.size(); ++i) q_near[i] += 0.1 * (2 * uniform(rng) - 1);
    const VecX q_random = randomDofs(*r.model, r.arm, rng);
    for (int which = 0; which < 2; ++which) {
      const auto t0 = std::chrono::steady_clock::now();
      const IkResult res = solveIk(*r.model, r.state, r.arm, r.flange, X_WT, which == 0 ? q_near : q_random);
      const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
      (which == 0 ? near_us : random_us).push_back(us);
      if (!res.success) ++(which == 0 ? near_fail : random_fail);
    }
  }
  EXPECT_EQ(near_fail, 0);
  EXPECT_EQ(random_fail, 0);
  std::cout << "[ info ] LWA3 IK median " << median(near_us) << " us from a nearby start (+-0.1 rad), "
            << median(random_us) << " us from a random start; max " << *std::max_element(random_us.begin(), random_us.end())
            << " us\n";
}

}  // namespace
}  // namespace graspsim

// The principal centre-of-mass frame every backend simulates a rigid body in
// (core/physics/principal_frame.h); engine-free, so it runs in builds without engines too.
#include <gtest/gtest.h>

#include "core/physics/principal_frame.h"
#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

using test::kSkewBody;
using test::scene;

// An off-centre COM with rotated principal axes: the COM-frame conversions invert each other
// (the engine round trip and free flight of this body: test_engine_physics.cc, every engine).
TEST(PrincipalFrame, ComFrameConversionsInvertEachOtherWithOffCentreComAndRotatedPrincipalAxes) {
  const auto model = loadSceneString(scene(kSkewBody));
  const MassProperties& mass = model->bodies[0].mass;
  const PrincipalFrame pf = principalFrame(mass);
  // C really is principal: the inertia in C's axes is diagonal with the moments.
  const Mat3 R = pf.X_BC.linear();
  const Mat3 I_C = R.transpose() * mass.inertia * R;
  EXPECT_LT((I_C - Mat3(pf.moments.asDiagonal())).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);

  BodyState s;
  s.X_WB = makePose(Vec3(0.1, 0.2, 0.5), Vec3(0.3, -0.2, 0.7));
  s.V_WB.linear = Vec3(0.3, -0.1, 0.2);
  s.V_WB.angular = Vec3(1.0, -2.0, 0.5);
  Pose X_WC;
  Vec3 v_WC;
  comFromBody(pf.X_BC, s, X_WC, v_WC);
  const BodyState back = bodyFromCom(pf.X_BC, X_WC, v_WC, s.V_WB.angular);
  EXPECT_LT((back.X_WB.matrix() - s.X_WB.matrix()).norm(), 1e-14);
  EXPECT_LT((back.V_WB.linear - s.V_WB.linear).norm(), 1e-14);
}

TEST(PrincipalFrame, DiagonalInertiaKeepsTheBodyAxesExactly) {
  MassProperties mass;
  mass.mass = 0.3;
  mass.com = Vec3(0.01, -0.02, 0.03);
  mass.inertia = Vec3(0.002, 0.003, 0.001).asDiagonal();
  const PrincipalFrame pf = principalFrame(mass);
  EXPECT_EQ(pf.X_BC.linear(), Mat3::Identity());
  EXPECT_EQ(pf.X_BC.translation(), mass.com);
  EXPECT_EQ(pf.moments, Vec3(0.002, 0.003, 0.001));
}

}  // namespace
}  // namespace graspsim

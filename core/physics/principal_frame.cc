#include "core/physics/principal_frame.h"

namespace graspsim {

PrincipalFrame principalFrame(const MassProperties& mass) {
  PrincipalFrame out;
  out.X_BC.translation() = mass.com;
  const Mat3& I = mass.inertia;
  const bool diagonal = I(0, 1) == 0 && I(0, 2) == 0 && I(1, 2) == 0 && I(1, 0) == 0 && I(2, 0) == 0 && I(2, 1) == 0;
  if (diagonal) {
    out.moments = I.diagonal();
    return out;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (I + I.transpose()));
  Mat3 R = eig.eigenvectors();
  // Eigenvectors come with arbitrary signs; a rotation needs det = +1.
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  out.X_BC.linear() = R;
  out.moments = eig.eigenvalues();
  return out;
}

void comFromBody(const Pose& X_BC, const BodyState& body, Pose& X_WC, Vec3& v_WC) {
  X_WC = body.X_WB * X_BC;
  const Vec3 r_W = body.X_WB.linear() * X_BC.translation();  // body origin -> COM, world axes
  v_WC = body.V_WB.linear + body.V_WB.angular.cross(r_W);
}

BodyState bodyFromCom(const Pose& X_BC, const Pose& X_WC, const Vec3& v_WC, const Vec3& w_W) {
  BodyState s;
  s.X_WB = X_WC * X_BC.inverse();
  const Vec3 r_W = s.X_WB.linear() * X_BC.translation();
  s.V_WB.linear = v_WC - w_W.cross(r_W);
  s.V_WB.angular = w_W;
  return s;
}

}  // namespace graspsim

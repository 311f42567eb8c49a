#include "grasp/quality/min_norm_point.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

namespace graspsim {

namespace {

// Weights alpha (summing to 1) of the point of aff(P_S) nearest the origin, from the KKT system
// [G 1; 1ᵀ 0][alpha; mu] = [0; 1] with G = P_Sᵀ P_S. A rank-revealing solve keeps an affinely
// dependent S (only possible through round-off) from blowing up.
VecX affineMinimizer(const MatX& PS) {
  const int k = static_cast<int>(PS.cols());
  MatX kkt = MatX::Zero(k + 1, k + 1);
  kkt.topLeftCorner(k, k) = PS.transpose() * PS;
  kkt.block(0, k, k, 1).setOnes();
  kkt.block(k, 0, 1, k).setOnes();
  VecX rhs = VecX::Zero(k + 1);
  rhs[k] = 1;
  return Eigen::CompleteOrthogonalDecomposition<MatX>(kkt).solve(rhs).head(k);
}

MatX columns(const MatX& points, const std::vector<int>& ids) {
  MatX out(points.rows(), static_cast<Eigen::Index>(ids.size()));
  for (size_t i = 0; i < ids.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = points.col(ids[i]);
  return out;
}

}  // namespace

NearestPoint nearestPointToOrigin(const MatX& points) {
  if (points.cols() == 0) throw std::invalid_argument("nearestPointToOrigin: no points");
  const double scale2 = std::max(points.colwise().squaredNorm().maxCoeff(), 1e-300);
  const double tol = 1e-12;  // relative to the largest squared norm

  Eigen::Index start = 0;
  points.colwise().squaredNorm().minCoeff(&start);
  std::vector<int> S{static_cast<int>(start)};
  VecX lambda = VecX::Ones(1);
  VecX x = points.col(start);

  NearestPoint out;
  const int max_major = 50 + 10 * static_cast<int>(points.cols());
  int major = 0;
  for (; major < max_major; ++major) {
    if (x.squaredNorm() <= tol * tol * scale2) break;  // the origin is (numerically) in the hull
    // Major cycle: the point most opposed to x; none better than x itself means x is optimal.
    Eigen::Index j = 0;
    (points.transpose() * x).minCoeff(&j);
    if (x.squaredNorm() - points.col(j).dot(x) <= tol * scale2) break;
    if (std::find(S.begin(), S.end(), static_cast<int>(j)) != S.end()) break;  // round-off stall
    const double before = x.squaredNorm();
    S.push_back(static_cast<int>(j));
    lambda.conservativeResize(lambda.size() + 1);
    lambda[lambda.size() - 1] = 0;
    // Minor cycles: move toward the affine minimiser, dropping points whose weight reaches 0.
    for (;;) {
      const VecX alpha = affineMinimizer(columns(points, S));
      if ((alpha.array() > tol).all()) {
        lambda = alpha;
        break;
      }
      double theta = 1;
      for (int i = 0; i < alpha.size(); ++i)
        if (alpha[i] <= tol && lambda[i] - alpha[i] > 0) theta = std::min(theta, lambda[i] / (lambda[i] - alpha[i]));
      lambda = (1 - theta) * lambda + theta * alpha;
      std::vector<int> keepS;
      std::vector<double> keepL;
      for (int i = 0; i < lambda.size(); ++i)
        if (lambda[i] > tol) keepS.push_back(S[i]), keepL.push_back(lambda[i]);
      if (keepS.empty()) keepS.push_back(S.back()), keepL.push_back(1);
      S = keepS;
      lambda = Eigen::Map<const VecX>(keepL.data(), static_cast<Eigen::Index>(keepL.size()));
      lambda /= lambda.sum();
      if (S.size() == 1) break;
    }
    x = columns(points, S) * lambda;
    // Each major cycle strictly decreases |x| in exact arithmetic; no progress means round-off
    // has the last word and x is as good as it gets.
    if (x.squaredNorm() >= before * (1 - 1e-14)) break;
  }
  out.converged = major < max_major;
  out.point = x;
  out.distance = x.norm() <= tol * std::sqrt(scale2) ? 0 : x.norm();
  return out;
}

}  // namespace graspsim

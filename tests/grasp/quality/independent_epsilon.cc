#include "tests/grasp/quality/independent_epsilon.h"

#include <algorithm>
#include <limits>
#include <vector>

#include <Eigen/LU>
#include <Eigen/SVD>

namespace graspsim {

double bruteForceEpsilon(const MatX& W) {
  const int n = static_cast<int>(W.cols());
  const double tol = 1e-10;
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> idx{0, 1, 2, 3, 4, 5};
  for (;;) {
    Eigen::Matrix<double, 5, 6> A;
    for (int r = 0; r < 5; ++r) A.row(r) = (W.col(idx[r + 1]) - W.col(idx[0])).transpose();
    Eigen::FullPivLU<Eigen::Matrix<double, 5, 6>> lu(A);
    lu.setThreshold(1e-10);
    if (lu.rank() == 5) {
      VecX a = lu.kernel().col(0).normalized();
      double b = a.dot(W.col(idx[0]));
      const VecX s = a.transpose() * W;
      if ((s.array() <= b + tol).all() || (s.array() >= b - tol).all()) {
        if ((s.array() >= b - tol).all()) a = -a, b = -b;  // outward: points have a·w <= b
        best = std::min(best, b);  // distance of the origin from the plane, positive inside
      }
    }
    int k = 5;  // next combination
    while (k >= 0 && idx[k] == n - 6 + k) --k;
    if (k < 0) break;
    ++idx[k];
    for (int j = k + 1; j < 6; ++j) idx[j] = idx[j - 1] + 1;
  }
  return best;
}

double support(const MatX& W, const VecX& u) { return (u.transpose() * W).maxCoeff(); }

namespace {

// Near a local minimum u of h, the points with u·w close to h(u) are the vertices of the facet
// whose normal is that minimum: the hyperplane fitted through them (least squares, the smallest
// singular vector of the centred points) is a better direction than random steps find. Tried for
// bands of decreasing width, kept only where it lowers h, so the result is still some h(u).
double polish(const MatX& W, VecX& u) {
  const double scale = W.colwise().norm().maxCoeff();
  double h = support(W, u);
  for (double band = 1e-1; band > 1e-10; band *= 0.3) {
    const VecX s = W.transpose() * u;
    std::vector<Eigen::Index> active;
    for (Eigen::Index j = 0; j < W.cols(); ++j)
      if (s[j] >= h - band * scale) active.push_back(j);
    if (active.size() < 6) continue;
    MatX A(6, static_cast<Eigen::Index>(active.size()));
    for (size_t k = 0; k < active.size(); ++k) A.col(static_cast<Eigen::Index>(k)) = W.col(active[k]);
    const MatX centred = A.colwise() - A.rowwise().mean();
    VecX a = Eigen::JacobiSVD<MatX>(centred, Eigen::ComputeFullU).matrixU().col(5);
    if (a.dot(u) < 0) a = -a;
    const double ha = support(W, a);
    if (ha < h) u = a, h = ha;
  }
  return h;
}

}  // namespace

double supportFunctionEpsilon(const MatX& W, std::mt19937& rng, int samples, int refined) {
  std::normal_distribution<double> g;
  auto randomDir = [&]() {
    VecX u(6);
    for (int i = 0; i < 6; ++i) u[i] = g(rng);
    return VecX(u.normalized());
  };
  std::vector<std::pair<double, VecX>> starts;
  for (int s = 0; s < samples; ++s) {
    VecX u = randomDir();
    starts.emplace_back(support(W, u), u);
  }
  std::sort(starts.begin(), starts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < std::min(refined, samples); ++s) {
    VecX u = starts[s].second;
    double h = starts[s].first;
    for (double step = 0.2; step > 1e-9; step *= 0.5) {
      for (int tries = 0; tries < 400; ++tries) {
        const VecX v = (u + step * randomDir()).normalized();
        const double hv = support(W, v);
        if (hv < h) u = v, h = hv, tries = 0;
      }
      h = polish(W, u);
    }
    best = std::min(best, polish(W, u));
  }
  return best;
}

double hausdorffDistance(const MatX& A, const MatX& B) {
  auto directed = [](const MatX& from, const MatX& to) {
    double worst = 0;
    for (Eigen::Index i = 0; i < from.cols(); ++i)
      worst = std::max(worst, (to.colwise() - from.col(i)).colwise().norm().minCoeff());
    return worst;
  };
  return std::max(directed(A, B), directed(B, A));
}

}  // namespace graspsim

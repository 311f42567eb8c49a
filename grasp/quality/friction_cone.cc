#include "grasp/quality/friction_cone.h"

#include <cmath>
#include <stdexcept>

namespace graspsim {

std::pair<Vec3, Vec3> frictionTangents(const Vec3& n) {
  // The least aligned world axis keeps n × e well away from zero (|n × e| >= sqrt(2/3)).
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) < std::abs(n[axis])) axis = k;
  const Vec3 t1 = n.cross(Vec3::Unit(axis)).normalized();
  return {t1, n.cross(t1)};
}

std::vector<Vec3> frictionConeEdges(const Vec3& n, double mu, int edges) {
  if (edges < 1) throw std::invalid_argument("frictionConeEdges: edges must be >= 1");
  if (!(mu >= 0)) throw std::invalid_argument("frictionConeEdges: mu must be >= 0");
  const auto [t1, t2] = frictionTangents(n);
  std::vector<Vec3> out;
  out.reserve(edges);
  for (int k = 0; k < edges; ++k) {
    const double a = 2 * kPi * k / edges;
    out.push_back(n + mu * (std::cos(a) * t1 + std::sin(a) * t2));
  }
  return out;
}

}  // namespace graspsim

// Linearised Coulomb friction cones, exactly as docs/quality.md defines them: the tangent basis
// rule (from the world axis least aligned with the normal) and the m edge forces.
#pragma once

#include <utility>
#include <vector>

#include "core/common/math.h"

namespace graspsim {

// Tangents (t1, t2) of a unit normal n: t1 = normalise(n × e) with e the world axis of smallest
// |n_k| (lowest index on ties), t2 = n × t1. (n, t1, t2) is right-handed and orthonormal.
std::pair<Vec3, Vec3> frictionTangents(const Vec3& n);

// The m edges f_k = n + mu (cos(2πk/m) t1 + sin(2πk/m) t2), k = 0…m−1, of the cone around the unit
// normal n (pointing into the object). With mu = 0 all edges equal n. Requires m >= 1, mu >= 0.
std::vector<Vec3> frictionConeEdges(const Vec3& n, double mu, int edges);

}  // namespace graspsim

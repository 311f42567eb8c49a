// Computations of the Ferrari–Canny ε that share nothing with the library (no Qhull, no merging),
// to check it against: brute-force facet enumeration for small sets, the support function
// minimised over directions for any set, and the Hausdorff distance that bounds how far ε can move
// when a wrench set is perturbed.
#pragma once

#include <random>

#include "core/common/math.h"

namespace graspsim {

// Signed distance from the origin to the boundary of conv(W) (6 × n) by enumerating every
// 6-subset of the points: each affinely independent subset whose hyperplane has all points on one
// side is a facet plane; ε is the smallest signed distance of the origin to those planes.
// C(n, 6) subsets: for n up to ~32.
double bruteForceEpsilon(const MatX& W);

// Support function h(u) = max_k u·w_k; for a hull containing the origin, ε = min over unit u of h.
double support(const MatX& W, const VecX& u);

// min over unit u of h(u): `samples` random directions, the best `refined` of them improved by
// random local search with a shrinking step (h is piecewise linear, so random directions still
// descend along its ridges). Every h(u) is an upper bound of ε, so the result is too.
double supportFunctionEpsilon(const MatX& W, std::mt19937& rng, int samples = 20000, int refined = 30);

// Hausdorff distance between the column sets of A and B: |ε(A) − ε(B)| never exceeds it, because
// the support functions differ by at most that much in every direction.
double hausdorffDistance(const MatX& A, const MatX& B);

}  // namespace graspsim

// Grasp quality in the grasp wrench space (docs/quality.md): primitive wrenches of linearised
// friction cones, force closure, the Ferrari–Canny L1 measure ε, the force and torque measures f
// and t, and the 6D hull volume. Never throws on a geometric degeneracy (0, 1 or duplicate
// contacts, mu = 0, flat wrench sets): those are answers, reported through `note`.
#pragma once

#include <string>
#include <vector>

#include "core/common/math.h"
#include "grasp/quality/wrench_hull.h"

namespace graspsim {

// One hand–object contact, in any common frame (the world, usually).
struct GraspContact {
  Vec3 p = Vec3::Zero();  // contact point [m]
  Vec3 n = Vec3::UnitZ(); // unit normal pointing INTO the object (normalised if slightly off)
  double mu = 0;          // Coulomb friction coefficient of the material pair, >= 0
};

struct QualityOptions {
  int edges = 8;   // friction cone edges m, 3…64
  double rho = 0;  // torque scale ρ [m], > 0: docs say the object's largest distance from its COM
                   // to its surface (torqueScale() in grasp/quality/torque_scale.h)
  // Primitive wrenches closer than this × the largest wrench norm count as one (0…0.01); each
  // measure then moves by at most that distance (docs/quality.md, "Near-duplicates").
  double merge_tolerance = kDefaultMergeTolerance;
};

struct GraspQuality {
  bool force_closure = false;  // origin strictly inside the 6D hull of the primitive wrenches
  // Signed distance from the origin to the 6D hull's boundary: > 0 with force closure; otherwise
  // −(distance from the origin to the hull), i.e. 0 when the origin lies on the boundary or in a
  // flat hull, negative when it lies outside.
  double epsilon = 0;
  double f = 0;       // origin's distance to the boundary of the 3D hull of the force parts (0 if not inside)
  double t = 0;       // same for the torque parts (torque / ρ)
  double volume = 0;  // 6D volume of the wrench hull (0 when the wrenches do not span 6D)
  int wrenches = 0;   // number of primitive wrenches (contacts × edges)
  int rank = 0;       // dimension spanned by the wrench set (6 needed for force closure)
  std::string note;   // why there is no force closure, in words; empty with force closure
};

// The 6 × (contacts·edges) primitive wrenches [f ; (p − c) × f / ρ], contact-major, edge k minor.
MatX primitiveWrenches(const std::vector<GraspContact>& contacts, const Vec3& com, const QualityOptions& options);

// Everything above for one contact set; com = object centre of mass in the contacts' frame.
// Throws std::invalid_argument naming the field for non-finite values, a zero normal, mu < 0,
// edges outside 3…64, rho <= 0 or merge_tolerance outside 0…0.01.
GraspQuality evaluateGrasp(const std::vector<GraspContact>& contacts, const Vec3& com, const QualityOptions& options);

}  // namespace graspsim

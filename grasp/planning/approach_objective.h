// The 2D approach objective f2D of docs/method.md Step 1.5, evaluated on the cross-section of the
// bounding volume at the touch height.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "grasp/planning/contour.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

// Default weights favour orthogonality over the unit-direction net force. With unit d_i no grip
// whose three fingers all push along a box's face normals has E_F < 1 (three axis-aligned unit
// vectors never cancel), and E_orth grows only with the 4th power of a finger's angular error
// while E_F falls with its square near phi = 0: the optimum sits at delta = sqrt(2 w_F / w_orth).
// Near phi = pi/2 E_F even falls linearly (delta = (0.4 w_F / w_orth)^(1/3)), so w_F / w_orth =
// 1e-4 keeps boxes within ~2 degrees of orthogonal; on round objects the centric grip has
// E_orth = E_F = 0 and still wins. docs/approach-objective.md has the derivation.
struct ObjectiveWeights {
  double orth = 10.0, force = 0.001, torque = 1.0, simultaneous = 1.0;
};

struct FingerTouch {
  Vec2 open_point, direction;  // the finger's path
  Vec2 point;                  // p_i: first hit on the boundary
  Vec2 normal;                 // n_i: outward unit normal there
  double travel = 0;           // s_i [m]
};

struct ApproachTerms {
  double orth = 0, force = 0, torque = 0, simultaneous = 0;  // E_orth, E_F, E_T, E_S
  double torque_signed = 0;  // sum (p_i - c) x d_i / rho, before squaring
  double f2d = 0;
};

struct ObjectiveResult {
  bool valid = false;
  std::string invalid_reason;  // "finger 2 misses the boundary", ...
  std::vector<FingerTouch> touches;
  ApproachTerms terms;
};

// f2D for fingers moving along `paths` against the cross-section `section` whose centroid is c and
// rho = sqrt(area / pi). A path whose open point is inside the section, or that misses it, makes
// the candidate invalid.
ObjectiveResult evaluateApproach(const Contour2D& section, const std::vector<FingerPath>& paths,
                                 const ObjectiveWeights& w);

}  // namespace graspsim

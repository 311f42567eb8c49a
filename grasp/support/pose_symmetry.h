// Whether two resting poses of one object are the same pose up to its symmetry: the object's hull
// in one maps onto its hull in the other by a rotation about the vertical axis plus a translation
// (docs/support-poses.md, "Distinct modes"). A cube on any of its sides is one pose; a can
// standing and upside down are two, unless its top and bottom are alike.
#pragma once

#include <vector>

#include "core/common/math.h"

namespace graspsim {

// `hull_B`: the hull's vertices in the body frame; `com_B` its centre of mass. Poses A and B put
// the body on the table (lowest point at z = 0). Equal when, after moving each pose's COM onto the
// vertical axis, some yaw maps every vertex of A within `tol` [m] of a vertex of B, one to one.
bool samePoseUpToYaw(const std::vector<Vec3>& hull_B, const Vec3& com_B, const Pose& A, const Pose& B, double tol);

}  // namespace graspsim

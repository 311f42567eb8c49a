// The region an unknown object must lie in, from its 2D blob and the height limits (docs/method.md,
// Step 1.3): (a) the contour extruded from the table to zmax, or (b) the camera's view cone
// through the contour, cut at zmax. Its cross-section at height h is the contour scaled towards
// the camera's nadir by the factor 1 - h / camera height, so it leans towards the optical axis and
// differs from the prism most for objects far off that axis.
#pragma once

#include <string>
#include <vector>

#include "core/common/math.h"
#include "core/scene/geometry.h"
#include "grasp/planning/contour.h"

namespace graspsim {

enum class BoundingVolumeKind { Prism, ViewCone };

struct BoundingVolume {
  BoundingVolumeKind kind = BoundingVolumeKind::Prism;
  Contour2D contour;         // at the table (z = 0), counter-clockwise [m]
  double zmax = 0.2;         // [m] top of the volume
  Vec3 camera_W = Vec3(0, 0, 1);  // camera centre (view cone only)

  // The horizontal cross-section at height z in [0, zmax].
  Contour2D crossSection(double z) const;
  // Convex solid pieces (closed meshes) whose union is the volume: one per piece of the
  // (simplified) contour's convex partition, for exact collision checks.
  std::vector<TriMesh> convexPieces() const;
  // A closed mesh of the whole volume (for drawing and reports).
  TriMesh mesh() const;

 private:
  Contour2D sectionOf(const Contour2D& base, double z) const;
  Contour2D topOf(const Contour2D& base) const;
};

const char* boundingVolumeKindName(BoundingVolumeKind kind);

}  // namespace graspsim

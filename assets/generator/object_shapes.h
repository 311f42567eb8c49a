// Mesh primitives for the bundled object database: lathe, sweep, sphere, boxes.
// Every function returns one closed, consistently oriented (counter-clockwise seen from outside)
// triangle mesh whose vertices are shared by index, so a consumer's topology check sees no seams.
#pragma once

#include <functional>
#include <vector>

#include "core/common/math.h"
#include "core/mesh/tri_mesh.h"

namespace graspsim::objectgen {

using Vec2 = Eigen::Vector2d;

// A closed loop of points, counter-clockwise seen from ahead (looking back along the direction in
// which successive rings are stacked). Lathe, sweep and sphere all reduce to a stack of rings.
using Ring = std::vector<Vec3>;

// Surface through the rings in order, closed at each end by a fan to a single vertex: a pole
// (tip of a cone or sphere) or the centre of a flat cap. All rings must have the same size >= 3.
TriMesh loft(const Vec3& start_pole, const std::vector<Ring>& rings, const Vec3& end_pole);

// A lathe profile in the (r, z) half-plane, built from straight and curved pieces. It runs from
// the axis (r = 0) to the axis; walking along it, the solid lies on the left, so a profile that
// goes out along the bottom, up the outside and back in over the top bounds a solid, and one that
// continues down an inner wall bounds a vessel with a cavity.
class Profile {
 public:
  Profile(double r, double z) { points_.push_back({r, z}); }
  Profile& to(double r, double z);  // straight segment; a repeated point is dropped
  // Points on the circle around (cr, cz), from angle deg0 to deg1 (degrees, measured from +r
  // towards +z), in `steps` segments; for fillets, lips and domes.
  Profile& arc(double cr, double cz, double radius, double deg0, double deg1, int steps);
  // S-shaped blend to (r, z): r follows a half cosine in z so the curve leaves and arrives
  // vertically, like a bottle shoulder.
  Profile& ease(double r, double z, int steps);
  const std::vector<Vec2>& points() const { return points_; }

 private:
  std::vector<Vec2> points_;
};

// Surface of revolution of the profile about z, with `segments` divisions around.
TriMesh lathe(const Profile& profile, int segments);

// Sphere about the origin; `stacks` divisions from pole to pole, `segments` around.
TriMesh uvSphere(double radius, int stacks, int segments);

// Axis-aligned box centred on the origin with full edge lengths `size`.
TriMesh box(const Vec3& size);
// The same box with every edge cut by a 45-degree chamfer of width `bevel` (> 0) on each face.
TriMesh chamferedBox(const Vec3& size, double bevel);

// A cross-section swept along a centreline. At each station s the section is drawn in the plane
// spanned by the path's normal and binormal; (t, n, b) is right-handed, b is binormal_hint made
// perpendicular to the tangent t, and n = b x t. Both ends get flat caps.
struct SweepSpec {
  std::function<Vec3(double s)> path;                    // centreline, s in [0, 1]
  Vec3 binormal_hint = Vec3::UnitZ();                    // must never be parallel to the tangent
  std::function<Vec2(double s, double theta)> section;  // offset along (n, b) at angle theta
  std::vector<double> stations;                          // increasing, from 0 to 1
  int segments = 32;                                     // points around each section
};
TriMesh sweep(const SweepSpec& spec);

// n + 1 evenly spaced stations from 0 to 1.
std::vector<double> uniformStations(int n);

}  // namespace graspsim::objectgen

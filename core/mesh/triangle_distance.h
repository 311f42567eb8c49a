// Exact distances between points, segments and triangles in 3D (Ericson, Real-Time Collision
// Detection, 5.1.5 and 5.1.9), and where a ray hits a triangle (Möller-Trumbore): for ray sensors
// and for checking what a collider reports against the geometry itself.
#pragma once

#include "core/common/math.h"

namespace graspsim {

// The point of triangle abc closest to p (a, b or c when the triangle is degenerate to a point).
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

// The ray parameter t >= 0 at which o + t d hits triangle abc (either side), or +infinity.
double rayTriangleHit(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c);

// The shortest distance [m] between segments p0-p1 and q0-q1 (either may be a single point).
double segmentSegmentDistance(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

// The shortest distance [m] between segment p0-p1 and triangle abc: 0 when the segment crosses or
// touches the triangle.
double segmentTriangleDistance(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace graspsim

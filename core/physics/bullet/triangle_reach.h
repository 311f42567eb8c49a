// Private to core/physics/bullet: whether a mesh triangle is provably too far from a primitive
// (sphere, capsule, box, cylinder) to give it a contact, tested in a few dozen flops.
//
// Bullet collides a primitive with a triangle mesh by running GJK on every triangle whose box
// overlaps the primitive's box (and that its plane test does not reject). On a curved mesh, a
// finger capsule's box holds a hundred triangles or more, nearly all of them millimetres away
// from it; GJK on them is most of a Bullet grasp's time. A triangle lies inside the sphere around
// its centroid c through its farthest vertex (radius rho), so its distance to the primitive is at
// least dist(c, primitive) - rho. When that bound is beyond the contact reach, GJK would find no
// contact either, and the triangle can be left out without changing anything Bullet reports.
// Triangles the sphere keeps get a second, sharper test where one is cheap: a capsule's exact
// segment-to-triangle distance, and for a box the gap between the triangle's and the box's
// extents along each box axis (a separating axis: never more than the true distance). On a soda
// can grasp the sphere test keeps 1 in 5 of the capsules' triangles and 2 in 3 of the boxes',
// the second test rejects 87 % and 52 % of those.
#pragma once

#include "core/common/math.h"

namespace graspsim::bullet_detail {

// The sphere around a triangle's centroid through its farthest vertex.
struct TriangleSphere {
  Vec3 centre = Vec3::Zero();  // [m]
  double radius = 0;           // [m]
  static TriangleSphere of(const Vec3& a, const Vec3& b, const Vec3& c);
};

class TriangleReach {
 public:
  enum class Kind { None, Sphere, Capsule, Box, Cylinder };

  // A reach that never rules a triangle out (shapes it does not know).
  TriangleReach() = default;
  // `X_MP`: the primitive's frame in the mesh's frame. The primitive is centred on its frame's
  // origin with its axis (capsule, cylinder) along the frame's axis `axis` (0, 1 or 2); sizes [m]:
  //   sphere: radius; capsule: radius and half the length of its axis segment;
  //   box: half extents; cylinder: radius and half length.
  // `reach` [m]: how far from the primitive a triangle may still give a contact.
  static TriangleReach sphere(const Pose& X_MP, double radius, double reach);
  static TriangleReach capsule(const Pose& X_MP, int axis, double radius, double half_segment, double reach);
  static TriangleReach box(const Pose& X_MP, const Vec3& half_extents, double reach);
  static TriangleReach cylinder(const Pose& X_MP, int axis, double radius, double half_length, double reach);

  Kind kind() const { return kind_; }
  // True only when every point of triangle abc (mesh frame) is farther than the reach from the
  // primitive; false whenever that cannot be shown this cheaply.
  bool outOfReach(const Vec3& a, const Vec3& b, const Vec3& c) const {
    return outOfReach(TriangleSphere::of(a, b, c), a, b, c);
  }
  // The same with the triangle's sphere computed beforehand (meshes keep theirs).
  bool outOfReach(const TriangleSphere& sphere, const Vec3& a, const Vec3& b, const Vec3& c) const;

 private:
  TriangleReach(Kind kind, const Pose& X_MP, double reach);
  double distanceToPrimitive(const Vec3& p) const;  // p in the mesh frame [m]
  // The second test, on a triangle the sphere test kept.
  bool sharplyOutOfReach(const Vec3& a, const Vec3& b, const Vec3& c) const;

  Kind kind_ = Kind::None;
  Pose X_PM_ = Pose::Identity();  // mesh frame -> primitive frame
  Vec3 centre_ = Vec3::Zero();    // sphere centre, capsule segment start (mesh frame)
  Vec3 segment_ = Vec3::Zero();   // capsule segment, start to end (mesh frame)
  Vec3 half_ = Vec3::Zero();      // box half extents
  int axis_ = 2;                  // cylinder axis in the primitive frame
  double radius_ = 0;             // sphere, capsule, cylinder [m]
  double half_length_ = 0;        // cylinder [m]
  double reach_ = 0;              // [m]
};

}  // namespace graspsim::bullet_detail

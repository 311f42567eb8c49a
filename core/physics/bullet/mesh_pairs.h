// Private to core/physics/bullet: a primitive (sphere, capsule, box, cylinder) against a triangle
// mesh (btBvhTriangleMeshShape). Bullet's own convex-concave algorithm, step for step, except that
// triangles TriangleReach proves out of contact reach are left out before Bullet's per-triangle
// GJK (triangle_reach.h says why that changes nothing Bullet reports). Registered for these pairs
// by the engine; other convex shapes keep Bullet's algorithm.
#pragma once

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/CollisionDispatch/btConvexConcaveCollisionAlgorithm.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>

#include "core/physics/bullet/triangle_reach.h"

namespace graspsim::bullet_detail {

// Safety added to the contact reach [m]: GJK's distances are never below the true distance by
// more than rounding (its simplex lies inside the shapes' difference), far less than this.
constexpr double kReachTolerance = 1e-6;

// The reach test for `convex` (a child shape) against `mesh`, from their wrappers' transforms;
// a reach that rules nothing out for shapes it does not know.
TriangleReach triangleReach(const btCollisionObjectWrapper& convex, const btCollisionObjectWrapper& mesh,
                            double reach);

// Bullet's per-triangle callback, with triangles out of reach skipped.
class ReachingTriangleCallback : public btConvexTriangleCallback {
 public:
  using btConvexTriangleCallback::btConvexTriangleCallback;
  // `spheres`: the mesh's triangle spheres by triangle index (its one part), or null.
  void setReach(const TriangleReach& reach, const TriangleSphere* spheres) {
    reach_ = reach;
    spheres_ = spheres;
  }
  void processTriangle(btVector3* triangle, int part_id, int triangle_index) override;

 private:
  TriangleReach reach_;
  const TriangleSphere* spheres_ = nullptr;
};

// A triangle mesh shape's spheres, kept as its user pointer (ShapeStore sets it), or null.
inline const TriangleSphere* triangleSpheres(const btCollisionShape& mesh) {
  return static_cast<const TriangleSphere*>(mesh.getUserPointer());
}

class PrimitiveMeshAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  PrimitiveMeshAlgorithm(const btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0,
                         const btCollisionObjectWrapper* body1, bool swapped);
  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& info, btManifoldResult* result) override;
  // Continuous collision is not used (discrete dispatch only): no time of impact.
  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;
  }
  void getAllContactManifolds(btManifoldArray& manifolds) override;

  struct CreateFunc : public btCollisionAlgorithmCreateFunc {
    explicit CreateFunc(bool swapped_pair) { m_swapped = swapped_pair; }
    btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& ci,
                                                   const btCollisionObjectWrapper* body0,
                                                   const btCollisionObjectWrapper* body1) override;
  };

 private:
  ReachingTriangleCallback triangles_;
  bool swapped_;  // body0 is the mesh
};

}  // namespace graspsim::bullet_detail

#include "core/physics/bullet/mesh_pairs.h"

#include <new>

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConcaveShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include "core/physics/bullet/bullet_convert.h"

namespace graspsim::bullet_detail {

TriangleReach triangleReach(const btCollisionObjectWrapper& convex, const btCollisionObjectWrapper& mesh, double reach) {
  const Pose X_MP = toEigen(mesh.getWorldTransform().inverse() * convex.getWorldTransform());
  const btCollisionShape* shape = convex.getCollisionShape();
  switch (shape->getShapeType()) {
    case SPHERE_SHAPE_PROXYTYPE:
      return TriangleReach::sphere(X_MP, static_cast<const btSphereShape*>(shape)->getRadius(), reach);
    case CAPSULE_SHAPE_PROXYTYPE: {
      const auto* capsule = static_cast<const btCapsuleShape*>(shape);
      return TriangleReach::capsule(X_MP, capsule->getUpAxis(), capsule->getRadius(), capsule->getHalfHeight(), reach);
    }
    case BOX_SHAPE_PROXYTYPE:
      // The full box: Bullet's rounded one (margin kept inside) lies within it.
      return TriangleReach::box(X_MP, toEigen(static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin()), reach);
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto* cylinder = static_cast<const btCylinderShape*>(shape);
      const int axis = cylinder->getUpAxis();
      return TriangleReach::cylinder(X_MP, axis, cylinder->getRadius(), cylinder->getHalfExtentsWithMargin()[axis], reach);
    }
    default:
      return {};
  }
}

void ReachingTriangleCallback::processTriangle(btVector3* triangle, int part_id, int triangle_index) {
  const Vec3 a = toEigen(triangle[0]), b = toEigen(triangle[1]), c = toEigen(triangle[2]);
  const TriangleSphere sphere = spheres_ != nullptr && part_id == 0 ? spheres_[triangle_index] : TriangleSphere::of(a, b, c);
  if (reach_.outOfReach(sphere, a, b, c)) return;
  btConvexTriangleCallback::processTriangle(triangle, part_id, triangle_index);
}

PrimitiveMeshAlgorithm::PrimitiveMeshAlgorithm(const btCollisionAlgorithmConstructionInfo& ci,
                                               const btCollisionObjectWrapper* body0,
                                               const btCollisionObjectWrapper* body1, bool swapped)
    : btActivatingCollisionAlgorithm(ci, body0, body1), triangles_(ci.m_dispatcher1, body0, body1, swapped), swapped_(swapped) {}

// As btConvexConcaveCollisionAlgorithm::processCollision (Bullet 3.24) for a triangle mesh, with
// the reach set before the triangles are visited.
void PrimitiveMeshAlgorithm::processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                                              const btDispatcherInfo& info, btManifoldResult* result) {
  const btCollisionObjectWrapper* convex = swapped_ ? body1 : body0;
  const btCollisionObjectWrapper* mesh = swapped_ ? body0 : body1;
  const auto* concave = static_cast<const btConcaveShape*>(mesh->getCollisionShape());
  const btScalar triangle_margin = concave->getMargin();
  btPersistentManifold* manifold = triangles_.m_manifoldPtr;
  result->setPersistentManifold(manifold);
  triangles_.setTimeStepAndCounters(triangle_margin, info, convex, mesh, result);
  manifold->setBodies(convex->getCollisionObject(), mesh->getCollisionObject());
  // A triangle gives a contact only within the manifold's breaking threshold of the primitive's
  // surface (its own margin on top; the closest-point threshold is 0 when stepping).
  const double reach = triangle_margin + manifold->getContactBreakingThreshold() +
                       result->m_closestPointDistanceThreshold + kReachTolerance;
  triangles_.setReach(triangleReach(*convex, *mesh, reach), triangleSpheres(*concave));
  concave->processAllTriangles(&triangles_, triangles_.getAabbMin(), triangles_.getAabbMax());
  result->refreshContactPoints();
  triangles_.clearWrapperData();
}

void PrimitiveMeshAlgorithm::getAllContactManifolds(btManifoldArray& manifolds) {
  if (triangles_.m_manifoldPtr) manifolds.push_back(triangles_.m_manifoldPtr);
}

btCollisionAlgorithm* PrimitiveMeshAlgorithm::CreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& ci, const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1) {
  void* memory = ci.m_dispatcher1->allocateCollisionAlgorithm(sizeof(PrimitiveMeshAlgorithm));
  return new (memory) PrimitiveMeshAlgorithm(ci, body0, body1, m_swapped);
}

}  // namespace graspsim::bullet_detail

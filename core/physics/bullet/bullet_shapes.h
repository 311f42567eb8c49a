// Private to core/physics/bullet: Bullet collision shapes for the geometries of a scene body.
//
// Every body gets one compound (BodyShape) whose child g is the body's geometry g, placed in the
// body's Bullet frame C (the principal-axes centre-of-mass frame for rigid bodies, the body frame
// otherwise). Each child carries its geometry index as its user index, which is how a contact
// point finds the geometry (and so the material) it belongs to.
//
// Geometry is kept exact where Bullet allows it:
//  - box, cylinder: Bullet keeps their collision margin inside the shape, so the surface is exact
//    (edges rounded by the margin);
//  - sphere, capsule: exact (the margin is the radius);
//  - convex meshes (closed, and the volume equals the convex hull's): the hull as a polytope with
//    margin 0 (exact surface, sharp edges), whose support mapping climbs the vertex graph (a few
//    dot products instead of one per vertex);
//  - other (concave) meshes: triangle surfaces, btBvhTriangleMeshShape; on a rigid body that can
//    touch another non-fixed body with a concave mesh, btGImpactMeshShape (Bullet has no
//    BVH-vs-BVH test), whose triangles are thickened by kMeshMargin.
// A rigid body with concave meshes also gets a second compound, `against_fixed`, in which those
// meshes are their convex hulls: it is used for pairs with fixed bodies (the table). An object
// resting on a support surface touches it only at points of its convex hull, so this is exact
// there, and it gives a stable support polygon (Bullet keeps at most 4 points per pair) at a
// fraction of the cost of testing every triangle near the table.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include "core/physics/bullet/triangle_reach.h"
#include "core/scene/model.h"

class btStridingMeshInterface;

namespace graspsim::bullet_detail {

class ConvexPolytopeShape;

// Thickness GImpact gives to mesh triangles [m] (the mesh surface is offset outward by this).
constexpr double kMeshMargin = 1.0e-4;
// Smallest rounding margin of boxes and cylinders [m] (kept inside the shape by Bullet).
constexpr double kMinConvexMargin = 1.0e-4;

// Whether a mesh bounds a convex solid: closed, and its volume equals its convex hull's to
// within a relative tolerance (rounding of the vertex coordinates).
bool isConvexMesh(const TriMesh& mesh, double relative_tolerance = 1e-6);

// How a concave mesh is represented.
enum class ConcaveMesh { TriangleBvh, GImpact };

// The compound of one body. Its contact breaking threshold is the configured contact distance
// (Bullet otherwise derives one from the shape's size and a global default).
class BodyShape : public btCompoundShape {
 public:
  BodyShape(double contact_distance, int num_children) : btCompoundShape(true, num_children), contact_distance_(contact_distance) {}
  btScalar getContactBreakingThreshold(btScalar) const override { return contact_distance_; }

 private:
  double contact_distance_;
};

struct BodyShapes {
  BodyShape* shape = nullptr;          // the body's collision shape
  BodyShape* against_fixed = nullptr;  // used instead against fixed bodies; null: `shape`
};

// Owns every shape of one engine and the mesh arrays the triangle shapes point into.
class ShapeStore {
 public:
  ShapeStore();
  ~ShapeStore();
  ShapeStore(const ShapeStore&) = delete;
  ShapeStore& operator=(const ShapeStore&) = delete;

  bool isConvex(const TriMesh& mesh);  // isConvexMesh, cached per mesh
  // Forgets what the shapes remember between queries (support-mapping starts), so a rebuilt
  // world behaves exactly like a new engine's.
  void resetCaches() const;
  bool hasConcaveMesh(const Body& body);

  // The compounds for `body`, geometries placed at X_CG = X_BC^-1 * X_BG. `margin` rounds the
  // edges of boxes and cylinders; `contact_distance` is the contact breaking threshold.
  BodyShapes makeBodyShapes(const Body& body, const Pose& X_BC, double margin, double contact_distance,
                            ConcaveMesh concave);

 private:
  btCollisionShape* primitive(const Geometry& geometry, double margin);
  btCollisionShape* hull(const TriMesh& mesh);
  btCollisionShape* surface(const TriMesh& mesh, ConcaveMesh kind);
  btStridingMeshInterface* meshArrays(const TriMesh& mesh);
  template <class T>
  T* keep(std::unique_ptr<T> shape);

  struct MeshArrays;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<MeshArrays>> meshes_;
  std::vector<std::vector<TriangleSphere>> triangle_spheres_;  // per triangle-BVH shape (its user pointer)
  std::map<const TriMesh*, bool> convex_;
  std::vector<const ConvexPolytopeShape*> polytopes_;
};

}  // namespace graspsim::bullet_detail

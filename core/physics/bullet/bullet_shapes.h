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
//  - convex meshes (closed, and the volume equals the convex hull's): a btConvexHullShape of the
//    hull shrunk by the margin, so margin + shrunk hull = the mesh (edges rounded);
//  - other meshes: btGImpactMeshShape on rigid bodies, btBvhTriangleMeshShape on fixed and
//    kinematic ones; both are surfaces, and GImpact's triangles are thickened by kMeshMargin.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include <BulletCollision/CollisionShapes/btCompoundShape.h>

#include "core/scene/model.h"

class btStridingMeshInterface;
class btTriangleIndexVertexArray;

namespace graspsim::bullet_detail {

// Thickness GImpact gives to mesh triangles [m] (the mesh surface is offset outward by this).
constexpr double kMeshMargin = 1.0e-4;
// Smallest rounding margin of convex shapes [m] (GJK needs a positive one to stay robust).
constexpr double kMinConvexMargin = 1.0e-4;

// How a mesh geometry is represented.
enum class MeshKind { ConvexHull, GImpact, TriangleBvh };

// Whether a mesh bounds a convex solid: closed, and its volume equals its convex hull's to
// within a relative tolerance (rounding of the vertex coordinates).
bool isConvexMesh(const TriMesh& mesh, double relative_tolerance = 1e-6);

// The representation a mesh gets on a body of the given kind.
MeshKind chooseMeshKind(BodyKind kind, bool convex);

// The compound of one body. Its contact breaking threshold is the configured contact distance
// (Bullet otherwise derives one from the shape's size and a global default).
class BodyShape : public btCompoundShape {
 public:
  explicit BodyShape(double contact_distance, int num_children)
      : btCompoundShape(true, num_children), contact_distance_(contact_distance) {}
  btScalar getContactBreakingThreshold(btScalar) const override { return contact_distance_; }

 private:
  double contact_distance_;
};

// Owns every shape of one engine and the mesh arrays the triangle shapes point into.
class ShapeStore {
 public:
  ShapeStore();
  ~ShapeStore();
  ShapeStore(const ShapeStore&) = delete;
  ShapeStore& operator=(const ShapeStore&) = delete;

  // The compound for `body`, its geometries placed at X_CG = X_BC^-1 * X_BG. `margin` is the
  // rounding margin of convex shapes; `contact_distance` the breaking threshold of contacts.
  BodyShape* makeBodyShape(const Body& body, const Pose& X_BC, double margin, double contact_distance);

 private:
  btCollisionShape* makeChild(const Body& body, const Geometry& geometry, double margin);
  btCollisionShape* makeMeshChild(const Body& body, const TriMesh& mesh, double margin);
  btStridingMeshInterface* addMeshArrays(const TriMesh& mesh);
  template <class T>
  T* keep(std::unique_ptr<T> shape);

  struct MeshArrays;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<MeshArrays>> meshes_;
  std::map<const TriMesh*, bool> convex_;  // isConvexMesh per distinct mesh
};

}  // namespace graspsim::bullet_detail

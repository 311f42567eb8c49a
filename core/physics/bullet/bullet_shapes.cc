#include "core/physics/bullet/bullet_shapes.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btTriangleIndexVertexArray.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include "core/physics/bullet/bullet_convert.h"

namespace graspsim::bullet_detail {

namespace {

// Volume of a hull from btConvexHullComputer: fan-triangulate each face (counter-clockwise seen
// from outside) and sum the signed tetrahedra with the origin.
double hullVolume(const btConvexHullComputer& hull) {
  double six_volume = 0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3& a = hull.vertices[first->getSourceVertex()];
    for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e->getTargetVertex() != first->getSourceVertex();
         e = e->getNextEdgeOfFace()) {
      const btVector3& b = hull.vertices[e->getSourceVertex()];
      const btVector3& c = hull.vertices[e->getTargetVertex()];
      six_volume += a.dot(b.cross(c));
    }
  }
  return six_volume / 6;
}

// A convex shape's rounding margin: the configured one, but never more than a quarter of its
// smallest half-size (Bullet keeps box and cylinder margins inside the shape).
double convexMargin(double margin, double smallest_half_size) {
  return std::min(std::max(margin, kMinConvexMargin), 0.25 * smallest_half_size);
}

}  // namespace

bool isConvexMesh(const TriMesh& mesh, double relative_tolerance) {
  if (mesh.numTriangles() < 4 || !analyzeTopology(mesh).closed()) return false;
  const double volume = solidProperties(mesh).volume;
  if (!(volume > 0)) return false;
  btConvexHullComputer hull;
  if (hull.compute(mesh.vertices[0].data(), static_cast<int>(sizeof(Vec3)), static_cast<int>(mesh.numVertices()), 0, 0) < 0)
    return false;
  const double hull_volume = hullVolume(hull);
  return hull_volume > 0 && volume >= (1 - relative_tolerance) * hull_volume;
}

MeshKind chooseMeshKind(BodyKind kind, bool convex) {
  if (convex) return MeshKind::ConvexHull;
  (void)kind;
  return MeshKind::TriangleBvh;
}

// Mesh data in the layout btTriangleIndexVertexArray points into; never moves once made.
struct ShapeStore::MeshArrays {
  std::vector<btScalar> vertices;
  std::vector<int> indices;
  std::unique_ptr<btTriangleIndexVertexArray> array;
};

ShapeStore::ShapeStore() = default;

// Shapes reference the mesh arrays: destroy them first.
ShapeStore::~ShapeStore() {
  shapes_.clear();
  meshes_.clear();
}

template <class T>
T* ShapeStore::keep(std::unique_ptr<T> shape) {
  T* raw = shape.get();
  shapes_.push_back(std::move(shape));
  return raw;
}

btStridingMeshInterface* ShapeStore::addMeshArrays(const TriMesh& mesh) {
  auto m = std::make_unique<MeshArrays>();
  m->vertices.reserve(3 * mesh.numVertices());
  for (const Vec3& v : mesh.vertices) m->vertices.insert(m->vertices.end(), {v.x(), v.y(), v.z()});
  m->indices.reserve(3 * mesh.numTriangles());
  for (const auto& t : mesh.triangles) m->indices.insert(m->indices.end(), {t[0], t[1], t[2]});
  m->array = std::make_unique<btTriangleIndexVertexArray>(
      static_cast<int>(mesh.numTriangles()), m->indices.data(), static_cast<int>(3 * sizeof(int)),
      static_cast<int>(mesh.numVertices()), m->vertices.data(), static_cast<int>(3 * sizeof(btScalar)));
  btStridingMeshInterface* raw = m->array.get();
  meshes_.push_back(std::move(m));
  return raw;
}

btCollisionShape* ShapeStore::makeMeshChild(const Body& body, const TriMesh& mesh, double margin) {
  auto cached = convex_.find(&mesh);
  if (cached == convex_.end()) cached = convex_.emplace(&mesh, isConvexMesh(mesh)).first;
  switch (chooseMeshKind(body.kind, cached->second)) {
    case MeshKind::ConvexHull: {
      // The hull shrunk by the margin, which Bullet adds back around it.
      btConvexHullComputer hull;
      const double half = 0.5 * (mesh.bounds().sizes().minCoeff());
      const double shrink = hull.compute(mesh.vertices[0].data(), static_cast<int>(sizeof(Vec3)),
                                         static_cast<int>(mesh.numVertices()), convexMargin(margin, half), 0.25);
      GRASPSIM_CHECK(shrink >= 0 && hull.vertices.size() >= 4, "convex hull of a convex mesh");
      auto shape = std::make_unique<btConvexHullShape>(&hull.vertices[0].x(), hull.vertices.size(), sizeof(btVector3));
      shape->setMargin(shrink);
      return keep(std::move(shape));
    }
    case MeshKind::GImpact: {
      auto shape = std::make_unique<btGImpactMeshShape>(addMeshArrays(mesh));
      shape->setMargin(kMeshMargin);
      shape->updateBound();
      return keep(std::move(shape));
    }
    case MeshKind::TriangleBvh:
      return keep(std::make_unique<btBvhTriangleMeshShape>(addMeshArrays(mesh), true, true));
  }
  return nullptr;
}

btCollisionShape* ShapeStore::makeChild(const Body& body, const Geometry& geometry, double margin) {
  if (const auto* box = std::get_if<BoxShape>(&geometry.shape)) {
    const Vec3 half = 0.5 * box->size;
    auto shape = std::make_unique<btBoxShape>(toBt(half));
    shape->setMargin(convexMargin(margin, half.minCoeff()));
    return keep(std::move(shape));
  }
  if (const auto* sphere = std::get_if<SphereShape>(&geometry.shape))
    return keep(std::make_unique<btSphereShape>(sphere->radius));
  if (const auto* cylinder = std::get_if<CylinderShape>(&geometry.shape)) {
    auto shape = std::make_unique<btCylinderShapeZ>(btVector3(cylinder->radius, cylinder->radius, 0.5 * cylinder->length));
    shape->setMargin(convexMargin(margin, std::min(cylinder->radius, 0.5 * cylinder->length)));
    return keep(std::move(shape));
  }
  if (const auto* capsule = std::get_if<CapsuleShape>(&geometry.shape))
    return keep(std::make_unique<btCapsuleShapeZ>(capsule->radius, capsule->length));
  const auto& mesh = std::get<MeshShape>(geometry.shape);
  GRASPSIM_CHECK(mesh.mesh && mesh.mesh->numTriangles() > 0, "mesh geometry '" + geometry.name + "' has triangles");
  return makeMeshChild(body, *mesh.mesh, margin);
}

BodyShape* ShapeStore::makeBodyShape(const Body& body, const Pose& X_BC, double margin, double contact_distance) {
  auto compound = std::make_unique<BodyShape>(contact_distance, static_cast<int>(body.geometries.size()));
  const Pose X_CB = X_BC.inverse();
  for (size_t g = 0; g < body.geometries.size(); ++g) {
    btCollisionShape* child = makeChild(body, body.geometries[g], margin);
    child->setUserIndex(static_cast<int>(g));
    compound->addChildShape(toBt(X_CB * body.geometries[g].X_BG), child);
  }
  return keep(std::move(compound));
}

}  // namespace graspsim::bullet_detail

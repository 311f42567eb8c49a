#include "core/physics/bullet/bullet_shapes.h"

#include <algorithm>
#include <cmath>

#include <BulletCollision/BroadphaseCollision/btBroadphaseProxy.h>
// SmallTilt<btBoxShape> emits btBoxShape's inline virtuals in this file, and GCC 12 then flags
// btBoxShape::getPlane (a btVector4 filled by getPlaneEquation) as possibly uninitialised: a
// false alarm about Bullet's header code, silenced for that header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#pragma GCC diagnostic pop
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexInternalShape.h>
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
         e = e->getNextEdgeOfFace())
      six_volume += a.dot(hull.vertices[e->getSourceVertex()].cross(hull.vertices[e->getTargetVertex()]));
  }
  return six_volume / 6;
}

// A convex shape's rounding margin: the configured one, but never more than a quarter of its
// smallest half-size (Bullet keeps box and cylinder margins inside the shape).
double convexMargin(double margin, double smallest_half_size) {
  return std::min(std::max(margin, kMinConvexMargin), 0.25 * smallest_half_size);
}

// Bullet finds several contact points per convex pair and step by tilting the smaller shape
// (the one with the smaller angular motion disc) by gContactBreakingThreshold / disc radians and
// mapping the point found back. For our centimetre-sized shapes that angle is large (up to its
// 22.5 degree cap), which lands points away from the contact on round shapes and chamfers. The
// pad keeps the order of sizes but brings the tilt down to about 0.02 / 0.4 = 0.05 rad.
constexpr double kMotionDiscPad = 0.4;  // [m]

template <class Shape>
class SmallTilt : public Shape {
 public:
  using Shape::Shape;
  btScalar getAngularMotionDisc() const override { return Shape::getAngularMotionDisc() + kMotionDiscPad; }
};

}  // namespace

// A convex mesh as a polytope with margin 0, so its surface is exactly the mesh's (Bullet's own
// btConvexHullShape adds its margin around the points, and rounds every edge by it, which makes
// boxes rock on their rounded corners). The support mapping climbs the vertex graph from the
// last answer: on a convex polytope a vertex no neighbour of which is further along a direction
// is the furthest of all, so this equals Bullet's linear scan (ties broken the same way every
// time) at a few dot products per query instead of one per vertex. The cache makes queries
// stateful: a shape belongs to one engine (one thread).
class ConvexPolytopeShape : public btConvexInternalAabbCachingShape {
 public:
  explicit ConvexPolytopeShape(const btConvexHullComputer& hull) {
    m_shapeType = CUSTOM_CONVEX_SHAPE_TYPE;
    for (int i = 0; i < hull.vertices.size(); ++i) vertices_.push_back(hull.vertices[i]);
    std::vector<std::vector<int>> neighbours(vertices_.size());
    for (int e = 0; e < hull.edges.size(); ++e)
      neighbours[hull.edges[e].getSourceVertex()].push_back(hull.edges[e].getTargetVertex());
    first_.push_back(0);
    for (const auto& n : neighbours) {
      adjacent_.insert(adjacent_.end(), n.begin(), n.end());
      first_.push_back(static_cast<int>(adjacent_.size()));
    }
    setMargin(0);
    recalcLocalAabb();
    initial_start_ = start_;
  }
  // Back to the state right after construction, so a rebuilt world replays a fresh one.
  void resetCache() const { start_ = initial_start_; }

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override {
    int best = start_;
    btScalar best_dot = vertices_[best].dot(dir);
    for (bool moved = true; moved;) {
      moved = false;
      for (int k = first_[best]; k < first_[best + 1]; ++k) {
        const int v = adjacent_[k];
        const btScalar d = vertices_[v].dot(dir);
        if (d > best_dot) {
          best = v;
          best_dot = d;
          moved = true;
          break;
        }
      }
    }
    start_ = best;
    return vertices_[tieBreak(best, best_dot, dir)];
  }
  btVector3 localGetSupportingVertex(const btVector3& dir) const override {
    return localGetSupportingVertexWithoutMargin(dir);  // margin 0
  }
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* dirs, btVector3* out, int n) const override {
    for (int i = 0; i < n; ++i) out[i] = localGetSupportingVertexWithoutMargin(dirs[i]);
  }
  btScalar getAngularMotionDisc() const override {
    return btConvexInternalAabbCachingShape::getAngularMotionDisc() + kMotionDiscPad;
  }
  void calculateLocalInertia(btScalar mass, btVector3& inertia) const override {
    // Not used (graspsim gives Bullet each body's inertia); the bounding box's, for completeness.
    btVector3 lo, hi;
    getCachedLocalAabb(lo, hi);
    const btVector3 d = hi - lo;
    inertia = btVector3(d.y() * d.y() + d.z() * d.z(), d.x() * d.x() + d.z() * d.z(), d.x() * d.x() + d.y() * d.y()) * (mass / 12);
  }
  int getNumPreferredPenetrationDirections() const override { return 0; }
  void getPreferredPenetrationDirection(int, btVector3&) const override {}
  const char* getName() const override { return "graspsim::ConvexPolytope"; }

 private:
  // Several vertices can be furthest (a face facing `dir` exactly, common for upright objects).
  // GJK needs the same answer for the same direction whatever the climb started from, so take
  // the lowest index among the furthest vertices connected to `best`.
  int tieBreak(int best, btScalar best_dot, const btVector3& dir) const {
    bool tie = false;
    for (int k = first_[best]; k < first_[best + 1] && !tie; ++k) tie = vertices_[adjacent_[k]].dot(dir) == best_dot;
    if (!tie) return best;
    tie_stack_.assign(1, best);
    tie_seen_.assign(vertices_.size(), 0);
    tie_seen_[best] = 1;
    int lowest = best;
    while (!tie_stack_.empty()) {
      const int v = tie_stack_.back();
      tie_stack_.pop_back();
      lowest = std::min(lowest, v);
      for (int k = first_[v]; k < first_[v + 1]; ++k) {
        const int u = adjacent_[k];
        if (!tie_seen_[u] && vertices_[u].dot(dir) == best_dot) {
          tie_seen_[u] = 1;
          tie_stack_.push_back(u);
        }
      }
    }
    return lowest;
  }

  std::vector<btVector3> vertices_;
  std::vector<int> first_, adjacent_;  // neighbours of vertex v: adjacent_[first_[v] .. first_[v+1])
  mutable int start_ = 0;
  int initial_start_ = 0;
  mutable std::vector<int> tie_stack_;
  mutable std::vector<char> tie_seen_;
};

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

void ShapeStore::resetCaches() const {
  for (const ConvexPolytopeShape* p : polytopes_) p->resetCache();
}

bool ShapeStore::isConvex(const TriMesh& mesh) {
  auto it = convex_.find(&mesh);
  if (it == convex_.end()) it = convex_.emplace(&mesh, isConvexMesh(mesh)).first;
  return it->second;
}

bool ShapeStore::hasConcaveMesh(const Body& body) {
  for (const Geometry& g : body.geometries)
    if (const auto* m = std::get_if<MeshShape>(&g.shape); m && !isConvex(*m->mesh)) return true;
  return false;
}

btStridingMeshInterface* ShapeStore::meshArrays(const TriMesh& mesh) {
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

btCollisionShape* ShapeStore::hull(const TriMesh& mesh) {
  btConvexHullComputer hull;
  const double shrink = hull.compute(mesh.vertices[0].data(), static_cast<int>(sizeof(Vec3)),
                                     static_cast<int>(mesh.numVertices()), 0, 0);
  GRASPSIM_CHECK(shrink >= 0 && hull.vertices.size() >= 4, "convex hull of a mesh with volume");
  auto shape = std::make_unique<ConvexPolytopeShape>(hull);
  polytopes_.push_back(shape.get());
  return keep(std::move(shape));
}

btCollisionShape* ShapeStore::surface(const TriMesh& mesh, ConcaveMesh kind) {
  if (kind == ConcaveMesh::GImpact) {
    auto shape = std::make_unique<btGImpactMeshShape>(meshArrays(mesh));
    shape->setMargin(kMeshMargin);
    shape->updateBound();
    return keep(std::move(shape));
  }
  auto shape = std::make_unique<btBvhTriangleMeshShape>(meshArrays(mesh), true, true);
  // Each triangle's bounding sphere, for the primitive-vs-mesh pairs (mesh_pairs.h).
  std::vector<TriangleSphere>& spheres = triangle_spheres_.emplace_back();
  spheres.reserve(mesh.numTriangles());
  for (const auto& t : mesh.triangles)
    spheres.push_back(TriangleSphere::of(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  shape->setUserPointer(spheres.data());
  return keep(std::move(shape));
}

btCollisionShape* ShapeStore::primitive(const Geometry& geometry, double margin) {
  if (const auto* box = std::get_if<BoxShape>(&geometry.shape)) {
    const Vec3 half = 0.5 * box->size;
    auto shape = std::make_unique<SmallTilt<btBoxShape>>(toBt(half));
    shape->setMargin(convexMargin(margin, half.minCoeff()));
    return keep(std::move(shape));
  }
  if (const auto* sphere = std::get_if<SphereShape>(&geometry.shape))
    return keep(std::make_unique<SmallTilt<btSphereShape>>(sphere->radius));
  if (const auto* cylinder = std::get_if<CylinderShape>(&geometry.shape)) {
    auto shape = std::make_unique<SmallTilt<btCylinderShapeZ>>(btVector3(cylinder->radius, cylinder->radius, 0.5 * cylinder->length));
    shape->setMargin(convexMargin(margin, std::min(cylinder->radius, 0.5 * cylinder->length)));
    return keep(std::move(shape));
  }
  const auto& capsule = std::get<CapsuleShape>(geometry.shape);
  return keep(std::make_unique<SmallTilt<btCapsuleShapeZ>>(capsule.radius, capsule.length));
}

BodyShapes ShapeStore::makeBodyShapes(const Body& body, const Pose& X_BC, double margin, double contact_distance,
                                      ConcaveMesh concave) {
  const int n = static_cast<int>(body.geometries.size());
  BodyShapes out;
  out.shape = keep(std::make_unique<BodyShape>(contact_distance, n));
  if (body.kind == BodyKind::Rigid && hasConcaveMesh(body))
    out.against_fixed = keep(std::make_unique<BodyShape>(contact_distance, n));
  const Pose X_CB = X_BC.inverse();
  for (int g = 0; g < n; ++g) {
    const Geometry& geometry = body.geometries[g];
    const btTransform X_CG = toBt(X_CB * geometry.X_BG);
    btCollisionShape* child = nullptr;
    btCollisionShape* child_against_fixed = nullptr;
    if (const auto* m = std::get_if<MeshShape>(&geometry.shape)) {
      GRASPSIM_CHECK(m->mesh && m->mesh->numTriangles() > 0, "mesh geometry '" + geometry.name + "' has triangles");
      // Child shapes are never shared between geometries: each carries its geometry's index.
      if (isConvex(*m->mesh)) {
        child = child_against_fixed = hull(*m->mesh);
      } else {
        child = surface(*m->mesh, concave);
        if (out.against_fixed != nullptr) child_against_fixed = hull(*m->mesh);
      }
    } else {
      child = child_against_fixed = primitive(geometry, margin);
    }
    child->setUserIndex(g);
    out.shape->addChildShape(X_CG, child);
    if (out.against_fixed != nullptr) {
      child_against_fixed->setUserIndex(g);
      out.against_fixed->addChildShape(X_CG, child_against_fixed);
    }
  }
  return out;
}

}  // namespace graspsim::bullet_detail

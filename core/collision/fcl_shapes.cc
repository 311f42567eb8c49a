#include "core/collision/fcl_shapes.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

namespace graspsim::collision_detail {

namespace {

bool positive(double v) { return std::isfinite(v) && v > 0; }

FclGeometryPtr makeBvh(const TriMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.numTriangles());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  return bvh;
}

// FCL's polytope wants faces as [n, i0, ..., in-1, n, ...]; triangles are faces with n = 3, which
// is valid for a convex body even where several triangles share a plane.
FclGeometryPtr makeConvex(const TriMesh& mesh) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(mesh.vertices.begin(), mesh.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * mesh.numTriangles());
  for (const auto& t : mesh.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(mesh.numTriangles()), faces);
}

FclGeometryPtr buildMeshGeometry(const TriMesh& mesh, ExtraMode mode) {
  return mode == ExtraMode::Convex ? makeConvex(mesh) : makeBvh(mesh);
}

// The geometry of every scene mesh still alive in the process, so the several collision worlds a
// trial builds from one scene (placement check, planner, free-space check, ...) build each
// mesh's tree once: FCL's trees of the robot's meshes were 2-3 % of a trial's CPU, built four
// times. An entry holds its mesh weakly and is dropped once the mesh is gone; a new mesh at a
// freed address is told apart by its weak pointer. The build is deterministic, so a shared tree
// is the tree a world would have built itself.
FclGeometryPtr sharedMeshGeometry(const std::shared_ptr<const TriMesh>& mesh, ExtraMode mode) {
  struct Entry {
    std::weak_ptr<const TriMesh> mesh;
    FclGeometryPtr geometry;
  };
  static std::mutex mutex;
  static std::map<std::pair<const TriMesh*, ExtraMode>, Entry> entries;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(mesh.get(), mode);
  if (auto it = entries.find(key); it != entries.end() && it->second.mesh.lock() == mesh) return it->second.geometry;
  for (auto it = entries.begin(); it != entries.end();) it = it->second.mesh.expired() ? entries.erase(it) : std::next(it);
  FclGeometryPtr geometry = buildMeshGeometry(*mesh, mode);
  entries[key] = {mesh, geometry};
  return geometry;
}

}  // namespace

std::string findShapeProblem(const Shape& shape) {
  if (auto* b = std::get_if<BoxShape>(&shape)) {
    if (!(b->size.allFinite() && b->size.minCoeff() > 0)) return "box size must be > 0 in every axis";
  } else if (auto* s = std::get_if<SphereShape>(&shape)) {
    if (!positive(s->radius)) return "sphere radius must be > 0";
  } else if (auto* c = std::get_if<CylinderShape>(&shape)) {
    if (!positive(c->radius) || !positive(c->length)) return "cylinder radius and length must be > 0";
  } else if (auto* c = std::get_if<CapsuleShape>(&shape)) {
    if (!positive(c->radius) || !std::isfinite(c->length) || c->length < 0)
      return "capsule radius must be > 0 and length >= 0";
  } else if (auto* m = std::get_if<MeshShape>(&shape)) {
    if (!m->mesh) return "mesh has no data";
    return findMeshDefect(*m->mesh);
  }
  return {};
}

std::string findConvexProblem(const TriMesh& mesh) {
  if (!analyzeTopology(mesh).closed()) return "a convex volume must be a closed mesh";
  // Tolerance relative to the mesh size, so coplanar triangles of a flat cap pass.
  const double tol = 1e-9 * std::max(1.0, mesh.bounds().diagonal().norm());
  for (const auto& t : mesh.triangles) {
    const Vec3& p0 = mesh.vertices[t[0]];
    const Vec3 n = (mesh.vertices[t[1]] - p0).cross(mesh.vertices[t[2]] - p0);
    if (n.norm() < tol) continue;  // degenerate triangles bound nothing
    const Vec3 u = n.normalized();
    bool front = false, back = false;
    for (const Vec3& v : mesh.vertices) {
      const double h = u.dot(v - p0);
      front = front || h > tol;
      back = back || h < -tol;
    }
    if (front && back) return "mesh is not convex (vertices on both sides of a face's plane)";
  }
  return {};
}

FclGeometryPtr sphereAsCapsule(const Shape& shape) {
  if (auto* s = std::get_if<SphereShape>(&shape)) return std::make_shared<fcl::Capsuled>(s->radius, 0.0);
  return nullptr;
}

FclGeometryPtr FclGeometryCache::make(const Shape& shape, ExtraMode mode, bool remember) {
  if (auto* b = std::get_if<BoxShape>(&shape)) return std::make_shared<fcl::Boxd>(b->size.x(), b->size.y(), b->size.z());
  if (auto* s = std::get_if<SphereShape>(&shape)) return std::make_shared<fcl::Sphered>(s->radius);
  // FCL's cylinder and capsule are centred and along z like ours; its capsule lz is, like our
  // length, the cylindrical part only (checked against analytic distances in the tests).
  if (auto* c = std::get_if<CylinderShape>(&shape)) return std::make_shared<fcl::Cylinderd>(c->radius, c->length);
  if (auto* c = std::get_if<CapsuleShape>(&shape)) return std::make_shared<fcl::Capsuled>(c->radius, c->length);
  const auto& m = std::get<MeshShape>(shape);
  GRASPSIM_CHECK(m.mesh != nullptr, "mesh shape without data");
  if (!remember) return buildMeshGeometry(*m.mesh, mode);
  auto [it, fresh] = meshes_.try_emplace({m.mesh.get(), mode});
  if (fresh) it->second = {m.mesh, sharedMeshGeometry(m.mesh, mode)};
  return it->second.geometry;
}

}  // namespace graspsim::collision_detail

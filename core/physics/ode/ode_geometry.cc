#include "core/physics/ode/ode_geometry.h"

#include <cmath>
#include <limits>
#include <string>

namespace graspsim {

OdeMeshData::OdeMeshData(const TriMesh& mesh) {
  vertices_.reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) vertices_.push_back(v[k]);
  indices_.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) indices_.push_back(static_cast<dTriIndex>(t[k]));
  data_ = dGeomTriMeshDataCreate();
  dGeomTriMeshDataBuildDouble(data_, vertices_.data(), 3 * sizeof(dReal), static_cast<int>(mesh.vertices.size()),
                              indices_.data(), static_cast<int>(indices_.size()), 3 * sizeof(dTriIndex));
  // No dGeomTriMeshDataPreprocess2 concave-edge flags: with them ODE 0.16's capsule collider skips
  // the separating axes of edges it marks concave, and at a concave surface's folds reports
  // triangles a capsule does not touch, or touches by 1 mm, as 10-22 mm deep (measured on CGAL's
  // cow: 390 N out of nowhere; tests/core/physics/test_capsule_mesh_contacts.cc). The flags are
  // only an optimisation of that collider.
}

OdeMeshData::~OdeMeshData() { dGeomTriMeshDataDestroy(data_); }

namespace {

[[noreturn]] void unsupported(const Body& body, const Geometry& geom, const std::string& why) {
  const std::string name = geom.name.empty() ? std::string(shapeName(geom.shape)) : "'" + geom.name + "'";
  throw InputError(geom.loc, "body '" + body.name + "' geometry " + name + ": the ODE engine " + why);
}

bool positive(double v) { return std::isfinite(v) && v > 0; }

dGeomID createMesh(const Body& body, const Geometry& geom, const MeshShape& shape,
                   std::vector<std::unique_ptr<OdeMeshData>>& meshes) {
  if (!shape.mesh || shape.mesh->triangles.empty()) unsupported(body, geom, "needs a mesh with triangles");
  const std::string defect = findMeshDefect(*shape.mesh);
  if (!defect.empty()) unsupported(body, geom, "cannot use this mesh: " + defect);
  constexpr size_t kMaxIndex = static_cast<size_t>(std::numeric_limits<int>::max() / 3);
  if (shape.mesh->vertices.size() > kMaxIndex || shape.mesh->triangles.size() > kMaxIndex)
    unsupported(body, geom, "supports meshes of at most " + std::to_string(kMaxIndex) + " vertices and triangles");
  meshes.push_back(std::make_unique<OdeMeshData>(*shape.mesh));
  const dGeomID g = dCreateTriMesh(nullptr, meshes.back()->id(), nullptr, nullptr, nullptr);
  // Temporal coherence caches contacts across steps keyed on the other geom; off, so a step
  // depends only on the current poses.
  for (int cls : {dSphereClass, dBoxClass, dCapsuleClass, dCylinderClass, dTriMeshClass}) dGeomTriMeshEnableTC(g, cls, 0);
  return g;
}

}  // namespace

dGeomID createOdeGeom(const Body& body, const Geometry& geom, std::vector<std::unique_ptr<OdeMeshData>>& meshes) {
  if (const auto* box = std::get_if<BoxShape>(&geom.shape)) {
    if (!positive(box->size.x()) || !positive(box->size.y()) || !positive(box->size.z()))
      unsupported(body, geom, "needs box sizes > 0");
    return dCreateBox(nullptr, box->size.x(), box->size.y(), box->size.z());
  }
  if (const auto* sphere = std::get_if<SphereShape>(&geom.shape)) {
    if (!positive(sphere->radius)) unsupported(body, geom, "needs a sphere radius > 0");
    return dCreateSphere(nullptr, sphere->radius);
  }
  if (const auto* cyl = std::get_if<CylinderShape>(&geom.shape)) {
    if (!positive(cyl->radius) || !positive(cyl->length)) unsupported(body, geom, "needs cylinder radius and length > 0");
    return dCreateCylinder(nullptr, cyl->radius, cyl->length);
  }
  if (const auto* cap = std::get_if<CapsuleShape>(&geom.shape)) {
    if (!positive(cap->radius) || !std::isfinite(cap->length) || cap->length < 0)
      unsupported(body, geom, "needs capsule radius > 0 and length >= 0");
    return dCreateCapsule(nullptr, cap->radius, cap->length);  // ODE's length excludes the caps, like ours
  }
  return createMesh(body, geom, std::get<MeshShape>(geom.shape), meshes);
}

}  // namespace graspsim

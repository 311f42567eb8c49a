// ODE collision geometry for graspsim shapes. Every shape maps to ODE's native primitive (box,
// sphere, cylinder and capsule are all along the geometry's z in both); meshes become dTriMesh,
// for rigid bodies too, because ODE's box/capsule/cylinder/sphere-vs-trimesh colliders give
// multi-point contacts where its convex-hull collider gives one point per pair.
#pragma once

#include <ode/ode.h>

#include <memory>
#include <vector>

#include "core/scene/model.h"

namespace graspsim {

// The vertex and index arrays a dTriMeshData points into (ODE keeps pointers, not copies), with
// the ODE handle; destroy only after every geom using it.
class OdeMeshData {
 public:
  explicit OdeMeshData(const TriMesh& mesh);
  ~OdeMeshData();
  OdeMeshData(const OdeMeshData&) = delete;
  OdeMeshData& operator=(const OdeMeshData&) = delete;
  dTriMeshDataID id() const { return data_; }

 private:
  std::vector<dReal> vertices_;    // (3 nvertex)
  std::vector<dTriIndex> indices_;  // (3 ntriangle)
  dTriMeshDataID data_ = nullptr;
};

// A new ODE geom for `geom` of `body`, in no space and on no body. Mesh data it needs is appended
// to `meshes`. Throws InputError naming the body and geometry when ODE cannot represent the shape.
dGeomID createOdeGeom(const Body& body, const Geometry& geom, std::vector<std::unique_ptr<OdeMeshData>>& meshes);

}  // namespace graspsim

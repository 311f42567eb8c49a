// Collision and visual shapes, and the mass properties of each.
#pragma once

#include <memory>
#include <string>
#include <variant>

#include "core/common/math.h"
#include "core/mesh/imported_mesh.h"

namespace graspsim {

struct BoxShape {
  Vec3 size = Vec3::Ones();  // full edge lengths [m], centred on the geometry frame
};
struct SphereShape {
  double radius = 0;  // [m]
};
struct CylinderShape {
  double radius = 0;  // [m]
  double length = 0;  // [m] along the geometry frame's z, centred
};
struct CapsuleShape {
  double radius = 0;  // [m]
  double length = 0;  // [m] of the cylindrical part along z, centred; total extent length + 2 radius
};
struct MeshShape {
  std::shared_ptr<const TriMesh> mesh;  // already scaled, in the geometry frame; what collides and is drawn
  std::string source;                   // file it was loaded from (for messages and the viewer)
  // The closed solid whose mass properties the geometry has, when `mesh` is not closed (its closed
  // parts and the convex hull of its open parts; core/io/mesh_import.h); null: `mesh` itself.
  std::shared_ptr<const TriMesh> mass_solid;
  MeshRepairReport repair;              // what the import's repair found and did

  const TriMesh* solid() const { return mass_solid ? mass_solid.get() : mesh.get(); }
};

// A MeshShape of an imported mesh (already scaled and placed).
MeshShape makeMeshShape(ImportedMesh&& imported, const std::string& source);
using Shape = std::variant<BoxShape, SphereShape, CylinderShape, CapsuleShape, MeshShape>;

const char* shapeName(const Shape& shape);  // "box", "sphere", ...

struct Rgba {
  float r = 0.7f, g = 0.7f, b = 0.7f, a = 1.0f;  // each in [0, 1]
};

// Mass properties of a rigid body or shape: inertia about the centre of mass, in the axes of the
// frame the centre of mass is expressed in.
struct MassProperties {
  double mass = 0;                    // [kg]
  Vec3 com = Vec3::Zero();            // [m]
  Mat3 inertia = Mat3::Zero();        // [kg m^2] about com
};

// Volume, centroid and unit-density inertia of a shape in its own frame.
SolidProperties shapeSolidProperties(const Shape& shape);

// Mass properties of a shape of uniform density placed at X_BG, expressed in B.
MassProperties shapeMassProperties(const Shape& shape, double density, const Pose& X_BG);

// Sum of mass properties (parallel-axis theorem); all must be expressed in the same frame.
MassProperties combine(const MassProperties& a, const MassProperties& b);

// Whether an inertia tensor is physical: symmetric, positive definite, triangle inequality.
bool isPhysicalInertia(const Mat3& I, std::string* why = nullptr);

// Axis-aligned bounding box of the shape in its own frame.
Eigen::AlignedBox3d shapeBounds(const Shape& shape);

}  // namespace graspsim

#include "core/scene/geometry.h"

#include <cmath>
#include <sstream>

namespace graspsim {

namespace {
template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;
}  // namespace

const char* shapeName(const Shape& shape) {
  return std::visit(Overloaded{[](const BoxShape&) { return "box"; }, [](const SphereShape&) { return "sphere"; },
                               [](const CylinderShape&) { return "cylinder"; },
                               [](const CapsuleShape&) { return "capsule"; }, [](const MeshShape&) { return "mesh"; }},
                    shape);
}

SolidProperties shapeSolidProperties(const Shape& shape) {
  return std::visit(
      Overloaded{
          [](const BoxShape& b) {
            SolidProperties p;
            const Vec3& s = b.size;
            p.volume = s.prod();
            p.inertia_unit = (p.volume / 12.0) * Vec3(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                                                     s.x() * s.x() + s.y() * s.y())
                                                    .asDiagonal();
            return p;
          },
          [](const SphereShape& s) {
            SolidProperties p;
            const double r = s.radius;
            p.volume = 4.0 / 3.0 * kPi * r * r * r;
            p.inertia_unit = (0.4 * p.volume * r * r) * Mat3::Identity();
            return p;
          },
          [](const CylinderShape& c) {
            SolidProperties p;
            const double r = c.radius, h = c.length;
            p.volume = kPi * r * r * h;
            const double ixx = p.volume * (3 * r * r + h * h) / 12.0;
            p.inertia_unit = Vec3(ixx, ixx, 0.5 * p.volume * r * r).asDiagonal();
            return p;
          },
          [](const CapsuleShape& c) {
            // Cylinder plus two hemispheres whose centres of mass sit 3r/8 beyond the cylinder ends.
            SolidProperties p;
            const double r = c.radius, h = c.length;
            const double v_cyl = kPi * r * r * h, v_hemi = 2.0 / 3.0 * kPi * r * r * r;
            p.volume = v_cyl + 2 * v_hemi;
            const double d = h / 2.0 + 3.0 * r / 8.0;  // hemisphere com distance from centre
            const double i_hemi_axis = 0.4 * v_hemi * r * r;
            const double i_hemi_perp_com = (83.0 / 320.0) * v_hemi * r * r;
            const double ixx = v_cyl * (3 * r * r + h * h) / 12.0 + 2 * (i_hemi_perp_com + v_hemi * d * d);
            const double izz = 0.5 * v_cyl * r * r + 2 * i_hemi_axis;
            p.inertia_unit = Vec3(ixx, ixx, izz).asDiagonal();
            return p;
          },
          [](const MeshShape& m) { return m.solid() ? solidProperties(*m.solid()) : SolidProperties{}; }},
      shape);
}

MeshShape makeMeshShape(ImportedMesh&& imported, const std::string& source) {
  MeshShape shape{std::make_shared<const TriMesh>(std::move(imported.surface)), source, nullptr, imported.repair};
  if (imported.mass_solid) shape.mass_solid = std::make_shared<const TriMesh>(std::move(*imported.mass_solid));
  return shape;
}

MassProperties shapeMassProperties(const Shape& shape, double density, const Pose& X_BG) {
  const SolidProperties sp = shapeSolidProperties(shape);
  MassProperties mp;
  mp.mass = density * sp.volume;
  mp.com = X_BG * sp.centroid;
  const Mat3 R = X_BG.linear();
  mp.inertia = density * R * sp.inertia_unit * R.transpose();
  return mp;
}

MassProperties combine(const MassProperties& a, const MassProperties& b) {
  MassProperties out;
  out.mass = a.mass + b.mass;
  if (out.mass <= 0) return out;
  out.com = (a.mass * a.com + b.mass * b.com) / out.mass;
  auto shift = [&](const MassProperties& m) {
    const Vec3 d = m.com - out.com;
    return Mat3(m.inertia + m.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose()));
  };
  out.inertia = shift(a) + shift(b);
  return out;
}

bool isPhysicalInertia(const Mat3& I, std::string* why) {
  auto fail = [&](const std::string& msg) {
    if (why) *why = msg;
    return false;
  };
  if (!I.allFinite()) return fail("inertia has non-finite entries");
  const double scale = std::max(1e-300, I.cwiseAbs().maxCoeff());
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return fail("inertia is not symmetric");
  Eigen::SelfAdjointEigenSolver<Mat3> eig(I);
  const Vec3 ev = eig.eigenvalues();
  if (ev.minCoeff() <= 0) {
    std::ostringstream out;
    out << "inertia is not positive definite (eigenvalues " << ev.transpose() << ")";
    return fail(out.str());
  }
  const double tol = 1e-9 * ev.maxCoeff();
  if (ev(0) + ev(1) < ev(2) - tol || ev(0) + ev(2) < ev(1) - tol || ev(1) + ev(2) < ev(0) - tol) {
    std::ostringstream out;
    out << "inertia violates the triangle inequality (principal moments " << ev.transpose() << ")";
    return fail(out.str());
  }
  return true;
}

Eigen::AlignedBox3d shapeBounds(const Shape& shape) {
  return std::visit(Overloaded{[](const BoxShape& b) { return Eigen::AlignedBox3d(-b.size / 2, b.size / 2); },
                               [](const SphereShape& s) {
                                 return Eigen::AlignedBox3d(Vec3::Constant(-s.radius), Vec3::Constant(s.radius));
                               },
                               [](const CylinderShape& c) {
                                 const Vec3 e(c.radius, c.radius, c.length / 2);
                                 return Eigen::AlignedBox3d(-e, e);
                               },
                               [](const CapsuleShape& c) {
                                 const Vec3 e(c.radius, c.radius, c.length / 2 + c.radius);
                                 return Eigen::AlignedBox3d(-e, e);
                               },
                               [](const MeshShape& m) { return m.mesh ? m.mesh->bounds() : Eigen::AlignedBox3d(); }},
                    shape);
}

}  // namespace graspsim

// The Bullet backend's primitive-vs-mesh pairs (core/physics/bullet/mesh_pairs.h): the triangles
// they leave out really are out of contact reach, and leaving them out changes nothing: a soda can
// pushed by a capsule, a box, a sphere and a cylinder moves and touches bit for bit as with
// Bullet's own convex-concave algorithm.
#ifdef GRASPSIM_TEST_BULLET_FILES

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

#include "core/physics/bullet/bullet_engine.h"
#include "core/physics/bullet/triangle_reach.h"
#include "tests/core/physics/engine_rig.h"

namespace graspsim {
namespace {

using bullet_detail::TriangleReach;

constexpr double kReach = 0.0012;  // [m] about the trials' (1 mm contact distance and margins)

// The primitives of the test, with distances written out in the primitive's own frame (not the
// reach's code): a point's distance to the solid [m], 0 inside.
struct Primitive {
  TriangleReach::Kind kind;
  double radius = 0;      // sphere, capsule, cylinder
  double half_length = 0; // capsule segment, cylinder
  Vec3 half = Vec3::Zero();  // box
  Pose X_MP = Pose::Identity();

  TriangleReach reach() const {
    switch (kind) {
      case TriangleReach::Kind::Sphere: return TriangleReach::sphere(X_MP, radius, kReach);
      case TriangleReach::Kind::Capsule: return TriangleReach::capsule(X_MP, 2, radius, half_length, kReach);
      case TriangleReach::Kind::Box: return TriangleReach::box(X_MP, half, kReach);
      case TriangleReach::Kind::Cylinder: return TriangleReach::cylinder(X_MP, 2, radius, half_length, kReach);
      case TriangleReach::Kind::None: break;
    }
    return {};
  }
  double distance(const Vec3& p_M) const {
    const Vec3 p = X_MP.inverse() * p_M;
    switch (kind) {
      case TriangleReach::Kind::Sphere: return std::max(0.0, p.norm() - radius);
      case TriangleReach::Kind::Capsule: {
        const Vec3 on_axis(0, 0, std::clamp(p.z(), -half_length, half_length));
        return std::max(0.0, (p - on_axis).norm() - radius);
      }
      case TriangleReach::Kind::Box: {
        const Vec3 nearest = p.cwiseMax(-half).cwiseMin(half);
        return (p - nearest).norm();
      }
      case TriangleReach::Kind::Cylinder: {
        const double r = std::sqrt(p.x() * p.x() + p.y() * p.y());
        const double dr = std::max(0.0, r - radius), dz = std::max(0.0, std::abs(p.z()) - half_length);
        return std::sqrt(dr * dr + dz * dz);
      }
      case TriangleReach::Kind::None: break;
    }
    return 0;
  }
};

// The nearest of a barycentric grid over triangle abc (n steps a side) to the primitive, and how
// far any point of the triangle can be from the grid (so the true distance is within `spacing`).
struct Sampled {
  double nearest;  // [m]
  double spacing;  // [m]
};
Sampled sample(const Primitive& p, const Vec3& a, const Vec3& b, const Vec3& c, int n = 48) {
  double nearest = INFINITY;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j)
      nearest = std::min(nearest, p.distance(a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n)));
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return {nearest, longest / n};
}

double boundingRadius(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 m = (a + b + c) / 3;
  return std::max({(a - m).norm(), (b - m).norm(), (c - m).norm()});
}

std::vector<Primitive> primitives() {
  const Pose X = makePose(Vec3(0.01, -0.02, 0.03), Vec3(0.3, -0.5, 0.9));
  Primitive sphere{TriangleReach::Kind::Sphere};
  sphere.radius = 0.01;
  Primitive capsule{TriangleReach::Kind::Capsule};
  capsule.radius = 0.014, capsule.half_length = 0.043;
  Primitive box{TriangleReach::Kind::Box};
  box.half = Vec3(0.0077, 0.012, 0.024);
  Primitive cylinder{TriangleReach::Kind::Cylinder};
  cylinder.radius = 0.0195, cylinder.half_length = 0.008;
  std::vector<Primitive> all{sphere, capsule, box, cylinder};
  for (Primitive& p : all) p.X_MP = X;
  return all;
}

const char* name(TriangleReach::Kind k) {
  switch (k) {
    case TriangleReach::Kind::Sphere: return "sphere";
    case TriangleReach::Kind::Capsule: return "capsule";
    case TriangleReach::Kind::Box: return "box";
    case TriangleReach::Kind::Cylinder: return "cylinder";
    case TriangleReach::Kind::None: break;
  }
  return "none";
}

// Random triangles around each primitive, from slivers to centimetre ones, from overlapping it to
// 3 cm away: none it rules out has a point within reach; every one farther than the reach plus
// its bounding diameter is ruled out; for capsules (exact distance) every one out of reach is.
TEST(BulletTriangleReach, RulesOutOnlyTrianglesOutOfReach) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1), gap(0, 0.03), size(0.0005, 0.02);
  for (const Primitive& p : primitives()) {
    const TriangleReach reach = p.reach();
    int ruled_out = 0, near_kept = 0;
    for (int t = 0; t < 3000; ++t) {
      const Vec3 dir = Vec3(unit(rng), unit(rng), unit(rng)).normalized();
      const Vec3 centre = p.X_MP * (dir * (0.02 + gap(rng)));
      const double s = size(rng);
      const Vec3 a = centre + s * Vec3(unit(rng), unit(rng), unit(rng));
      const Vec3 b = centre + s * Vec3(unit(rng), unit(rng), unit(rng));
      // Every third triangle a sliver (its third vertex near an edge).
      const Vec3 jitter(unit(rng), unit(rng), unit(rng));
      const Vec3 c = t % 3 == 0 ? Vec3(a + 0.5 * (b - a) + 1e-4 * jitter) : Vec3(centre + s * jitter);
      const Sampled d = sample(p, a, b, c);
      const bool out = reach.outOfReach(a, b, c);
      ruled_out += out;
      if (out) {
        EXPECT_GT(d.nearest, kReach) << name(p.kind) << " triangle " << t << " ruled out with a point "
                                     << d.nearest * 1e3 << " mm from it";
      } else {
        near_kept += d.nearest - d.spacing <= kReach + 2 * boundingRadius(a, b, c);
        EXPECT_LE(d.nearest - d.spacing, kReach + 2 * boundingRadius(a, b, c))
            << name(p.kind) << " triangle " << t << " kept at " << d.nearest * 1e3 << " mm";
        if (p.kind == TriangleReach::Kind::Capsule) {
          EXPECT_LE(d.nearest - d.spacing, kReach) << "capsule triangle " << t << " kept at " << d.nearest * 1e3 << " mm";
        }
      }
    }
    // Most of these triangles are centimetres away; some are within reach.
    EXPECT_GT(ruled_out, 1500) << name(p.kind);
    EXPECT_GT(near_kept, 50) << name(p.kind);
  }
}

// A long sliver alongside a capsule, and a wide triangle over a box face, 3 mm off: their bounding
// spheres reach the primitive, the second test rules them out; 0.5 mm off they are kept.
TEST(BulletTriangleReach, LargeTrianglesBesideCapsulesAndBoxesAreSharplyRuledOut) {
  const Primitive capsule = primitives()[1], box = primitives()[2];
  for (const double off : {0.003, 0.0005}) {
    const double r = capsule.radius + off;
    const Vec3 a = capsule.X_MP * Vec3(r, -0.002, -0.05), b = capsule.X_MP * Vec3(r, 0.002, -0.05),
               c = capsule.X_MP * Vec3(r, 0, 0.05);
    EXPECT_EQ(capsule.reach().outOfReach(a, b, c), off > kReach) << "capsule, " << off * 1e3 << " mm";
    const double z = box.half.z() + off;
    const Vec3 d = box.X_MP * Vec3(-0.03, -0.03, z), e = box.X_MP * Vec3(0.03, -0.03, z), f = box.X_MP * Vec3(0, 0.04, z);
    EXPECT_EQ(box.reach().outOfReach(d, e, f), off > kReach) << "box, " << off * 1e3 << " mm";
  }
}

// A weightless soda can (a concave mesh) and four kinematic probes closing in on it from four
// sides, into it by up to 2 mm: the same states after every step and the same contacts, with and
// without the triangles out of reach left out; and every probe touched the can.
TEST(BulletMeshPairs, SkippingTrianglesOutOfReachChangesNothing) {
  const SceneModelPtr can_only = loadSceneString(test::scene("<include file=\"soda_can.xml\"/>"), "<test>", test::kObjects);
  const Eigen::AlignedBox3d bounds = std::get<MeshShape>(can_only->bodies[0].geometries[0].shape).mesh->bounds();
  const Vec3 c = bounds.center();
  const double R = 0.5 * bounds.sizes().x(), gap = 0.010, speed = 0.04;  // [m], [m/s]: 12 mm in 0.3 s
  char probes[1600];
  std::snprintf(probes, sizeof probes, R"(
    <body name="capsule" kind="kinematic" pos="%.9g %.9g %.9g" rpy="0 0.2 0"><geom type="capsule" radius="0.014" length="0.0865"/></body>
    <body name="box" kind="kinematic" pos="%.9g %.9g %.9g" rpy="0.1 0.05 0.3"><geom type="box" size="0.0153 0.024 0.0476"/></body>
    <body name="sphere" kind="kinematic" pos="%.9g %.9g %.9g"><geom type="sphere" radius="0.01"/></body>
    <body name="cylinder" kind="kinematic" pos="%.9g %.9g %.9g" rpy="1.2 0 0"><geom type="cylinder" radius="0.0195" length="0.0165"/></body>)",
                c.x() + R + 0.014 + gap, c.y(), c.z(), c.x() - R - 0.0077 - gap, c.y(), c.z(), c.x(), c.y() + R + 0.01 + gap,
                c.z() + 0.02, c.x(), c.y() - R - 0.0083 - gap, c.z() - 0.02);
  const SceneModelPtr model =
      loadSceneString(test::scene(std::string(test::kNoGravity) + "<include file=\"soda_can.xml\"/>" + probes), "<test>", test::kObjects);
  PhysicsConfig config;
  config.engine = "bullet";
  config.dt = 0.001;
  test::EngineRig skipping(model, bullet_detail::makeBulletEngine(model, config, {true}));
  test::EngineRig stock(model, bullet_detail::makeBulletEngine(model, config, {false}));
  for (test::EngineRig* rig : {&skipping, &stock}) {
    rig->moveKinematic("capsule", Twist{Vec3(-speed, 0, 0), Vec3::Zero()});
    rig->moveKinematic("box", Twist{Vec3(speed, 0, 0), Vec3::Zero()});
    rig->moveKinematic("sphere", Twist{Vec3(0, -speed, 0), Vec3::Zero()});
    rig->moveKinematic("cylinder", Twist{Vec3(0, speed, 0), Vec3::Zero()});
  }
  const int can = model->body("soda_can");
  std::vector<bool> touched(model->bodies.size(), false);
  for (int step = 0; step < 300; ++step) {
    skipping.step();
    stock.step();
    ASSERT_TRUE(test::identical(skipping.bodies(), stock.bodies())) << "states differ after step " << step;
    const ContactList a = skipping.contacts(), b = stock.contacts();
    ASSERT_EQ(a.size(), b.size()) << "step " << step;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_TRUE(a[i].body_a == b[i].body_a && a[i].body_b == b[i].body_b && a[i].geom_a == b[i].geom_a &&
                  a[i].geom_b == b[i].geom_b && a[i].p_W == b[i].p_W && a[i].n_W == b[i].n_W && a[i].depth == b[i].depth &&
                  a[i].normal_force == b[i].normal_force && a[i].friction_W == b[i].friction_W)
          << "contact " << i << " differs after step " << step;
      if (a[i].body_a == can) touched[a[i].body_b] = true;
      if (a[i].body_b == can) touched[a[i].body_a] = true;
    }
  }
  for (const char* probe : {"capsule", "box", "sphere", "cylinder"})
    EXPECT_TRUE(touched[model->body(probe)]) << probe << " never touched the can";
}

}  // namespace
}  // namespace graspsim

#endif  // GRASPSIM_TEST_BULLET_FILES

// CollisionWorld against analytic truths: distances between primitives, mesh vs primitive
// agreement, penetration depth and normals, filtering, extra geometry, moving bodies, body sets.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/scene/compile.h"
#include "core/scene/spec.h"
#include "core/scene/state.h"

namespace graspsim {
namespace {

constexpr double kTol = 1e-6;  // [m] analytic distances; the shapes here are 0.1-1 m

// A closed convex mesh from triangles in any winding: each is turned to face away from `inside`.
TriMesh orientedAround(std::vector<Vec3> vertices, std::vector<std::array<int, 3>> triangles, const Vec3& inside) {
  TriMesh m;
  m.vertices = std::move(vertices);
  for (auto t : triangles) {
    const Vec3 &p0 = m.vertices[t[0]], &p1 = m.vertices[t[1]], &p2 = m.vertices[t[2]];
    if ((p1 - p0).cross(p2 - p0).dot((p0 + p1 + p2) / 3 - inside) < 0) std::swap(t[1], t[2]);
    m.triangles.push_back(t);
  }
  return m;
}

// 8 vertices, 12 triangles, centred like BoxShape.
std::shared_ptr<const TriMesh> boxMesh(const Vec3& size) {
  std::vector<Vec3> v;
  for (int i = 0; i < 8; ++i)
    v.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(), (i & 4 ? 0.5 : -0.5) * size.z());
  std::vector<std::array<int, 3>> t;
  for (int k = 0; k < 3; ++k) {
    const int u = 1 << ((k + 1) % 3), w = 1 << ((k + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side ? 1 << k : 0;
      t.push_back({base, base + u, base + u + w});
      t.push_back({base, base + u + w, base + w});
    }
  }
  return std::make_shared<TriMesh>(orientedAround(v, t, Vec3::Zero()));
}

// Regular n-gon of circumradius r extruded over z in [z0, z1]: 4n - 4 triangles.
std::shared_ptr<const TriMesh> prismMesh(int n, double r, double z0, double z1) {
  std::vector<Vec3> v;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    v.emplace_back(r * std::cos(a), r * std::sin(a), z0);
    v.emplace_back(r * std::cos(a), r * std::sin(a), z1);
  }
  std::vector<std::array<int, 3>> t;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    t.push_back({2 * i, 2 * j, 2 * j + 1});
    t.push_back({2 * i, 2 * j + 1, 2 * i + 1});
  }
  for (int i = 1; i + 1 < n; ++i) {
    t.push_back({0, 2 * i, 2 * i + 2});
    t.push_back({1, 2 * i + 1, 2 * i + 3});
  }
  return std::make_shared<TriMesh>(orientedAround(v, t, Vec3(0, 0, (z0 + z1) / 2)));
}

Shape sphere(double r) { return SphereShape{r}; }
Shape box(double x, double y, double z) { return BoxShape{Vec3(x, y, z)}; }
Shape capsule(double r, double length) { return CapsuleShape{r, length}; }
Shape cylinder(double r, double length) { return CylinderShape{r, length}; }
Shape mesh(std::shared_ptr<const TriMesh> m) { return MeshShape{std::move(m), "test"}; }

// A body that floats in the world (kinematic: placed by the program, needs no mass).
BodySpec floating(const std::string& name, const Shape& shape, const Pose& X_WB) {
  BodySpec b;
  b.name = name;
  b.kind = BodyKind::Kinematic;
  b.pose = X_WB;
  GeometrySpec g;
  g.shape = shape;
  b.geometries.push_back(g);
  return b;
}

// Scene of one floating body per (shape, pose); body i is "b<i>".
SceneModelPtr sceneOf(const std::vector<std::pair<Shape, Pose>>& items) {
  SceneSpec spec;
  spec.name = "test";
  for (size_t i = 0; i < items.size(); ++i)
    spec.bodies.push_back(floating("b" + std::to_string(i), items[i].first, items[i].second));
  return compileScene(spec);
}

Pose at(double x, double y, double z) { return makePose(Vec3(x, y, z)); }

double pairDistance(const Shape& a, const Pose& X_WA, const Shape& b, const Pose& X_WB) {
  CollisionWorld world(sceneOf({{a, X_WA}, {b, X_WB}}));
  return world.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance;
}

// --- primitive distances -------------------------------------------------------------------------

TEST(CollisionDistance, SphereSphereWithNearestPoints) {
  CollisionWorld world(sceneOf({{sphere(0.1), at(0, 0, 0)}, {sphere(0.2), at(1, 0, 0)}}));
  const DistanceResult d = world.distance(BodySet::ofBody(0), BodySet::ofBody(1));
  ASSERT_TRUE(d.found());
  EXPECT_NEAR(d.distance, 0.7, kTol);
  EXPECT_EQ(d.a.body, 0);
  EXPECT_EQ(d.b.body, 1);
  EXPECT_EQ(d.a.geometry, 0);
  EXPECT_FALSE(d.a.isExtra());
  EXPECT_TRUE(d.p_WA.isApprox(Vec3(0.1, 0, 0), 1e-6)) << d.p_WA.transpose();
  EXPECT_TRUE(d.p_WB.isApprox(Vec3(0.8, 0, 0), 1e-6)) << d.p_WB.transpose();
  // Swapping the sets swaps the points.
  const DistanceResult r = world.distance(BodySet::ofBody(1), BodySet::ofBody(0));
  EXPECT_NEAR(r.distance, 0.7, kTol);
  EXPECT_TRUE(r.p_WA.isApprox(Vec3(0.8, 0, 0), 1e-6));
}

TEST(CollisionDistance, SphereBox) {
  const Shape b = box(0.2, 0.4, 0.6);
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), sphere(0.05), at(0.5, 0, 0)), 0.35, kTol);
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), sphere(0.05), at(0, 0, -0.9)), 0.55, kTol);
  // Nearest feature a corner (0.1, 0.2, 0.3).
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), sphere(0.05), at(0.5, 0.5, 0.5)), std::sqrt(0.29) - 0.05, kTol);
  // Order of the pair does not matter.
  EXPECT_NEAR(pairDistance(sphere(0.05), at(0.5, 0.5, 0.5), b, at(0, 0, 0)), std::sqrt(0.29) - 0.05, kTol);
}

TEST(CollisionDistance, BoxBoxAxisAndDiagonal) {
  const Shape b = box(1, 1, 1);
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), b, at(1.5, 0, 0)), 0.5, kTol);
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), b, at(0, -1.25, 0.2)), 0.25, kTol);  // face-face, offset
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), b, at(1.3, 1.3, 0)), 0.3 * std::sqrt(2.0), kTol);       // edge-edge
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), b, at(1.5, 1.5, 1.5)), 0.5 * std::sqrt(3.0), kTol);     // corner-corner
  // Rotated 45 deg about z: its edge points at the first box; edge at x = 1.5 - sqrt(0.5).
  const Pose X = makePose(Vec3(1.5, 0, 0), Vec3(0, 0, kPi / 4));
  EXPECT_NEAR(pairDistance(b, at(0, 0, 0), b, X), 1.0 - std::sqrt(0.5), kTol);
}

TEST(CollisionDistance, CapsuleCapsuleParallelAndCrossed) {
  const Shape c = capsule(0.05, 0.2);  // total extent along z: 0.3
  // Side by side.
  EXPECT_NEAR(pairDistance(c, at(0, 0, 0), c, at(0.3, 0, 0)), 0.2, kTol);
  // End to end: segments [-0.1, 0.1] and [0.4, 0.6] -> 0.3 apart, minus both radii. This fixes the
  // meaning of length (cylindrical part only).
  EXPECT_NEAR(pairDistance(c, at(0, 0, 0), c, at(0, 0, 0.5)), 0.2, kTol);
  // Parallel and staggered: nearest are the end points (0,0,0.1) and (0.1,0,0.4).
  EXPECT_NEAR(pairDistance(c, at(0, 0, 0), c, at(0.1, 0, 0.5)), std::sqrt(0.01 + 0.09) - 0.1, kTol);
  // Crossed: one along z, one along y (rotated about x), 0.3 apart in x.
  const Shape l = capsule(0.05, 1.0);
  EXPECT_NEAR(pairDistance(l, at(0, 0, 0), l, makePose(Vec3(0.3, 0, 0), Vec3(kPi / 2, 0, 0))), 0.2, kTol);
  // Crossed with an offset along the first one's axis (within its segment): still 0.2.
  EXPECT_NEAR(pairDistance(l, at(0, 0, 0), l, makePose(Vec3(0.3, 0, 0.2), Vec3(kPi / 2, 0, 0))), 0.2, kTol);
}

TEST(CollisionDistance, CylinderSphere) {
  const Shape cyl = cylinder(0.1, 0.4);
  EXPECT_NEAR(pairDistance(cyl, at(0, 0, 0), sphere(0.05), at(0.3, 0, 0)), 0.15, kTol);                 // side
  EXPECT_NEAR(pairDistance(cyl, at(0, 0, 0), sphere(0.05), at(0.2, 0.2, 0)), std::sqrt(0.08) - 0.15, kTol);  // side, diagonal
  EXPECT_NEAR(pairDistance(cyl, at(0, 0, 0), sphere(0.05), at(0, 0, 0.5)), 0.25, kTol);                 // cap
  EXPECT_NEAR(pairDistance(cyl, at(0, 0, 0), sphere(0.05), at(0.3, 0, 0.4)), std::sqrt(0.08) - 0.05, kTol);  // rim
}

// --- meshes ---------------------------------------------------------------------------------------

TEST(CollisionDistance, MeshBoxMatchesPrimitiveBox) {
  const Vec3 size(0.2, 0.4, 0.6);
  const auto m = boxMesh(size);
  ASSERT_EQ(m->numTriangles(), 12u);
  ASSERT_TRUE(analyzeTopology(*m).closed());
  ASSERT_TRUE(analyzeTopology(*m).consistentlyOriented());
  ASSERT_NEAR(solidProperties(*m).volume, size.prod(), 1e-12);

  const Pose X_WM = makePose(Vec3(0.1, -0.2, 0.3), Vec3(0.3, -0.2, 0.5));
  for (const Vec3& p : {Vec3(0.8, 0, 0), Vec3(0.5, 0.5, 0.5), Vec3(-0.3, 0.6, 0.1), Vec3(0, 0, -0.9)}) {
    const Pose X_WS = makePose(p);
    const double truth = pairDistance(BoxShape{size}, X_WM, sphere(0.05), X_WS);
    EXPECT_NEAR(pairDistance(mesh(m), X_WM, sphere(0.05), X_WS), truth, kTol) << p.transpose();
    EXPECT_NEAR(pairDistance(sphere(0.05), X_WS, mesh(m), X_WM), truth, kTol) << p.transpose();
  }
}

TEST(CollisionDistance, MeshNearestPointsAreInWorld) {
  // Mesh body moved away from the origin: the points must follow it (FCL < 0.6 reported some in
  // local frames).
  CollisionWorld world(sceneOf({{mesh(boxMesh(Vec3(1, 1, 1))), at(5, 0, 0)}, {sphere(0.1), at(5, 0, 2)}}));
  const DistanceResult d = world.distance(BodySet::ofBody(1), BodySet::ofBody(0));
  EXPECT_NEAR(d.distance, 1.4, kTol);
  EXPECT_NEAR(d.p_WA.z(), 1.9, 1e-5);
  EXPECT_NEAR(d.p_WB.z(), 0.5, 1e-5);
  EXPECT_NEAR(d.p_WB.x(), 5.0, 0.5 + 1e-9);
}

TEST(CollisionDistance, MaxDistancePrunes) {
  CollisionWorld world(sceneOf({{sphere(0.1), at(0, 0, 0)}, {sphere(0.1), at(1, 0, 0)}}));
  EXPECT_FALSE(world.distance(BodySet::ofBody(0), BodySet::ofBody(1), 0.5).found());
  EXPECT_NEAR(world.distance(BodySet::ofBody(0), BodySet::ofBody(1), 0.9).distance, 0.8, kTol);
  EXPECT_FALSE(world.distance(BodySet{}, BodySet::ofBody(1)).found());
}

// A bound prunes a mesh's tree traversal (the free-space check asks only "nearer than the bound?").
// Nearer pairs must get the unbounded answer bit for bit, and that answer the analytic one.
TEST(CollisionDistance, MaxDistanceOnAMeshKeepsTheExactAnswer) {
  const int sides = 64;
  const double prism_r = 0.04, capsule_r = 0.01;
  const double apothem = prism_r * std::cos(kPi / sides);
  for (const double axis_distance : {0.06, 0.1, 0.3}) {
    const double a = kPi / sides;  // facing the middle of the first side face
    const Pose X_WC = makePose(Vec3(axis_distance * std::cos(a), axis_distance * std::sin(a), 0.05));
    CollisionWorld world(sceneOf({{mesh(prismMesh(sides, prism_r, 0, 0.1)), at(0, 0, 0)}, {capsule(capsule_r, 0.04), X_WC}}));
    const BodySet prism = BodySet::ofBody(0), cap = BodySet::ofBody(1);
    const DistanceResult exact = world.distance(prism, cap);
    ASSERT_TRUE(exact.found());
    EXPECT_NEAR(exact.distance, axis_distance - apothem - capsule_r, kTol) << axis_distance;
    for (const double factor : {1.0, 1.5, 100.0}) {
      const DistanceResult bounded = world.distance(prism, cap, exact.distance * factor);
      ASSERT_TRUE(bounded.found()) << axis_distance << " x" << factor;
      EXPECT_EQ(bounded.distance, exact.distance);
      EXPECT_EQ(bounded.p_WA, exact.p_WA);
      EXPECT_EQ(bounded.p_WB, exact.p_WB);
    }
    EXPECT_FALSE(world.distance(prism, cap, exact.distance * 0.999).found()) << axis_distance;
    EXPECT_FALSE(world.distance(cap, prism, exact.distance * 0.5).found()) << axis_distance;
  }
}

// --- penetration ----------------------------------------------------------------------------------

TEST(CollisionContacts, SphereSpherePenetration) {
  CollisionWorld world(sceneOf({{sphere(0.1), at(0, 0, 0)}, {sphere(0.1), at(0.15, 0, 0)}}));
  const BodySet a = BodySet::ofBody(0), b = BodySet::ofBody(1);
  EXPECT_TRUE(world.inCollision(a, b));
  const auto contacts = world.contacts(a, b);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_NEAR(contacts[0].depth, 0.05, 1e-6);
  EXPECT_TRUE(contacts[0].n_W.isApprox(Vec3(1, 0, 0), 1e-6)) << contacts[0].n_W.transpose();
  EXPECT_NEAR(contacts[0].p_W.x(), 0.075, 0.026);  // between the surfaces
  EXPECT_EQ(contacts[0].a.body, 0);
  EXPECT_EQ(contacts[0].b.body, 1);
  EXPECT_NEAR(world.distance(a, b).distance, -0.05, 1e-6);
  // Reversed sets reverse the normal.
  const auto reversed = world.contacts(b, a);
  ASSERT_EQ(reversed.size(), 1u);
  EXPECT_TRUE(reversed[0].n_W.isApprox(Vec3(-1, 0, 0), 1e-6));
}

// Penetration along +x by 0.02 for every shape pair: normals point from a into b. A surface mesh
// reports one contact per crossed triangle with that triangle's own minimal separation, so for
// meshes only the deepest contact is the solid answer.
TEST(CollisionContacts, NormalsPointFromAToBForEveryShapePair) {
  const auto m = boxMesh(Vec3(0.2, 0.2, 0.2));
  const std::vector<std::pair<std::string, Shape>> shapes = {
      {"box", box(0.2, 0.2, 0.2)}, {"sphere", sphere(0.1)}, {"capsule", capsule(0.1, 0.1)},
      {"cylinder", cylinder(0.1, 0.1)}, {"mesh", mesh(m)}};
  for (const auto& [na, sa] : shapes) {
    for (const auto& [nb, sb] : shapes) {
      if (na == "mesh" && nb == "mesh") continue;  // see MeshMeshContact
      const bool has_mesh = na == "mesh" || nb == "mesh";
      // Both extend 0.1 along +-x from their centres: 0.18 apart means 0.02 deep.
      CollisionWorld world(sceneOf({{sa, at(0, 0, 0)}, {sb, at(0.18, 0.01, 0.005)}}));
      const auto contacts = world.contacts(BodySet::ofBody(0), BodySet::ofBody(1), 16);
      ASSERT_FALSE(contacts.empty()) << na << " vs " << nb;
      const CollisionContact* deepest = &contacts[0];
      for (const auto& c : contacts) {
        EXPECT_NEAR(c.n_W.norm(), 1.0, 1e-6);
        EXPECT_GE(c.depth, 0.0);
        if (!has_mesh) {
          EXPECT_GT(c.n_W.x(), 0.7) << na << " vs " << nb << ": n = " << c.n_W.transpose();
        }
        if (c.depth > deepest->depth) deepest = &c;
      }
      EXPECT_GT(deepest->n_W.x(), 0.7) << na << " vs " << nb << ": n = " << deepest->n_W.transpose();
      EXPECT_NEAR(deepest->depth, 0.02, 2e-3) << na << " vs " << nb;
      const DistanceResult d = world.distance(BodySet::ofBody(0), BodySet::ofBody(1));
      EXPECT_NEAR(d.distance, -0.02, 2e-3) << na << " vs " << nb;
    }
  }
}

// For every pair of shape types, separated and posed away from the origin, the two nearest points
// are |p_WA - p_WB| = distance apart and each lies on its own shape's surface (a tiny probe sphere
// centred there penetrates that shape by its radius).
TEST(CollisionDistance, NearestPointsLieOnTheSurfacesInWorld) {
  const auto m = boxMesh(Vec3(0.2, 0.3, 0.2));
  const std::vector<std::pair<std::string, Shape>> shapes = {
      {"box", box(0.2, 0.3, 0.2)}, {"sphere", sphere(0.1)}, {"capsule", capsule(0.08, 0.15)},
      {"cylinder", cylinder(0.1, 0.2)}, {"mesh", mesh(m)}};
  const Pose X_WA = makePose(Vec3(3, -2, 1), Vec3(0.2, 0.4, -0.3));
  const Pose X_WB = makePose(Vec3(3.45, -1.8, 1.25), Vec3(-0.5, 0.1, 0.7));
  constexpr double r = 1e-3;
  for (const auto& [na, sa] : shapes) {
    for (const auto& [nb, sb] : shapes) {
      CollisionWorld world(sceneOf({{sa, X_WA}, {sb, X_WB}}));
      const DistanceResult d = world.distance(BodySet::ofBody(0), BodySet::ofBody(1));
      ASSERT_GT(d.distance, 0.05) << na << " vs " << nb;
      EXPECT_NEAR((d.p_WA - d.p_WB).norm(), d.distance, 1e-6) << na << " vs " << nb;
      EXPECT_NEAR(pairDistance(sa, X_WA, sphere(r), makePose(d.p_WA)), -r, 2e-5) << na << " vs " << nb << " on a";
      EXPECT_NEAR(pairDistance(sb, X_WB, sphere(r), makePose(d.p_WB)), -r, 2e-5) << na << " vs " << nb << " on b";
    }
  }
}

TEST(CollisionContacts, MeshMeshContact) {
  const auto m = boxMesh(Vec3(0.2, 0.2, 0.2));
  CollisionWorld world(sceneOf({{mesh(m), at(0, 0, 0)}, {mesh(m), at(0.18, 0.05, 0.03)}}));
  EXPECT_TRUE(world.inCollision(BodySet::ofBody(0), BodySet::ofBody(1)));
  // Triangle-pair contacts: each has that pair's own depth and normal, so only some match the
  // solids' answer (+x, 0.02 deep); the rest describe crossing side faces.
  const auto contacts = world.contacts(BodySet::ofBody(0), BodySet::ofBody(1), 50);
  const auto solid_like = std::count_if(contacts.begin(), contacts.end(), [](const CollisionContact& c) {
    return c.n_W.isApprox(Vec3::UnitX(), 1e-6) && std::abs(c.depth - 0.02) < 1e-6;
  });
  EXPECT_GT(solid_like, 0);
  EXPECT_LT(world.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance, 0.0);
}

TEST(CollisionContacts, BoxBoxDepth) {
  CollisionWorld world(sceneOf({{box(1, 1, 1), at(0, 0, 0)}, {box(0.5, 0.5, 0.5), at(0, 0, 0.7)}}));
  const auto contacts = world.contacts(BodySet::ofBody(0), BodySet::ofBody(1), 8);
  ASSERT_FALSE(contacts.empty());
  for (const auto& c : contacts) {
    EXPECT_NEAR(c.depth, 0.05, 1e-6);
    EXPECT_TRUE(c.n_W.isApprox(Vec3(0, 0, 1), 1e-6)) << c.n_W.transpose();
  }
  EXPECT_NEAR(world.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance, -0.05, 1e-6);
}

TEST(CollisionContacts, TouchingIsNotPenetrating) {
  CollisionWorld world(sceneOf({{sphere(0.1), at(0, 0, 0)}, {sphere(0.1), at(0.2 + 1e-9, 0, 0)}}));
  EXPECT_NEAR(world.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance, 0.0, 1e-8);
}

// --- filtering ------------------------------------------------------------------------------------

// base (fixed) -> l1 (revolute) -> l2 (revolute), each a 0.1 x 0.1 x 0.3 box stacked along z with
// overlap at the joints; l2 also bends back over the base when q2 = pi.
SceneModelPtr chainScene() {
  SceneSpec spec;
  spec.name = "chain";
  spec.devices.push_back({"arm", {}});
  auto link = [&](const std::string& name, const std::string& parent, BodyKind kind, const Pose& pose) {
    BodySpec b;
    b.name = name;
    b.kind = kind;
    b.parent = parent;
    b.pose = pose;
    b.device = "arm";
    GeometrySpec g;
    g.shape = box(0.1, 0.1, 0.3);
    g.pose = at(0, 0, 0.15);
    b.geometries.push_back(g);
    if (!parent.empty()) {
      JointSpec j;
      j.name = name + "_j";
      j.axis = Vec3::UnitX();
      j.limits.lower = -4;
      j.limits.upper = 4;
      b.joint = j;
    }
    spec.bodies.push_back(b);
  };
  link("base", "", BodyKind::Fixed, Pose::Identity());
  link("l1", "base", BodyKind::Kinematic, at(0, 0, 0.28));  // overlaps base by 0.02
  link("l2", "l1", BodyKind::Kinematic, at(0, 0, 0.28));    // overlaps l1 by 0.02
  spec.bodies.push_back(floating("table", box(1, 1, 0.1), at(0, 0, -0.04)));  // touches base
  spec.bodies.back().kind = BodyKind::Fixed;
  spec.bodies.push_back(floating("floor", box(2, 2, 0.1), at(0, 0, -0.1)));  // overlaps table
  spec.bodies.back().kind = BodyKind::Fixed;
  return compileScene(spec);
}

TEST(CollisionFilter, AdjacentLinksAndFixedPairsNeverCollide) {
  const auto model = chainScene();
  CollisionWorld world(model);
  const int base = model->body("base"), l1 = model->body("l1"), l2 = model->body("l2");
  const int table = model->body("table"), floor = model->body("floor");
  EXPECT_TRUE(world.isFiltered(base, l1));
  EXPECT_TRUE(world.isFiltered(l2, l1));
  EXPECT_FALSE(world.isFiltered(base, l2));
  EXPECT_TRUE(world.isFiltered(table, floor));  // both fixed
  EXPECT_TRUE(world.isFiltered(table, base));   // both fixed
  EXPECT_TRUE(world.collidingPairs(world.everything()).empty());
  EXPECT_FALSE(world.inCollision(BodySet::ofDevice(*model, "arm"), world.everything()));
  EXPECT_TRUE(world.contacts(BodySet::ofBody(l1), BodySet::ofBody(base)).empty());
  EXPECT_FALSE(world.distance(BodySet::ofBody(l1), BodySet::ofBody(base)).found());

  // Fold l2 back down alongside l1 and base: now l2 hits the base (not adjacent) and the table.
  SimState s = makeInitialState(*model);
  s.q[model->joint("l2_j")] = 3.0;
  forwardKinematics(*model, s);
  world.update(s);
  const auto pairs = world.collidingPairs(world.everything());
  EXPECT_EQ(pairs, (std::vector<std::pair<int, int>>{{std::min(base, l2), std::max(base, l2)}}));
  EXPECT_TRUE(world.inCollision(BodySet::ofBody(l2), BodySet::ofBody(base)));
  EXPECT_FALSE(world.inCollision(BodySet::ofBody(l2), BodySet::ofBody(l1)));

  world.ignorePair(l2, base);
  EXPECT_TRUE(world.isFiltered(base, l2));
  EXPECT_TRUE(world.collidingPairs(world.everything()).empty());
  EXPECT_FALSE(world.inCollision(BodySet::ofBody(l2), BodySet::ofBody(base)));
}

// --- extra geometry -------------------------------------------------------------------------------

TEST(CollisionExtra, ParticipatesMovesAndGoes) {
  CollisionWorld world(sceneOf({{capsule(0.01, 0.04), at(0, 0, 0)}, {sphere(0.05), at(1, 0, 0)}}));
  const BodySet hand = BodySet::ofBody(0);
  const int v = world.addExtraGeometry("volume", mesh(prismMesh(51, 0.05, 0, 0.1)), at(0.2, 0, -0.05));
  EXPECT_TRUE(world.hasExtra(v));
  EXPECT_EQ(world.extraName(v), "volume");
  const BodySet vol = BodySet::ofExtra(v);
  EXPECT_FALSE(world.inCollision(hand, vol));
  // Prism's nearest side faces -x: a flat face between two vertices at the circumradius.
  const double apothem = 0.05 * std::cos(kPi / 51);
  EXPECT_NEAR(world.distance(hand, vol).distance, 0.2 - apothem - 0.01, 1e-6);
  EXPECT_TRUE(world.distance(hand, vol).b.isExtra());
  EXPECT_EQ(world.distance(hand, vol).b.extra, v);

  world.setExtraPose(v, at(0.05, 0, -0.05));
  EXPECT_TRUE(world.inCollision(hand, vol));
  EXPECT_TRUE(world.inCollision(vol, hand));
  // A surface mesh gives one contact per crossed triangle, each with that triangle's own minimal
  // separation (often sideways along a sliver), so only their existence is asserted here.
  const auto contacts = world.contacts(hand, vol, 20);
  ASSERT_FALSE(contacts.empty());
  EXPECT_TRUE(contacts[0].b.isExtra());
  EXPECT_EQ(contacts[0].b.extra, v);
  EXPECT_TRUE(world.everything().hasExtra(v));
  // Extra geometry is not part of self-collision.
  EXPECT_TRUE(world.collidingPairs(world.everything()).empty());

  world.removeExtraGeometry(v);
  EXPECT_FALSE(world.hasExtra(v));
  EXPECT_FALSE(world.inCollision(hand, vol));  // stale ids are ignored
  const int w = world.addExtraGeometry("box", box(0.1, 0.1, 0.1), at(0, 0, 0));
  EXPECT_NE(w, v);
  EXPECT_TRUE(world.inCollision(hand, BodySet::ofExtra(w)));
  world.clearExtra();
  EXPECT_FALSE(world.inCollision(hand, BodySet::ofExtra(w)));
  EXPECT_THROW(world.addExtraGeometry("bad", sphere(-1), at(0, 0, 0)), InputError);
  // A dented box is closed but not convex; an open mesh bounds nothing.
  TriMesh dented = *boxMesh(Vec3(0.2, 0.2, 0.2));
  dented.vertices[7] = Vec3(0.02, 0.02, 0.02);
  EXPECT_NO_THROW(world.addExtraGeometry("dented", mesh(std::make_shared<TriMesh>(dented)), at(0, 0, 0)));
  EXPECT_THROW(world.addExtraGeometry("dented", mesh(std::make_shared<TriMesh>(dented)), at(0, 0, 0), ExtraMode::Convex),
               InputError);
  TriMesh open = *boxMesh(Vec3(0.2, 0.2, 0.2));
  open.triangles.pop_back();
  EXPECT_THROW(world.addExtraGeometry("open", mesh(std::make_shared<TriMesh>(open)), at(0, 0, 0), ExtraMode::Convex),
               InputError);
}

TEST(CollisionExtra, ConvexVolumeIsSolidSurfaceIsNot) {
  CollisionWorld world(sceneOf({{capsule(0.01, 0.02), at(0, 0, 0.05)}}));
  const auto prism = prismMesh(51, 0.05, 0, 0.1);
  const int surface = world.addExtraGeometry("surface", mesh(prism), Pose::Identity(), ExtraMode::Surface);
  const int solid = world.addExtraGeometry("solid", mesh(prism), Pose::Identity(), ExtraMode::Convex);
  const BodySet hand = BodySet::ofBody(0);
  // The capsule is strictly inside the prism.
  EXPECT_FALSE(world.inCollision(hand, BodySet::ofExtra(surface)));
  EXPECT_TRUE(world.inCollision(hand, BodySet::ofExtra(solid)));
  EXPECT_LT(world.distance(hand, BodySet::ofExtra(solid)).distance, 0.0);
  // Outside both, both agree with the analytic distance to the flat side.
  const double apothem = 0.05 * std::cos(kPi / 51);
  const int far_solid = world.addExtraGeometry("far", mesh(prism), at(0.2, 0, 0), ExtraMode::Convex);
  const int far_surface = world.addExtraGeometry("far2", mesh(prism), at(0.2, 0, 0), ExtraMode::Surface);
  EXPECT_NEAR(world.distance(hand, BodySet::ofExtra(far_solid)).distance, 0.2 - apothem - 0.01, 1e-6);
  EXPECT_NEAR(world.distance(hand, BodySet::ofExtra(far_surface)).distance, 0.2 - apothem - 0.01, 1e-6);
}

// The polytope's support search must agree with the triangle soup everywhere outside it (FCL walks
// vertex neighbours on polytopes with many vertices; triangulated flat caps must not trap it).
TEST(CollisionExtra, ConvexAgreesWithSurfaceOutside) {
  const auto prism = prismMesh(51, 0.05, 0, 0.1);
  CollisionWorld world(sceneOf({{sphere(0.004), at(0, 0, 0)}}));
  const BodySet probe = BodySet::ofBody(0);
  const int solid = world.addExtraGeometry("solid", mesh(prism), Pose::Identity(), ExtraMode::Convex);
  const int surface = world.addExtraGeometry("surface", mesh(prism), Pose::Identity(), ExtraMode::Surface);
  const auto model = world.model();
  SimState s = makeInitialState(model);
  int checked = 0;
  for (int i = 0; i < 24; ++i) {
    for (double z : {-0.03, 0.02, 0.05, 0.09, 0.13}) {
      const double a = 0.37 + 2 * kPi * i / 24, r = (i % 3 == 0) ? 0.03 : 0.08;
      if (r < 0.05 && z > 0 && z < 0.1) continue;  // inside
      setFloatingPose(model, s, model.bodies[0].frame, at(r * std::cos(a), r * std::sin(a), z));
      world.update(s);
      const double ds = world.distance(probe, BodySet::ofExtra(solid)).distance;
      const double dm = world.distance(probe, BodySet::ofExtra(surface)).distance;
      EXPECT_NEAR(ds, dm, 1e-6) << "a " << a << " r " << r << " z " << z;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 96);
}

TEST(CollisionExtra, MeshAndConvexAgainstEachOther) {
  // A mesh body against a convex volume and two volumes against each other.
  CollisionWorld world(sceneOf({{mesh(boxMesh(Vec3(0.2, 0.2, 0.2))), at(0, 0, 0)}}));
  const auto cube = boxMesh(Vec3(0.2, 0.2, 0.2));
  const int c1 = world.addExtraGeometry("c1", mesh(cube), at(0.5, 0, 0), ExtraMode::Convex);
  const int c2 = world.addExtraGeometry("c2", mesh(cube), at(0.5, 0.35, 0), ExtraMode::Convex);
  EXPECT_NEAR(world.distance(BodySet::ofBody(0), BodySet::ofExtra(c1)).distance, 0.3, kTol);
  EXPECT_NEAR(world.distance(BodySet::ofExtra(c1), BodySet::ofBody(0)).distance, 0.3, kTol);
  EXPECT_NEAR(world.distance(BodySet::ofExtra(c1), BodySet::ofExtra(c2)).distance, 0.15, kTol);
  world.setExtraPose(c1, at(0.15, 0, 0));
  EXPECT_TRUE(world.inCollision(BodySet::ofBody(0), BodySet::ofExtra(c1)));
  EXPECT_LT(world.distance(BodySet::ofBody(0), BodySet::ofExtra(c1)).distance, 0);
}

// --- moving and body sets -------------------------------------------------------------------------

TEST(CollisionWorldState, UpdateFollowsTheState) {
  const auto model = sceneOf({{sphere(0.1), at(0, 0, 0)}, {box(0.2, 0.2, 0.2), at(1, 0, 0)}});
  CollisionWorld world(model);
  const BodySet a = BodySet::ofBody(0), b = BodySet::ofBody(1);
  EXPECT_NEAR(world.distance(a, b).distance, 0.8, kTol);
  SimState s = makeInitialState(*model);
  setFloatingPose(*model, s, model->bodies[0].frame, at(0.5, 0, 0));  // runs forwardKinematics
  world.update(s);
  EXPECT_NEAR(world.distance(a, b).distance, 0.3, kTol);
  EXPECT_FALSE(world.inCollision(a, b));
  setFloatingPose(*model, s, model->bodies[1].frame, at(0.6, 0, 0));
  world.update(s);
  EXPECT_TRUE(world.inCollision(a, b));

  SimState bad;
  EXPECT_THROW(world.update(bad), std::logic_error);
}

TEST(CollisionWorldState, BodySetsLimitTheQuery) {
  // 0 overlaps 2 only; 1 is 0.3 away from 0; 3 is 0.05 away from 0 but in neither set.
  const auto model = sceneOf({{sphere(0.1), at(0, 0, 0)},
                              {sphere(0.1), at(0.5, 0, 0)},
                              {sphere(0.1), at(0, 0.15, 0)},
                              {sphere(0.1), at(0, 0, -0.25)}});
  CollisionWorld world(model);
  const BodySet a = BodySet::ofBody(0);
  EXPECT_FALSE(world.inCollision(a, BodySet::ofBody(1)));
  EXPECT_TRUE(world.inCollision(a, BodySet::ofBody(2)));
  EXPECT_TRUE(world.contacts(a, BodySet::ofBody(1)).empty());
  EXPECT_NEAR(world.distance(a, BodySet::ofBody(1)).distance, 0.3, kTol);
  EXPECT_NEAR(world.distance(a, BodySet::ofBody(1).addBody(3)).distance, 0.05, kTol);
  EXPECT_EQ(world.distance(a, BodySet::ofBody(1).addBody(3)).b.body, 3);
  EXPECT_LT(world.distance(a, BodySet::allExcept(*model, a)).distance, 0);
  // Self-collision inside a set sees only its members.
  EXPECT_TRUE(world.collidingPairs(BodySet::ofBody(0).addBody(1)).empty());
  EXPECT_EQ(world.collidingPairs(BodySet::all(*model)), (std::vector<std::pair<int, int>>{{0, 2}}));
  // Overlapping sets: each pair once.
  EXPECT_EQ(world.contacts(BodySet::all(*model), BodySet::all(*model)).size(), 1u);
  EXPECT_TRUE(world.contacts(BodySet{}, BodySet::all(*model)).empty());
}

TEST(CollisionWorldState, BodySetHelpers) {
  const auto model = chainScene();
  BodySet arm = BodySet::ofDevice(*model, "arm");
  EXPECT_EQ(arm.bodies.size(), 3u);
  EXPECT_TRUE(arm.hasBody(model->body("l2")));
  BodySet rest = BodySet::allExcept(*model, arm);
  EXPECT_EQ(rest.bodies, (std::vector<int>{model->body("table"), model->body("floor")}));
  rest.add(arm).removeBody(model->body("l1"));
  EXPECT_EQ(rest.bodies.size(), 4u);
  EXPECT_FALSE(rest.hasBody(model->body("l1")));
  EXPECT_THROW(BodySet::ofDevice(*model, "nope"), InputError);
}

TEST(CollisionWorldState, CopiesAreIndependent) {
  const auto model = sceneOf({{mesh(boxMesh(Vec3(0.2, 0.2, 0.2))), at(0, 0, 0)}, {sphere(0.1), at(1, 0, 0)}});
  CollisionWorld world(model);
  world.addExtraGeometry("x", sphere(0.1), at(0, 1, 0));
  CollisionWorld copy = world;
  SimState s = makeInitialState(*model);
  setFloatingPose(*model, s, model->bodies[1].frame, at(0.5, 0, 0));
  copy.update(s);
  EXPECT_NEAR(world.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance, 0.8, kTol);
  EXPECT_NEAR(copy.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance, 0.3, kTol);
  EXPECT_NEAR(copy.distance(BodySet::ofBody(0), BodySet::ofExtra(0)).distance, 0.8, kTol);
  copy.clearExtra();
  EXPECT_TRUE(world.hasExtra(0));
  CollisionWorld moved = std::move(copy);
  EXPECT_NEAR(moved.distance(BodySet::ofBody(0), BodySet::ofBody(1)).distance, 0.3, kTol);
}

// One copy per thread, each moved and queried on its own: answers as if alone.
TEST(CollisionWorldState, OneCopyPerThread) {
  const auto model = sceneOf({{mesh(prismMesh(51, 0.05, 0, 0.1)), at(0, 0, 0)}, {capsule(0.01, 0.04), at(0.5, 0, 0.05)}});
  const CollisionWorld prototype(model);
  std::vector<CollisionWorld> copies(4, prototype);  // copied before the threads start
  std::vector<int> wrong(copies.size(), 0);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < copies.size(); ++t) {
    threads.emplace_back([&, t] {
      SimState s = makeInitialState(*model);
      for (int k = 0; k < 300; ++k) {
        const double x = 0.1 + 0.001 * ((k + 37 * t) % 100);
        s.X_W_floating[1] = at(-x, 0, 0.05);  // the prism's flat side faces -x
        forwardKinematics(*model, s);
        copies[t].update(s);
        const double expected = x - 0.05 * std::cos(kPi / 51) - 0.01;
        if (std::abs(copies[t].distance(BodySet::ofBody(1), BodySet::ofBody(0)).distance - expected) > 1e-6) ++wrong[t];
      }
    });
  }
  for (auto& th : threads) th.join();
  for (int w : wrong) EXPECT_EQ(w, 0);
}

// --- throughput -----------------------------------------------------------------------------------

// A hand-sized set (10 capsules, 0.5-1.5 cm from the volume) against a 200-triangle prism, as the
// approach planner uses it. 4 of the 10 capsules' boxes overlap the prism's box and reach the narrow
// phase; "1 pair" times a single such capsule alone. Prints queries per second for the record and
// asserts that none of the many repeated queries reports a false hit.
TEST(CollisionThroughput, HandCapsulesVsPrismHaveNoFalseHits) {
  std::vector<std::pair<Shape, Pose>> items;
  for (int i = 0; i < 10; ++i) {
    const double a = 2 * kPi * i / 10;
    const double r = 0.065 + 0.005 * (i % 3);  // capsule axis 1.5-2.5 cm beyond the 5 cm prism
    items.push_back({capsule(0.01, 0.04), makePose(Vec3(r * std::cos(a), r * std::sin(a), 0.05))});
  }
  items.push_back({box(1, 1, 0.02), at(0, 0, -0.5)});  // a table-like body elsewhere
  const auto model = sceneOf(items);
  const auto prism = prismMesh(51, 0.05, 0, 0.1);
  ASSERT_EQ(prism->numTriangles(), 200u);
  BodySet hand;
  for (int i = 0; i < 10; ++i) hand.addBody(i);

  for (ExtraMode mode : {ExtraMode::Surface, ExtraMode::Convex}) {
    CollisionWorld world(model);
    const BodySet vol = BodySet::ofExtra(world.addExtraGeometry("prism", mesh(prism), Pose::Identity(), mode));
    ASSERT_FALSE(world.inCollision(hand, vol));
    SimState s = makeInitialState(*model);
    auto rate = [](auto&& f) {
      using clock = std::chrono::steady_clock;
      for (int k = 0; k < 200; ++k) f(k);  // warm caches before timing
      int n = 0;
      const auto t0 = clock::now();
      double elapsed = 0;
      while (elapsed < 0.25) {
        for (int k = 0; k < 20; ++k) f(n++);
        elapsed = std::chrono::duration<double>(clock::now() - t0).count();
      }
      return n / elapsed;
    };
    int hits = 0;
    const double free_check = rate([&](int) { hits += world.inCollision(hand, vol); });
    const double dist = rate([&](int) { hits += world.distance(hand, vol).distance < 0; });
    // The planner's loop: move the hand (a new state), update, check.
    const double moved_check = rate([&](int n) {
      for (int i = 0; i < 10; ++i) s.X_W_floating[i].translation().z() = 0.05 + 1e-4 * (n % 7);
      forwardKinematics(*model, s);
      world.update(s);
      hits += world.inCollision(hand, vol);
    });
    const BodySet one = BodySet::ofBody(1);  // at 36 deg: its box overlaps the prism's
    const double pair_check = rate([&](int) { hits += world.inCollision(one, vol); });
    const double pair_dist = rate([&](int) { hits += world.distance(one, vol).distance < 0; });
    EXPECT_EQ(hits, 0);
    const char* name = mode == ExtraMode::Surface ? "surface" : "convex";
    std::printf("[ rate     ] %s prism, 10 capsules: inCollision %.0f/s, distance %.0f/s, update+inCollision %.0f/s;"
                " 1 pair: inCollision %.0f/s, distance %.0f/s\n",
                name, free_check, dist, moved_check, pair_check, pair_dist);
    // Speed is measured by benchmarks (bench/), not asserted here; this test checks the answers.
  }
}

}  // namespace
}  // namespace graspsim

// Grasp quality (docs/quality.md): friction cones, hulls, force closure, ε, f, t, volume, QF/QT.
// The ε of the sphere grasp is checked against two computations that share nothing with the
// library (tests/grasp/quality/independent_epsilon.h): brute-force facet enumeration and the
// support function minimised over directions. Contact patches and Qhull's precision modes:
// test_robust_hull.cc.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <random>
#include <thread>

#include <Eigen/QR>

#include "grasp/quality/aggregate.h"
#include "grasp/quality/convex_hull.h"
#include "grasp/quality/friction_cone.h"
#include "grasp/quality/min_norm_point.h"
#include "grasp/quality/torque_scale.h"
#include "grasp/quality/wrench_space.h"
#include "tests/grasp/quality/independent_epsilon.h"

namespace graspsim {
namespace {

using Contacts = std::vector<GraspContact>;

// Contact on a sphere of radius r about `centre` at the given direction, normal pointing inwards.
GraspContact onSphere(const Vec3& centre, double r, const Vec3& dir, double mu) {
  const Vec3 u = dir.normalized();
  return {centre + r * u, -u, mu};
}

Contacts equatorGrasp(double r, double mu) {
  Contacts c;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    c.push_back(onSphere(Vec3::Zero(), r, Vec3(std::cos(a), std::sin(a), 0), mu));
  }
  return c;
}

QualityOptions options(double rho, int edges = 8) {
  QualityOptions o;
  o.rho = rho;
  o.edges = edges;
  return o;
}

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

// A random force-closure grasp of 3 to 5 contacts on a sphere about the origin.
Contacts randomClosureGraspFor(std::mt19937& rng) {
  for (;;) {
    Contacts c;
    const int k = 3 + static_cast<int>(rng() % 3);
    for (int i = 0; i < k; ++i) c.push_back(onSphere(Vec3::Zero(), 0.05, randomUnit(rng), 0.6));
    if (evaluateGrasp(c, Vec3::Zero(), options(0.05)).force_closure) return c;
  }
}

// [SECTION] friction cones --------------------------------------------------------------------

TEST(FrictionCone, TangentsFollowTheLeastAlignedAxisRule) {
  // n = z: |n_x| = |n_y| = 0, the lowest index wins: e = x, t1 = z × x = y, t2 = z × y = -x.
  auto [t1, t2] = frictionTangents(Vec3::UnitZ());
  EXPECT_TRUE(t1.isApprox(Vec3::UnitY()));
  EXPECT_TRUE(t2.isApprox(-Vec3::UnitX()));
  std::mt19937 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vec3 n = randomUnit(rng);
    auto [a, b] = frictionTangents(n);
    EXPECT_NEAR(a.norm(), 1, 1e-12);
    EXPECT_NEAR(b.norm(), 1, 1e-12);
    EXPECT_NEAR(a.dot(n), 0, 1e-12);
    EXPECT_NEAR(b.dot(a), 0, 1e-12);
    EXPECT_NEAR(n.cross(a).dot(b), 1, 1e-12);  // right-handed
  }
}

TEST(FrictionCone, EdgesHaveUnitNormalPartAndMuTangentialPart) {
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const auto edges = frictionConeEdges(n, 0.4, 8);
  ASSERT_EQ(edges.size(), 8u);
  const auto [t1, t2] = frictionTangents(n);
  EXPECT_TRUE(edges[0].isApprox(n + 0.4 * t1));
  EXPECT_TRUE(edges[2].isApprox(n + 0.4 * t2));
  for (const Vec3& f : edges) {
    EXPECT_NEAR(f.dot(n), 1, 1e-12);
    EXPECT_NEAR((f - n).norm(), 0.4, 1e-12);
  }
}

// [SECTION] hulls and nearest points ----------------------------------------------------------

TEST(ConvexHullQhull, HypercubeAndSimplexVolumes) {
  MatX cube(6, 64);
  for (int i = 0; i < 64; ++i)
    for (int d = 0; d < 6; ++d) cube(d, i) = (i >> d) & 1 ? 1.0 : -1.0;
  const ConvexHull hc = convexHull(cube);
  ASSERT_TRUE(hc.ok()) << hc.message;
  EXPECT_NEAR(hc.volume, 64.0, 1e-9);
  for (const auto& f : hc.facets) EXPECT_NEAR(f.offset, -1.0, 1e-12);

  MatX simplex = MatX::Zero(6, 7);
  for (int d = 0; d < 6; ++d) simplex(d, d + 1) = 1;
  const ConvexHull hs = convexHull(simplex);
  ASSERT_TRUE(hs.ok());
  EXPECT_NEAR(hs.volume, 1.0 / 720.0, 1e-12);
  EXPECT_EQ(hs.facets.size(), 7u);
}

TEST(ConvexHullQhull, FlatAndTinyInputsAreDegenerateAndSilent) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  MatX flat = MatX::Random(6, 30);
  flat.row(4).setZero();  // spans 5 dimensions
  EXPECT_EQ(convexHull(flat).status, ConvexHull::Status::Degenerate);
  EXPECT_EQ(convexHull(flat).affine_dim, 5);
  EXPECT_EQ(convexHull(MatX::Random(3, 3)).status, ConvexHull::Status::Degenerate);  // 3 points in 3D
  EXPECT_EQ(convexHull(MatX(3, 0)).affine_dim, -1);
  MatX same(3, 5);
  same.colwise() = Vec3(1, 2, 3);
  EXPECT_EQ(convexHull(same).affine_dim, 0);
  // Nearly flat, beyond what the rank test catches: Qhull may refuse, but must not crash or talk.
  MatX thin = MatX::Random(6, 20);
  thin.row(2) *= 1e-8;
  const ConvexHull ht = convexHull(thin);
  EXPECT_TRUE(ht.ok() || ht.status == ConvexHull::Status::Failed);
  // An exactly flat set handed to Qhull anyway: its error comes back as a status and a message.
  const MatX turn = Eigen::HouseholderQR<MatX>(MatX::Random(6, 6)).householderQ();  // tilts the flat set,
  const ConvexHull hf = convexHull(turn * flat, 0.0);  // so round-off gives it a tiny 6th extent
  EXPECT_EQ(hf.status, ConvexHull::Status::Failed);
  EXPECT_NE(hf.message.find("qhull"), std::string::npos) << hf.message;
  EXPECT_TRUE(hf.facets.empty());
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(NearestPoint, KnownDistances) {
  MatX tri(3, 3);
  tri << 1, 2, 1, 0, 0, 1, 0, 0, 0;  // triangle with a vertex at (1,0,0)
  EXPECT_NEAR(nearestPointToOrigin(tri).distance, 1.0, 1e-12);
  MatX seg(3, 2);
  seg << 1, 1, -1, 1, 5, 5;  // segment x = 1, z = 5, y in [-1, 1]
  const NearestPoint np = nearestPointToOrigin(seg);
  EXPECT_NEAR(np.distance, std::sqrt(26.0), 1e-12);
  EXPECT_TRUE(np.point.isApprox(Vec3(1, 0, 5)));
  MatX around = MatX::Random(6, 40);
  around.col(0) = VecX::Constant(6, 1);
  around.col(1) = VecX::Constant(6, -1);
  EXPECT_EQ(nearestPointToOrigin(around).distance, 0.0);  // origin is the midpoint of 0 and 1
  // Random sets: the answer is a lower bound of every point's norm and beats random hull points.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    MatX P = MatX::Random(6, 25);
    P.row(0).array() += 2.0;  // shift away from the origin
    const NearestPoint r = nearestPointToOrigin(P);
    EXPECT_TRUE(r.converged);
    EXPECT_NEAR(r.point.norm(), r.distance, 1e-12);
    for (int s = 0; s < 200; ++s) {
      VecX w(25);
      for (int i = 0; i < 25; ++i) w[i] = u(rng);
      EXPECT_LE(r.distance, (P * (w / w.sum())).norm() + 1e-12);
    }
    // Optimality: no point of the set lies beyond the plane through x normal to x.
    EXPECT_GE((P.transpose() * r.point).minCoeff(), r.point.squaredNorm() - 1e-9);
  }
}

// [SECTION] force closure and ε ---------------------------------------------------------------

TEST(GraspQuality, TwoAntipodalContactsAreNeverForceClosure) {
  for (double mu : {0.0, 0.2, 0.5, 1.0, 3.0}) {
    for (const Vec3& com : {Vec3(0, 0, 0), Vec3(0.01, 0.02, -0.01)}) {
      const Contacts c = {onSphere(Vec3::Zero(), 0.04, Vec3::UnitX(), mu),
                          onSphere(Vec3::Zero(), 0.04, -Vec3::UnitX(), mu)};
      const GraspQuality q = evaluateGrasp(c, com, options(0.05));
      EXPECT_FALSE(q.force_closure) << "mu " << mu;
      EXPECT_LE(q.epsilon, 0) << "mu " << mu;
      EXPECT_EQ(q.volume, 0);
      EXPECT_LE(q.rank, 5);  // nothing resists a torque about the contacts' common axis
      EXPECT_FALSE(q.note.empty());
      if (mu > 0) {
        EXPECT_GT(q.f, 0);  // the two cones still surround the origin in force space
      }
    }
  }
}

TEST(GraspQuality, ThreeContactsOnSphereEquatorAreForceClosureWithIndependentEpsilon) {
  const double r = 0.05;
  const Contacts c = equatorGrasp(r, 0.5);
  const QualityOptions o = options(r);
  const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), o);
  ASSERT_TRUE(q.force_closure) << q.note;
  EXPECT_EQ(q.wrenches, 24);
  EXPECT_EQ(q.rank, 6);
  EXPECT_GT(q.volume, 0);
  EXPECT_GT(q.f, 0);
  EXPECT_GT(q.t, 0);

  const MatX W = primitiveWrenches(c, Vec3::Zero(), o);
  const double brute = bruteForceEpsilon(W);
  std::mt19937 rng(42);
  const double sampled = supportFunctionEpsilon(W, rng);
  std::cout << std::setprecision(12) << "sphere equator, mu 0.5, m 8: epsilon " << q.epsilon
            << ", brute force " << brute << ", support-function minimum " << sampled << "\n";
  RecordProperty("epsilon", std::to_string(q.epsilon));
  RecordProperty("epsilon_brute_force", std::to_string(brute));
  RecordProperty("epsilon_support_function", std::to_string(sampled));
  EXPECT_NEAR(q.epsilon, brute, 1e-9 * brute);
  EXPECT_NEAR(q.epsilon, sampled, 1e-3 * q.epsilon);
  // ε is a minimum of the support function: no direction may go below it.
  for (int s = 0; s < 5000; ++s) {
    std::normal_distribution<double> g;
    VecX u(6);
    for (int i = 0; i < 6; ++i) u[i] = g(rng);
    EXPECT_GE(support(W, u.normalized()), q.epsilon - 1e-12);
  }
}

TEST(GraspQuality, NormalsInsideAHalfSpaceBeyondTheirConesAreNeverForceClosure) {
  // If every cone edge has a·f > 0, no contact force can push along −a: no force closure.
  // (With friction, normals merely in a half-space can close: see the next test.)
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const double mu = trial % 4 == 0 ? 0.0 : 0.8 * unit(rng);
    const Vec3 a = randomUnit(rng);
    const double min_dot = mu / std::sqrt(1 + mu * mu) + 0.02;
    Contacts c;
    const int k = 2 + trial % 6;
    while (static_cast<int>(c.size()) < k) {
      const Vec3 n = randomUnit(rng);
      if (n.dot(a) > min_dot) c.push_back({0.05 * randomUnit(rng), n, mu});
    }
    const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), options(0.05));
    EXPECT_FALSE(q.force_closure) << "trial " << trial;
    EXPECT_LE(q.epsilon, 0);
  }
}

TEST(GraspQuality, FrictionLetsNormalsInOneHalfSpaceClose) {
  // Three fingers on a cone-like object, pushing slightly downwards (n_z = -0.2): all normals lie
  // in z < 0, but friction (mu = 0.5 > tan of the tilt) closes the grasp.
  Contacts c;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3;
    const Vec3 n = Vec3(-std::cos(a), -std::sin(a), -0.2).normalized();
    c.push_back({Vec3(0.04 * std::cos(a), 0.04 * std::sin(a), 0.01), n, 0.5});
  }
  EXPECT_TRUE(evaluateGrasp(c, Vec3::Zero(), options(0.05)).force_closure);
}

TEST(GraspQuality, FrictionlessThreeContactsAreNeverForceClosure) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    Contacts c;
    for (int i = 0; i < 3; ++i) c.push_back(onSphere(Vec3::Zero(), 0.05, randomUnit(rng), 0.0));
    const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), options(0.05));
    EXPECT_FALSE(q.force_closure);
    EXPECT_LE(q.rank, 2);  // three wrenches, 24 copies of them
  }
  EXPECT_FALSE(evaluateGrasp(equatorGrasp(0.05, 0.0), Vec3::Zero(), options(0.05)).force_closure);
}

TEST(GraspQuality, BoxHeldOnFourSidesAndBottomIsForceClosure) {
  const Vec3 h(0.03, 0.02, 0.05);  // half extents of a box centred at the origin
  const double mu = 0.4;
  const Contacts c = {
      {Vec3(h.x(), 0.004, 0.01), -Vec3::UnitX(), mu},  {Vec3(-h.x(), -0.003, -0.01), Vec3::UnitX(), mu},
      {Vec3(0.005, h.y(), 0.02), -Vec3::UnitY(), mu},  {Vec3(-0.006, -h.y(), 0.015), Vec3::UnitY(), mu},
      {Vec3(0.002, 0.001, -h.z()), Vec3::UnitZ(), mu},
  };
  const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), options(h.norm()));
  EXPECT_TRUE(q.force_closure) << q.note;
  EXPECT_GT(q.epsilon, 0);
  EXPECT_GT(q.volume, 0);
  // The same without friction: five normals cannot balance a vertical pull.
  Contacts frictionless = c;
  for (auto& k : frictionless) k.mu = 0;
  EXPECT_FALSE(evaluateGrasp(frictionless, Vec3::Zero(), options(h.norm())).force_closure);
}

TEST(GraspQuality, RandomGraspsAgreeWithBruteForceFacets) {
  // Small random sets (4 contacts × 4 edges: 8008 six-subsets) with and without closure.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  int closures = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Contacts c;
    for (int i = 0; i < 4; ++i) c.push_back(onSphere(Vec3::Zero(), 0.05, randomUnit(rng), 0.2 + unit(rng)));
    const QualityOptions o = options(0.05, 4);
    const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), o);
    const double brute = bruteForceEpsilon(primitiveWrenches(c, Vec3::Zero(), o));
    EXPECT_EQ(q.force_closure, brute > 1e-9) << "trial " << trial;
    if (q.force_closure) {
      ++closures;
      EXPECT_NEAR(q.epsilon, brute, 1e-9 * brute);
    } else {
      // Outside: the distance to the hull is at least the largest facet-plane violation.
      EXPECT_LE(q.epsilon, std::min(brute, 0.0) + 1e-12);
    }
  }
  EXPECT_GT(closures, 5);
  EXPECT_LT(closures, 40);
}

TEST(GraspQuality, ConcurrentEvaluationsAgree) {
  // Campaigns evaluate trials on several threads; Qhull's reentrant API keeps them apart.
  std::mt19937 rng(31);
  std::vector<Contacts> sets;
  for (int i = 0; i < 8; ++i) sets.push_back(randomClosureGraspFor(rng));
  std::vector<GraspQuality> serial;
  for (const auto& c : sets) serial.push_back(evaluateGrasp(c, Vec3::Zero(), options(0.05)));
  std::vector<std::vector<GraspQuality>> parallel(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < 5; ++rep)
        for (const auto& c : sets) parallel[t].push_back(evaluateGrasp(c, Vec3::Zero(), options(0.05)));
    });
  for (auto& th : threads) th.join();
  for (const auto& results : parallel)
    for (size_t i = 0; i < results.size(); ++i) {
      EXPECT_EQ(results[i].epsilon, serial[i % sets.size()].epsilon);
      EXPECT_EQ(results[i].volume, serial[i % sets.size()].volume);
    }
}

// [SECTION] invariances -----------------------------------------------------------------------

Contacts randomClosureGrasp(std::mt19937& rng, double mu) {
  for (;;) {
    Contacts c;
    for (int i = 0; i < 4; ++i) c.push_back(onSphere(Vec3(0.01, -0.02, 0.03), 0.05, randomUnit(rng), mu));
    if (evaluateGrasp(c, Vec3(0.01, -0.02, 0.03), options(0.05)).force_closure) return c;
  }
}

void expectSameQuality(const GraspQuality& a, const GraspQuality& b, double rel) {
  EXPECT_EQ(a.force_closure, b.force_closure);
  EXPECT_NEAR(a.epsilon, b.epsilon, rel * std::abs(a.epsilon) + 1e-15);
  EXPECT_NEAR(a.f, b.f, rel * a.f + 1e-15);
  EXPECT_NEAR(a.t, b.t, rel * a.t + 1e-15);
  EXPECT_NEAR(a.volume, b.volume, rel * a.volume + 1e-15);
}

TEST(GraspQuality, InvariantToContactOrder) {
  std::mt19937 rng(5);
  const Vec3 com(0.01, -0.02, 0.03);
  for (int trial = 0; trial < 5; ++trial) {
    Contacts c = randomClosureGrasp(rng, 0.6);
    const GraspQuality q = evaluateGrasp(c, com, options(0.05));
    std::shuffle(c.begin(), c.end(), rng);
    expectSameQuality(q, evaluateGrasp(c, com, options(0.05)), 1e-9);
  }
}

TEST(GraspQuality, InvariantToRigidMotionsThatKeepTheConeEdges) {
  // The tangent rule uses world axes, so the m edges are the same set (rotated) exactly when the
  // rotation permutes the axes (up to sign) and m is even; translations never matter.
  std::mt19937 rng(9);
  const Vec3 com(0.01, -0.02, 0.03);
  Mat3 R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // a signed axis permutation, det +1
  ASSERT_NEAR(R.determinant(), 1, 1e-15);
  const Vec3 t(0.7, -1.3, 0.4);
  for (int trial = 0; trial < 5; ++trial) {
    const Contacts c = randomClosureGrasp(rng, 0.5);
    Contacts moved = c;
    for (auto& k : moved) k.p = R * k.p + t, k.n = R * k.n;
    for (int m : {4, 8, 12}) {
      const GraspQuality q = evaluateGrasp(c, com, options(0.05, m));
      expectSameQuality(q, evaluateGrasp(moved, R * com + t, options(0.05, m)), 1e-9);
    }
  }
}

TEST(GraspQuality, GeneralRotationsChangeEpsilonOnlyByTheLinearisationError) {
  // A general rotation turns each cone's polygon about its normal. The hull then lies between
  // those of the inscribed (mu cos(pi/m)) and the exact cone, so ε moves by O(1 − cos(pi/m)).
  std::mt19937 rng(13);
  const Vec3 com(0.01, -0.02, 0.03);
  const Contacts c = randomClosureGrasp(rng, 0.5);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 t(-0.2, 0.1, 0.5);
  Contacts moved = c;
  for (auto& k : moved) k.p = R * k.p + t, k.n = R * k.n;
  const GraspQuality a = evaluateGrasp(c, com, options(0.05, 32));
  const GraspQuality b = evaluateGrasp(moved, R * com + t, options(0.05, 32));
  std::cout << "general rotation, m 32: epsilon " << a.epsilon << " vs " << b.epsilon << "\n";
  EXPECT_TRUE(a.force_closure && b.force_closure);
  // 1 − cos(pi/32) = 0.5%; ε may react to mu a little more than linearly, hence 1%.
  EXPECT_NEAR(a.epsilon, b.epsilon, 1e-2 * a.epsilon);
  EXPECT_NEAR(a.f, b.f, 1e-2 * a.f);
  EXPECT_NEAR(a.t, b.t, 1e-2 * a.t);
}

// [SECTION] degenerate inputs -----------------------------------------------------------------

TEST(GraspQuality, DegenerateContactSetsGiveAnswersNotCrashesOrOutput) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const QualityOptions o = options(0.05);
  const GraspQuality none = evaluateGrasp({}, Vec3::Zero(), o);
  EXPECT_FALSE(none.force_closure);
  EXPECT_EQ(none.epsilon, 0);
  EXPECT_EQ(none.wrenches, 0);
  EXPECT_EQ(none.note, "no contacts");

  const GraspContact one = onSphere(Vec3::Zero(), 0.05, Vec3::UnitX(), 0.5);
  const GraspQuality single = evaluateGrasp({one}, Vec3::Zero(), o);
  EXPECT_FALSE(single.force_closure);
  EXPECT_LT(single.epsilon, 0);  // the origin lies outside one cone's wrenches
  EXPECT_EQ(single.f, 0);
  EXPECT_EQ(single.volume, 0);

  // The same contact three times is still one contact.
  const GraspQuality triple = evaluateGrasp({one, one, one}, Vec3::Zero(), o);
  EXPECT_FALSE(triple.force_closure);
  EXPECT_NEAR(triple.epsilon, single.epsilon, 1e-12);

  // Duplicates added to a closing grasp change nothing.
  Contacts eq = equatorGrasp(0.05, 0.5);
  const GraspQuality base = evaluateGrasp(eq, Vec3::Zero(), o);
  eq.push_back(eq[0]);
  eq.push_back(eq[1]);
  expectSameQuality(base, evaluateGrasp(eq, Vec3::Zero(), o), 1e-9);

  // Coplanar, frictionless, normals in their plane and through the centre: three wrenches.
  const GraspQuality planar = evaluateGrasp(equatorGrasp(0.05, 0.0), Vec3::Zero(), o);
  EXPECT_FALSE(planar.force_closure);
  EXPECT_EQ(planar.volume, 0);
  EXPECT_NE(planar.note.find("of 6 dimensions"), std::string::npos) << planar.note;

  // Contacts all at the centre of mass: torques vanish.
  Contacts at_com;
  for (int i = 0; i < 4; ++i) at_com.push_back({Vec3::Zero(), Vec3::Unit(i % 3) * (i < 3 ? 1 : -1), 0.5});
  EXPECT_FALSE(evaluateGrasp(at_com, Vec3::Zero(), o).force_closure);
  EXPECT_EQ(evaluateGrasp(at_com, Vec3::Zero(), o).t, 0);

  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(GraspQuality, BadArgumentsThrowNamingTheField) {
  const Contacts c = equatorGrasp(0.05, 0.5);
  auto message = [](auto&& call) {
    try {
      call();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message([&] { evaluateGrasp(c, Vec3::Zero(), options(0)); }).find("rho"), std::string::npos);
  EXPECT_NE(message([&] { evaluateGrasp(c, Vec3::Zero(), options(0.05, 2)); }).find("edges"), std::string::npos);
  Contacts bad = c;
  bad[1].mu = -0.1;
  EXPECT_NE(message([&] { evaluateGrasp(bad, Vec3::Zero(), options(0.05)); }).find("contacts[1].mu"),
            std::string::npos);
  bad = c;
  bad[2].n = Vec3::Zero();
  EXPECT_NE(message([&] { evaluateGrasp(bad, Vec3::Zero(), options(0.05)); }).find("contacts[2].n"),
            std::string::npos);
  bad = c;
  bad[0].p.x() = std::nan("");
  EXPECT_NE(message([&] { evaluateGrasp(bad, Vec3::Zero(), options(0.05)); }).find("contacts[0].p"),
            std::string::npos);
}

TEST(GraspQuality, SlightlyNonUnitNormalsAreNormalised) {
  Contacts c = equatorGrasp(0.05, 0.5);
  const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), options(0.05));
  for (auto& k : c) k.n *= 1.0 + 1e-7;
  expectSameQuality(q, evaluateGrasp(c, Vec3::Zero(), options(0.05)), 1e-9);
}

TEST(GraspQuality, MoreFrictionNeverLowersEpsilon) {
  double last = -1;
  for (double mu : {0.2, 0.4, 0.6, 0.8, 1.0}) {
    const GraspQuality q = evaluateGrasp(equatorGrasp(0.05, mu), Vec3::Zero(), options(0.05));
    EXPECT_TRUE(q.force_closure) << mu;
    EXPECT_GE(q.epsilon, last);
    last = q.epsilon;
  }
}

// [SECTION] aggregates and the torque scale ---------------------------------------------------

TEST(QualityAggregate, InverseRootMeanSquare) {
  const QualityAggregate a = aggregateQuality({0.5, 0.25}, {1.0, 2.0});
  EXPECT_EQ(a.k, 2);
  EXPECT_NEAR(a.qf, std::sqrt((4.0 + 16.0) / 2), 1e-12);
  EXPECT_NEAR(a.qt, std::sqrt((1.0 + 0.25) / 2), 1e-12);
  EXPECT_TRUE(std::isnan(aggregateQuality({}, {}).qf));
  EXPECT_TRUE(std::isinf(inverseRms({0.3, 0.0})));
  EXPECT_THROW(aggregateQuality({0.1}, {}), std::invalid_argument);
  EXPECT_THROW(inverseRms({-0.1}), std::invalid_argument);
}

TEST(TorqueScale, LargestDistanceFromTheCentreOfMass) {
  TriMesh box;
  for (int i = 0; i < 8; ++i) box.vertices.emplace_back(i & 1 ? 0.1 : -0.1, i & 2 ? 0.2 : -0.2, i & 4 ? 0.3 : -0.3);
  EXPECT_NEAR(torqueScale(box, Vec3::Zero()), std::sqrt(0.01 + 0.04 + 0.09), 1e-15);
  EXPECT_NEAR(torqueScale(box, Vec3(0.1, 0.2, 0.3)), std::sqrt(0.04 + 0.16 + 0.36), 1e-15);
  EXPECT_THROW(torqueScale(std::vector<Vec3>{}, Vec3::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace graspsim

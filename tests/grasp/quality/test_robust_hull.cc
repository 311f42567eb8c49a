// Wrench hulls of contact sets as simulations produce them (docs/quality.md, "Near-duplicates and
// degeneracies"): patches of near-duplicate contacts, contacts sharing a normal, flat sets. The ε of
// the patch sets and of the soda can is checked against computations without Qhull
// (tests/grasp/quality/independent_epsilon.h); duplicates, order and joggle against the library.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <random>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "grasp/quality/convex_hull.h"
#include "grasp/quality/wrench_hull.h"
#include "grasp/quality/wrench_space.h"
#include "tests/grasp/quality/independent_epsilon.h"

namespace graspsim {
namespace {

using Contacts = std::vector<GraspContact>;

QualityOptions options(double rho, int edges = 8, double merge = kDefaultMergeTolerance) {
  QualityOptions o;
  o.rho = rho;
  o.edges = edges;
  o.merge_tolerance = merge;
  return o;
}

// [SECTION] contact sets ----------------------------------------------------------------------

// Three fingers on a sphere of radius 5 cm about the origin, slightly off the equator (so no
// normal ties in the tangent rule), mu = 0.5: force closure.
Contacts sphereGrasp() {
  Contacts c;
  const double azimuth[] = {0.1, 2.2, 4.3}, height[] = {0.1, -0.15, 0.05};
  for (int i = 0; i < 3; ++i) {
    const Vec3 u = Vec3(std::cos(azimuth[i]), std::sin(azimuth[i]), height[i]).normalized();
    c.push_back({0.05 * u, -u, 0.5});
  }
  return c;
}

// Four fingers on the side faces of a box with half extents (3, 2, 5) cm, mu = 0.4, tilted normals
// as a rounded fingertip would give: force closure.
Contacts boxGrasp() {
  const double mu = 0.4;
  return {{Vec3(0.03, 0.004, 0.01), Vec3(-1, 0.05, 0.02).normalized(), mu},
          {Vec3(-0.03, -0.003, -0.01), Vec3(1, 0.03, -0.04).normalized(), mu},
          {Vec3(0.005, 0.02, 0.02), Vec3(0.02, -1, 0.05).normalized(), mu},
          {Vec3(-0.006, -0.02, 0.015), Vec3(-0.04, 1, 0.03).normalized(), mu}};
}
const double kBoxRho = Vec3(0.03, 0.02, 0.05).norm();

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

// Each contact of `clean` replicated into a patch of `size` contacts: the first copy exact, the
// others moved by a random distance in [min_jitter, max_jitter] [m] (log-uniform) and their
// normals turned by an angle in the same range [rad], like a tactile patch or an engine's cluster.
Contacts patches(const Contacts& clean, int size, double min_jitter, double max_jitter, std::mt19937& rng) {
  std::uniform_real_distribution<double> log_jitter(std::log(min_jitter), std::log(max_jitter));
  Contacts out;
  for (const GraspContact& c : clean)
    for (int k = 0; k < size; ++k) {
      GraspContact p = c;
      if (k > 0) {
        p.p += std::exp(log_jitter(rng)) * randomUnit(rng);
        const Vec3 axis = c.n.cross(randomUnit(rng)).normalized();
        p.n = Eigen::AngleAxisd(std::exp(log_jitter(rng)), axis) * c.n;
      }
      out.push_back(p);
    }
  return out;
}

void expectBitIdentical(const GraspQuality& a, const GraspQuality& b) {
  EXPECT_EQ(a.force_closure, b.force_closure);
  EXPECT_EQ(a.epsilon, b.epsilon);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.volume, b.volume);
  EXPECT_EQ(a.rank, b.rank);
  EXPECT_EQ(a.note, b.note);
}

// [SECTION] independent checks ----------------------------------------------------------------

// ε of `patched` against two computations without Qhull:
// - the support function minimised over directions (`searched`). Every h(u) is an upper bound of
//   the true ε, and the library's ε is at most the true one (merging only shrinks the hull), so
//   ε <= searched holds up to round-off. From above, the search stops in a local minimum of h;
//   the patches' many small facets make those close to the global one: on these sets it lands
//   within 3e-4 of ε (exactly on the soda can, within 1e-12), hence 1e-3 relative, as for the
//   clean sphere grasp in test_quality.cc.
// - brute-force facets of the clean set. Each patch keeps its exact contact, so the patched hull
//   contains the clean one (ε >= clean ε, less the merge tolerance) and lies within their
//   Hausdorff distance of it (ε <= clean ε + that distance).
struct Search {
  int samples = 20000;  // random directions
  int refined = 20;     // of which the best are refined by local search
};

void expectMatchesIndependentEpsilon(const Contacts& clean, const Contacts& patched, double rho, int edges,
                                     Search search) {
  const QualityOptions o = options(rho, edges);
  const MatX W = primitiveWrenches(patched, Vec3::Zero(), o);
  const MatX W0 = primitiveWrenches(clean, Vec3::Zero(), o);
  const GraspQuality q = evaluateGrasp(patched, Vec3::Zero(), o);
  const double clean_eps = bruteForceEpsilon(W0);
  const double moved = hausdorffDistance(W, W0);
  const double merge = o.merge_tolerance * W.colwise().norm().maxCoeff();
  std::mt19937 rng(17);
  const double searched = supportFunctionEpsilon(W, rng, search.samples, search.refined);
  std::cout << std::setprecision(10) << patched.size() << " contacts: epsilon " << q.epsilon << ", support search "
            << searched << ", clean brute force " << clean_eps << " (wrenches moved by " << moved << ")\n";
  ASSERT_GT(clean_eps - moved, 0) << "the patches must keep the clean grasp's closure for this check";
  EXPECT_TRUE(q.force_closure) << q.note;  // the true ε is at least clean_eps − moved > 0
  EXPECT_EQ(q.rank, 6);
  EXPECT_LE(q.epsilon, searched + 1e-12);
  EXPECT_GE(q.epsilon, searched * (1 - 1e-3));
  EXPECT_GE(q.epsilon, clean_eps - merge - 1e-12);
  EXPECT_LE(q.epsilon, clean_eps + moved + 1e-12);
  EXPECT_GT(q.f, 0);
  EXPECT_GT(q.t, 0);
}

// [SECTION] patches of near-duplicate contacts ------------------------------------------------

TEST(RobustHull, SpherePatchesAgreeWithTheSupportFunctionAndTheCleanGrasp) {
  std::mt19937 rng(101);
  const Contacts clean = sphereGrasp();
  expectMatchesIndependentEpsilon(clean, patches(clean, 15, 1e-6, 1e-3, rng), 0.05, 8, {20000, 20});  // 45 contacts
  expectMatchesIndependentEpsilon(clean, patches(clean, 40, 1e-6, 1e-4, rng), 0.05, 8, {10000, 20});   // 120 contacts
}

TEST(RobustHull, BoxPatchesAgreeWithTheSupportFunctionAndTheCleanGrasp) {
  std::mt19937 rng(202);
  const Contacts clean = boxGrasp();
  // Six edges keep the clean set at 24 wrenches for the brute force (134 596 subsets).
  expectMatchesIndependentEpsilon(clean, patches(clean, 10, 1e-6, 1e-3, rng), kBoxRho, 6, {20000, 100});  // 40 contacts
  expectMatchesIndependentEpsilon(clean, patches(clean, 50, 1e-6, 1e-3, rng), kBoxRho, 6, {10000, 20});   // 200 contacts
}

TEST(RobustHull, ExactDuplicatesGiveTheCleanResultBitForBit) {
  std::mt19937 rng(7);
  for (const auto& [clean, rho] : {std::pair{sphereGrasp(), 0.05}, std::pair{boxGrasp(), kBoxRho}}) {
    Contacts copies;
    for (int k = 0; k < 12; ++k) copies.insert(copies.end(), clean.begin(), clean.end());
    std::shuffle(copies.begin(), copies.end(), rng);
    const GraspQuality q = evaluateGrasp(copies, Vec3::Zero(), options(rho));
    ASSERT_TRUE(q.force_closure);
    expectBitIdentical(q, evaluateGrasp(clean, Vec3::Zero(), options(rho)));
  }
}

TEST(RobustHull, JitterBelowTheMergeToleranceMovesEpsilonByAtMostThatTolerance) {
  // 1e-10 m and rad: wrenches move by ~1e-9 of their scale, below the 1e-6 merge tolerance.
  std::mt19937 rng(8);
  const Contacts clean = sphereGrasp();
  const Contacts patched = patches(clean, 20, 1e-11, 1e-10, rng);
  const QualityOptions o = options(0.05);
  const MatX W = primitiveWrenches(patched, Vec3::Zero(), o);
  EXPECT_EQ(mergeNearDuplicates(W, o.merge_tolerance * W.colwise().norm().maxCoeff()).cols(), 24);
  const GraspQuality q = evaluateGrasp(patched, Vec3::Zero(), o);
  const GraspQuality q0 = evaluateGrasp(clean, Vec3::Zero(), o);
  ASSERT_TRUE(q.force_closure);
  const double tolerance = o.merge_tolerance * W.colwise().norm().maxCoeff();
  EXPECT_NEAR(q.epsilon, q0.epsilon, tolerance);
  EXPECT_NEAR(q.f, q0.f, tolerance);
  EXPECT_NEAR(q.t, q0.t, tolerance);
}

TEST(RobustHull, ResultsDependOnTheContactsNotTheirOrderBitForBit) {
  std::mt19937 rng(9);
  Contacts c = patches(boxGrasp(), 12, 1e-6, 1e-3, rng);
  const GraspQuality q = evaluateGrasp(c, Vec3::Zero(), options(kBoxRho));
  ASSERT_TRUE(q.force_closure);
  expectBitIdentical(q, evaluateGrasp(c, Vec3::Zero(), options(kBoxRho)));
  std::shuffle(c.begin(), c.end(), rng);
  expectBitIdentical(q, evaluateGrasp(c, Vec3::Zero(), options(kBoxRho)));
}

// [SECTION] merging ---------------------------------------------------------------------------

TEST(MergeNearDuplicates, KeepsOnePointPerClusterWhateverTheOrder) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  MatX centres = MatX::Random(6, 30);
  MatX points(6, 300);
  for (int i = 0; i < 300; ++i)
    for (int d = 0; d < 6; ++d) points(d, i) = centres(d, i % 30) + 1e-7 * g(rng);
  const double tol = 1e-5;
  const MatX kept = mergeNearDuplicates(points, tol);
  EXPECT_EQ(kept.cols(), 30);
  for (Eigen::Index i = 0; i < points.cols(); ++i)  // every point is represented
    EXPECT_LE((kept.colwise() - points.col(i)).colwise().norm().minCoeff(), tol);
  for (Eigen::Index i = 0; i < kept.cols(); ++i)  // and no two kept points are near each other
    for (Eigen::Index j = i + 1; j < kept.cols(); ++j) EXPECT_GT((kept.col(i) - kept.col(j)).norm(), tol);
  std::vector<Eigen::Index> perm(300);
  std::iota(perm.begin(), perm.end(), Eigen::Index{0});
  std::shuffle(perm.begin(), perm.end(), rng);
  MatX shuffled(6, 300);
  for (int i = 0; i < 300; ++i) shuffled.col(i) = points.col(perm[static_cast<size_t>(i)]);
  EXPECT_EQ(mergeNearDuplicates(shuffled, tol), kept);
  // Tolerance 0 drops exact duplicates only.
  EXPECT_EQ(mergeNearDuplicates(points, 0).cols(), 300);
  MatX twice(6, 60);
  twice << centres, centres;
  EXPECT_EQ(mergeNearDuplicates(twice, 0).cols(), 30);
  EXPECT_THROW(mergeNearDuplicates(points, -1e-9), std::invalid_argument);
}

TEST(MergeNearDuplicates, ToleranceOutsideItsRangeIsAnError) {
  for (double bad : {-1e-6, 0.5, std::nan("")}) {
    try {
      evaluateGrasp(sphereGrasp(), Vec3::Zero(), options(0.05, 8, bad));
      ADD_FAILURE() << "no throw for merge_tolerance " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("merge_tolerance"), std::string::npos) << e.what();
    }
  }
}

// [SECTION] Qhull's precision modes -----------------------------------------------------------

TEST(RobustHull, JoggleRescuesWhatPreMergingRefusesAndStaysDeterministic) {
  // Copies 1e-13 m apart and no merging: Qhull cannot tell such facets apart even when
  // pre-merging, so the joggled fallback has to answer.
  std::mt19937 rng(12);
  const Contacts clean = sphereGrasp();
  const Contacts patched = patches(clean, 10, 1e-14, 1e-13, rng);
  const QualityOptions o = options(0.05, 8, 0.0);
  const MatX W = primitiveWrenches(patched, Vec3::Zero(), o);
  ASSERT_EQ(convexHull(W, 1e-9, HullPrecision::PreMerge).status, ConvexHull::Status::Failed);
  const WrenchHull wh = wrenchHull(W, 0.0);
  ASSERT_TRUE(wh.hull.ok()) << wh.hull.message;
  EXPECT_GT(wh.hull.joggle, 0);
  const GraspQuality q = evaluateGrasp(patched, Vec3::Zero(), o);
  const GraspQuality q0 = evaluateGrasp(clean, Vec3::Zero(), o);
  ASSERT_TRUE(q.force_closure) << q.note;
  // The joggle (~1e-9) and the copies' spread (1e-13 m) bound the difference to the clean set.
  EXPECT_NEAR(q.epsilon, q0.epsilon, wh.hull.joggle * std::sqrt(6.0) + 1e-10);
  EXPECT_NEAR(q.volume, q0.volume, 1e-6 * q0.volume);
  // Qhull's random generator lives in its own state, seeded the same way every time.
  std::vector<GraspQuality> threaded(2);
  std::thread a([&] { threaded[0] = evaluateGrasp(patched, Vec3::Zero(), o); });
  std::thread b([&] { threaded[1] = evaluateGrasp(patched, Vec3::Zero(), o); });
  a.join();
  b.join();
  for (const GraspQuality& t : threaded) expectBitIdentical(q, t);
}

// [SECTION] genuinely flat sets ---------------------------------------------------------------

TEST(RobustHull, FlatSetsStayFlatWithPatchesAndJoggleAvailable) {
  std::mt19937 rng(13);
  // Contacts in the plane z = 0, all pushing along +z (a hand pressing on a table top): every
  // edge has f_z = 1 exactly, so the wrenches span 5 dimensions, however many there are.
  Contacts pressing;
  for (int i = 0; i < 60; ++i) {
    const Vec3 p(0.03 * std::cos(0.7 * i), 0.02 * std::sin(1.3 * i), 0.0);
    pressing.push_back({p, Vec3::UnitZ(), 0.5});
  }
  const GraspQuality qp = evaluateGrasp(pressing, Vec3(0, 0, 0.02), options(0.05));
  EXPECT_FALSE(qp.force_closure);
  EXPECT_EQ(qp.rank, 5);
  EXPECT_EQ(qp.volume, 0);
  EXPECT_LT(qp.epsilon, 0);  // nothing pulls along −z
  EXPECT_NE(qp.note.find("spans 5 of 6 dimensions"), std::string::npos) << qp.note;

  // Two antipodal fingers, each a patch 1e-9 m / rad wide: below the merge tolerance, so still two
  // contacts, which never resist a torque about their common axis.
  const Contacts two = {{Vec3(0.04, 0, 0), -Vec3::UnitX(), 0.8}, {Vec3(-0.04, 0, 0), Vec3::UnitX(), 0.8}};
  const GraspQuality q2 = evaluateGrasp(patches(two, 30, 1e-10, 1e-9, rng), Vec3::Zero(), options(0.05));
  EXPECT_FALSE(q2.force_closure);
  EXPECT_LE(q2.rank, 5);
  EXPECT_EQ(q2.volume, 0);
  EXPECT_LE(q2.epsilon, 0);  // the origin lies in the flat hull, up to the merge tolerance:
  EXPECT_GE(q2.epsilon, -kDefaultMergeTolerance * 2);  // the largest wrench norm is below 2 here
  EXPECT_NE(q2.note.find("of 6 dimensions"), std::string::npos) << q2.note;
  EXPECT_GT(q2.f, 0);
}

// [SECTION] the soda can after the hold (ODE, case 1, support 0) ------------------------------

struct ContactFile {
  Contacts contacts;
  Vec3 com;
  double rho = 0;
  int edges = 8;
};

// A fixture in the `graspsim quality` format (docs/quality.md). The test has the asset directory
// compiled in; the fixtures live next to this file in the same source tree.
ContactFile readFixture(const std::string& name) {
  const std::string path = std::string(GRASPSIM_ASSET_DIR) + "/../tests/grasp/quality/fixtures/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  const nlohmann::json j = nlohmann::json::parse(in);
  auto vec = [](const nlohmann::json& a) { return Vec3(a.at(0), a.at(1), a.at(2)); };
  ContactFile f;
  for (const auto& c : j.at("contacts")) f.contacts.push_back({vec(c.at("p")), vec(c.at("n")), c.at("mu")});
  f.com = vec(j.at("com"));
  f.rho = j.at("rho");
  f.edges = j.value("edges", 8);
  return f;
}

TEST(RobustHull, SodaCanAfterHoldIsForceClosureAsTheSupportFunctionSays) {
  // 39 contacts of the SDH's pads on the can after lift and hold, recorded from
  // `graspsim trial --object soda_can --case 1 --support 0 --engine ode`. Each pad's contacts
  // share one normal, so their wrenches are coplanar in groups; Qhull's default refuses them
  // (QH6271, dupridge), which used to report ε = 0, "wrench hull is numerically flat".
  const ContactFile f = readFixture("soda_can_after_hold.json");
  ASSERT_EQ(f.contacts.size(), 39u);
  const QualityOptions o = options(f.rho, f.edges);
  const MatX W = primitiveWrenches(f.contacts, f.com, o);
  EXPECT_EQ(convexHull(W).status, ConvexHull::Status::Failed) << "the fixture no longer trips Qhull's default";
  const GraspQuality q = evaluateGrasp(f.contacts, f.com, o);
  std::mt19937 rng(23);
  const double searched = supportFunctionEpsilon(W, rng, 20000, 60);
  std::cout << std::setprecision(12) << "soda can after hold: epsilon " << q.epsilon << ", support search " << searched
            << ", f " << q.f << ", t " << q.t << "\n";
  ASSERT_TRUE(q.force_closure) << q.note;
  EXPECT_EQ(q.rank, 6);
  EXPECT_GT(q.epsilon, 0.1);  // the same grasp before the lift: 0.185
  EXPECT_LE(q.epsilon, searched + 1e-12);
  EXPECT_GE(q.epsilon, searched * (1 - 1e-3));
  EXPECT_GT(q.f, 0);
  EXPECT_GT(q.t, 0);
  EXPECT_GT(q.volume, 0);
  // The joggled hull of the same points agrees within its joggle.
  const ConvexHull joggled = convexHull(W, 1e-9, HullPrecision::Joggle);
  ASSERT_TRUE(joggled.ok()) << joggled.message;
  double joggled_eps = 1e300;
  for (const auto& facet : joggled.facets) joggled_eps = std::min(joggled_eps, -facet.offset);
  EXPECT_NEAR(joggled_eps, q.epsilon, joggled.joggle * std::sqrt(6.0) + 1e-12);
}

}  // namespace
}  // namespace graspsim

// Support poses (docs/support-poses.md): hull faces, stability, quasi-static probabilities, poses.
// Probabilities are checked against the closed-form solid angle of a rectangle and against a
// Monte Carlo count of rays from the COM; poses against the geometry they must satisfy.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <random>

#include "core/io/scene_xml.h"
#include "grasp/support/body_points.h"
#include "grasp/support/face_probability.h"
#include "grasp/support/hull_faces.h"
#include "grasp/support/support_poses.h"

namespace graspsim {
namespace {

std::vector<Vec3> boxPoints(const Vec3& size, const Vec3& centre = Vec3::Zero()) {
  std::vector<Vec3> p;
  for (int i = 0; i < 8; ++i)
    p.push_back(centre + Vec3((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                              (i & 4 ? 0.5 : -0.5) * size.z()));
  return p;
}

// Solid angle of an a × b rectangle seen from distance d above its centre (closed form).
double rectangleSolidAngle(double a, double b, double d) {
  return 4 * std::atan(a * b / (2 * d * std::sqrt(4 * d * d + a * a + b * b)));
}

// A closed n-gon prism ("cylinder") of radius r, length L along z, plus ring points only: the hull
// is all that matters for resting.
std::vector<Vec3> cylinderPoints(double r, double L, int n) {
  std::vector<Vec3> p;
  for (int k = 0; k < n; ++k)
    for (double z : {-L / 2, L / 2}) p.emplace_back(r * std::cos(2 * kPi * k / n), r * std::sin(2 * kPi * k / n), z);
  return p;
}

// Every pose: lowest point on z = 0, COM above the origin and inside the support polygon, which
// lies on the table; the margin and COM height are what the pose says.
void expectValidPoses(const std::vector<SupportPose>& poses, const std::vector<Vec3>& points, const Vec3& com,
                      double planar_tol = 1e-9) {
  double total = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    const SupportPose& s = poses[i];
    SCOPED_TRACE("pose " + std::to_string(i));
    total += s.probability;
    EXPECT_GT(s.probability, 0);
    EXPECT_GT(s.stability_margin, 0);
    if (i > 0) {
      EXPECT_LE(s.probability, poses[i - 1].probability + 1e-12);
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (const Vec3& p : points) lowest = std::min(lowest, (s.X_WB * p).z());
    EXPECT_NEAR(lowest, 0, 1e-9);
    const Vec3 c = s.X_WB * com;
    EXPECT_NEAR(c.x(), 0, 1e-9);
    EXPECT_NEAR(c.y(), 0, 1e-9);
    EXPECT_NEAR(c.z(), s.height_of_com, 1e-9);
    EXPECT_TRUE((s.X_WB.linear() * s.face_normal_B).isApprox(-Vec3::UnitZ(), 1e-12));
    // The support polygon is on the table and the COM's vertical through (0, 0) crosses it inside.
    ASSERT_GE(s.face_B.size(), 3u);
    double margin = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < s.face_B.size(); ++k) {
      const Vec3 a = s.X_WB * s.face_B[k], b = s.X_WB * s.face_B[(k + 1) % s.face_B.size()];
      EXPECT_NEAR(a.z(), 0, planar_tol);
      const Eigen::Vector2d e = (b - a).head<2>().normalized();
      // Seen from above the face is clockwise (its outward normal points down): inside is right.
      margin = std::min(margin, e.x() * a.y() - e.y() * a.x());
    }
    EXPECT_NEAR(margin, s.stability_margin, 1e-6);
    EXPECT_GT(margin, 0);
  }
  EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(HullFaces, BoxHasSixRectangles) {
  const auto faces = hullFaces(boxPoints(Vec3(0.1, 0.2, 0.3)));
  ASSERT_EQ(faces.size(), 6u);
  EXPECT_NEAR(faces[0].area, 0.06, 1e-15);
  for (const auto& f : faces) EXPECT_EQ(f.polygon.size(), 4u);
  double omega = 0;
  for (const auto& f : faces) omega += solidAngle(f.polygon, Vec3(0.01, -0.02, 0.03));
  EXPECT_NEAR(omega, 4 * kPi, 1e-12);
}

TEST(HullFaces, RoundedCoordinatesStillMergeIntoOneFace) {
  // A box whose corners and face centres are off their planes by a few micrometres, as a mesh
  // file with 6 decimals leaves them.
  std::vector<Vec3> p = boxPoints(Vec3(0.06, 0.06, 0.06));
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> jitter(-2e-6, 2e-6);
  for (int axis = 0; axis < 3; ++axis)
    for (double s : {-0.03, 0.03})
      for (int k = 0; k < 5; ++k) {
        Vec3 q(0.02 * jitter(rng) / 2e-6, 0.02 * jitter(rng) / 2e-6, 0.02 * jitter(rng) / 2e-6);
        q[axis] = s + jitter(rng);
        p.push_back(q);
      }
  for (auto& q : p) q += Vec3(jitter(rng), jitter(rng), jitter(rng));
  EXPECT_EQ(hullFaces(p).size(), 6u);
}

TEST(SupportPoses, BoxHasSixStableFacesWithRectangleSolidAngles) {
  const Vec3 size(0.04, 0.07, 0.12);
  const auto points = boxPoints(size);
  const auto poses = computeSupportPoses(points, Vec3::Zero());
  ASSERT_EQ(poses.size(), 6u);
  expectValidPoses(poses, points, Vec3::Zero());
  for (const SupportPose& s : poses) {
    // Which axis points down, and the face's sides and distance from the centre.
    int axis = 0;
    s.face_normal_B.cwiseAbs().maxCoeff(&axis);
    const double a = size[(axis + 1) % 3], b = size[(axis + 2) % 3], d = size[axis] / 2;
    EXPECT_NEAR(s.probability, rectangleSolidAngle(a, b, d) / (4 * kPi), 1e-12);
    EXPECT_NEAR(s.face_area, a * b, 1e-15);
    EXPECT_NEAR(s.height_of_com, d, 1e-12);
    EXPECT_NEAR(s.stability_margin, std::min(a, b) / 2, 1e-12);
  }
  // Opposite faces pair up with equal probability; larger faces are more probable.
  for (size_t i = 0; i < 6; i += 2) {
    EXPECT_NEAR(poses[i].probability, poses[i + 1].probability, 1e-12);
    EXPECT_TRUE(poses[i].face_normal_B.isApprox(-poses[i + 1].face_normal_B));
    if (i > 0) {
      EXPECT_GT(poses[i - 1].face_area, poses[i].face_area);
    }
  }
  EXPECT_NEAR(poses[0].face_area, 0.07 * 0.12, 1e-15);
}

TEST(SupportPoses, CubeHasSixEqualPoses) {
  const auto points = boxPoints(Vec3::Constant(0.05), Vec3(1, 2, 3));
  const auto poses = computeSupportPoses(points, Vec3(1, 2, 3));
  ASSERT_EQ(poses.size(), 6u);
  for (const auto& s : poses) EXPECT_NEAR(s.probability, 1.0 / 6, 1e-12);
  expectValidPoses(poses, points, Vec3(1, 2, 3));
}

TEST(SupportPoses, BoxFromAnInlineSceneUsesTheBodyFrameAndCom) {
  // The box sits off the body origin, so its COM is not the frame origin.
  const auto model = loadSceneString(R"(<graspsim name="t">
    <body name="crate" kind="rigid" density="500">
      <geom type="box" size="0.1 0.06 0.04" pos="0.02 0 0.01" rpy="0 0 0.3"/>
    </body></graspsim>)");
  const int body = model->body("crate");
  const auto poses = computeSupportPoses(*model, body);
  ASSERT_EQ(poses.size(), 6u);
  expectValidPoses(poses, bodyHullPoints(*model, body), model->bodies[body].mass.com);
  EXPECT_NEAR(poses[0].face_area, 0.1 * 0.06, 1e-12);
  EXPECT_NEAR(poses[0].height_of_com, 0.02, 1e-12);
}

TEST(SupportPoses, CylinderStandsOnItsEndsOrLiesOnItsSide) {
  const double r = 0.03, L = 0.12;
  const int n = 48;
  const auto points = cylinderPoints(r, L, n);
  SupportOptions separate;
  separate.merge_families = false;
  const auto faces = computeSupportPoses(points, Vec3::Zero(), separate);
  ASSERT_EQ(faces.size(), static_cast<size_t>(n + 2));
  expectValidPoses(faces, points, Vec3::Zero());

  const auto modes = computeSupportPoses(points, Vec3::Zero());
  ASSERT_EQ(modes.size(), 3u);
  expectValidPoses(modes, points, Vec3::Zero());
  // A tall cylinder: lying is most probable, then its two ends (equal).
  EXPECT_EQ(modes[0].faces, n);
  EXPECT_NEAR(std::abs(modes[0].face_normal_B.z()), 0, 1e-12);
  EXPECT_NEAR(modes[0].height_of_com, r * std::cos(kPi / n), 1e-12);
  EXPECT_NEAR(modes[1].probability, modes[2].probability, 1e-12);
  EXPECT_NEAR(std::abs(modes[1].face_normal_B.z()), 1, 1e-12);
  EXPECT_NEAR(modes[1].height_of_com, L / 2, 1e-12);
  // The end's share is the solid angle of a disc of radius r at distance L/2 (the n-gon is within
  // 0.3% of the disc's).
  const double disc = 2 * kPi * (1 - (L / 2) / std::hypot(L / 2, r)) / (4 * kPi);
  EXPECT_NEAR(modes[1].probability, disc, 0.01 * disc);
  EXPECT_NEAR(modes[0].probability, 1 - 2 * modes[1].probability, 1e-12);
}

// Triangular prism whose bottom face cannot hold it: the cross-section (x, z) is (0,0), (1,0),
// (3,1), so the COM at x = 4/3 is beyond the bottom's edge at x = 1, and it tips onto (1,0)–(3,1).
TEST(SupportPoses, UnstableFaceHandsItsShareToTheFaceItTipsOnto) {
  const double w = 0.4;  // extrusion along y
  std::vector<Vec3> points;
  for (double y : {-w / 2, w / 2})
    for (const auto& xz : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(3, 1)})
      points.emplace_back(xz.x(), y, xz.y());
  const Vec3 com(4.0 / 3, 0, 1.0 / 3);
  SupportOptions opt;
  opt.merge_families = false;
  const auto poses = computeSupportPoses(points, com, opt);
  expectValidPoses(poses, points, com);
  // The stable faces: the two long sides and the two triangular ends; not the bottom.
  ASSERT_EQ(poses.size(), 4u);
  for (const auto& s : poses) EXPECT_FALSE(s.face_normal_B.isApprox(-Vec3::UnitZ(), 1e-9));

  // Independent shares: count random rays from the COM by the face plane they leave through.
  struct Plane {
    Vec3 n;
    double d;
  };
  auto plane = [](const Vec3& n, const Vec3& through) { return Plane{n.normalized(), n.normalized().dot(through)}; };
  const std::vector<Plane> planes = {
      plane(Vec3(0, 0, -1), Vec3(0, 0, 0)),   // bottom (unstable)
      plane(Vec3(1, 0, -2), Vec3(1, 0, 0)),   // (1,0)–(3,1): where the bottom tips to
      plane(Vec3(-1, 0, 3), Vec3(0, 0, 0)),   // (0,0)–(3,1)
      plane(Vec3(0, -1, 0), Vec3(0, -w / 2, 0)),
      plane(Vec3(0, 1, 0), Vec3(0, w / 2, 0)),
  };
  std::vector<double> hits(planes.size(), 0);
  std::mt19937 rng(17);
  std::normal_distribution<double> g;
  const int samples = 400000;
  for (int s = 0; s < samples; ++s) {
    const Vec3 d = Vec3(g(rng), g(rng), g(rng)).normalized();
    int exit = -1;
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < planes.size(); ++k) {
      const double along = planes[k].n.dot(d);
      if (along <= 0) continue;
      const double t = (planes[k].d - planes[k].n.dot(com)) / along;
      if (t < best) best = t, exit = static_cast<int>(k);
    }
    hits[exit] += 1.0 / samples;
  }
  auto probabilityOf = [&](const Vec3& n) {
    for (const auto& s : poses)
      if (s.face_normal_B.isApprox(n.normalized(), 1e-9)) return s.probability;
    return -1.0;
  };
  EXPECT_NEAR(probabilityOf(Vec3(1, 0, -2)), hits[1] + hits[0], 3e-3);
  EXPECT_NEAR(probabilityOf(Vec3(-1, 0, 3)), hits[2], 3e-3);
  EXPECT_NEAR(probabilityOf(Vec3(0, 1, 0)), hits[4], 3e-3);
}

TEST(SupportPoses, BadInputsThrow) {
  std::vector<Vec3> flat = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)};
  EXPECT_THROW(computeSupportPoses(flat, Vec3(0.5, 0.5, 0)), std::invalid_argument);
  EXPECT_THROW(computeSupportPoses(boxPoints(Vec3::Ones()), Vec3(2, 0, 0)), std::invalid_argument);
  EXPECT_THROW(computeSupportPoses(boxPoints(Vec3::Ones()), Vec3(0.5, 0, 0)), std::invalid_argument);  // on a face
  const auto model = loadSceneString(R"(<graspsim name="t">
    <body name="slab" kind="fixed"><geom type="box" size="1 1 0.1"/></body></graspsim>)");
  EXPECT_THROW(computeSupportPoses(*model, model->body("slab")), InputError);
  EXPECT_THROW(computeSupportPoses(*model, 99), InputError);
}

// [SECTION] the object database ---------------------------------------------------------------

std::vector<std::filesystem::path> databaseObjects() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(std::string(GRASPSIM_ASSET_DIR) + "/objects"))
    if (e.path().extension() == ".xml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(SupportPosesDatabase, SodaCanStandsAndLies) {
  const auto model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/objects/soda_can.xml");
  const int body = model->body("soda_can");
  const auto poses = computeSupportPoses(*model, body);
  ASSERT_GE(poses.size(), 3u);
  bool standing = false, upside_down = false, lying = false;
  for (const auto& s : poses) {
    const double nz = s.face_normal_B.z();
    standing |= nz < -0.999;
    upside_down |= nz > 0.999;
    lying |= std::abs(nz) < 0.01 && s.faces > 1;
  }
  EXPECT_TRUE(standing && upside_down && lying);
}

TEST(SupportPosesDatabase, EveryObjectHasAtLeastThreeStablePoses) {
  const auto objects = databaseObjects();
  ASSERT_GE(objects.size(), 10u);
  for (const auto& path : objects) {
    SCOPED_TRACE(path.string());
    const auto model = loadScene(path.string());
    int body = -1;
    for (int b = 0; b < static_cast<int>(model->bodies.size()); ++b)
      if (model->bodies[b].kind == BodyKind::Rigid) body = b;
    ASSERT_GE(body, 0);
    const std::vector<Vec3> points = bodyHullPoints(*model, body);
    const Vec3 com = model->bodies[body].mass.com;
    SupportOptions separate;
    separate.merge_families = false;
    const auto faces = computeSupportPoses(*model, body, separate);
    const auto modes = computeSupportPoses(*model, body);
    EXPECT_GE(faces.size(), 3u);
    // The faces' own triangles tile the sphere around the COM, and every share reaches a stable face.
    const auto hull = hullFaces(points);
    const auto an = analyseFaces(hull, points, com, 0);
    double omega = 0;
    for (const auto& a : an) {
      omega += a.solid_angle;
      EXPECT_GE(a.rests_on, 0);
    }
    EXPECT_NEAR(omega, 4 * kPi, 1e-9);
    // Mesh faces are planar only to the files' rounding, so corners may sit micrometres above z = 0.
    expectValidPoses(faces, points, com, 2e-5);
    expectValidPoses(modes, points, com, 2e-5);
    std::ostringstream line;
    line << std::fixed << std::setprecision(3) << path.stem().string() << ": " << faces.size() << " stable faces, "
         << modes.size() << " modes; top:";
    for (size_t i = 0; i < std::min<size_t>(3, modes.size()); ++i)
      line << " p=" << modes[i].probability << " (n_B " << modes[i].face_normal_B.transpose() << ", "
           << modes[i].faces << " faces, h " << modes[i].height_of_com << " m, margin "
           << 1000 * modes[i].stability_margin << " mm)";
    std::cout << line.str() << "\n";
  }
}

}  // namespace
}  // namespace graspsim

// The shipped SDH and LWA3 models against their published kinematics (sdh-lwa3-facts.md).
#include <gtest/gtest.h>

#include "core/io/scene_xml.h"
#include "core/kinematics/forward.h"
#include "core/scene/state.h"

namespace graspsim {
namespace {

const std::string kAssets = GRASPSIM_ASSET_DIR;

class RobotCell : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = loadScene(kAssets + "/scenes/robot_cell.xml"); }
  static SceneModelPtr model_;
  const SceneModel& m() const { return *model_; }
  // Pose of frame `name` in the palm frame.
  Pose inPalm(const SimState& s, const std::string& name) const {
    return s.X_WF[m().frame("sdh_palm")].inverse() * s.X_WF[m().frame(name)];
  }
};
SceneModelPtr RobotCell::model_;

TEST_F(RobotCell, DevicesHaveTheirDegreesOfFreedom) {
  const Device& sdh = m().devices[m().device("sdh")];
  const Device& lwa3 = m().devices[m().device("lwa3")];
  EXPECT_EQ(sdh.dofs.size(), 7u);
  EXPECT_EQ(sdh.joints.size(), 8u);  // the mirrored knuckle is coupled
  EXPECT_EQ(lwa3.dofs.size(), 7u);
  EXPECT_EQ(m().frames[sdh.base_frame].name, "lwa3_flange");
  EXPECT_NEAR([&] { double t = 0; for (int b : sdh.bodies) t += m().bodies[b].mass.mass; return t; }(), 1.9495, 1e-9);
  int pads = 0;
  for (const auto& s : m().sensors) pads += s.kind == SensorKind::Tactile;
  EXPECT_EQ(pads, 6);
}

// The hand hangs below the arm's flange, the arm does not hang below the palm, and every frame
// is at or below the world and itself.
TEST_F(RobotCell, FramesLieBelowTheirAncestorsOnly) {
  const int palm = m().frame("sdh_palm"), flange = m().frame("lwa3_flange");
  for (int b : m().devices[m().device("sdh")].bodies) {
    EXPECT_TRUE(m().isAtOrBelow(m().bodies[b].frame, flange)) << m().bodies[b].name;
    EXPECT_FALSE(m().isAtOrBelow(flange, m().bodies[b].frame)) << m().bodies[b].name;
  }
  for (int b : m().devices[m().device("lwa3")].bodies)
    EXPECT_FALSE(m().isAtOrBelow(m().bodies[b].frame, palm)) << m().bodies[b].name;
  for (int f = 0; f < static_cast<int>(m().frames.size()); ++f) {
    EXPECT_TRUE(m().isAtOrBelow(f, 0)) << m().frames[f].name;
    EXPECT_TRUE(m().isAtOrBelow(f, f)) << m().frames[f].name;
  }
  EXPECT_FALSE(m().isAtOrBelow(0, palm));
}

// SDHLibrary's closed form: fingertip height l1 cos b + l2 cos(b + c) + h along the palm axis.
TEST_F(RobotCell, FingertipHeightMatchesSdhLibraryClosedForm) {
  const double l1 = 0.0865, l2 = 0.0685, h = 0.091;  // h: proximal axis above sdh_palm
  SimState s = makeInitialState(m());
  for (const char* finger : {"f1", "f2", "thumb"}) {
    const int jb = m().joint(std::string("sdh_") + finger + "_proximal_joint");
    const int jc = m().joint(std::string("sdh_") + finger + "_distal_joint");
    for (double knuckle : {0.0, kPi / 3, kPi / 2}) {
      for (double b = -1.5; b <= 1.5; b += 0.25) {
        for (double c = -1.5; c <= 1.5; c += 0.25) {
          s.q.setZero();
          s.q[m().joint("sdh_knuckle")] = knuckle;
          s.q[jb] = b;
          s.q[jc] = c;
          applyCouplings(m(), s);
          forwardKinematics(m(), s);
          const double z = inPalm(s, std::string("sdh_") + finger + "_tip").translation().z();
          ASSERT_NEAR(z, l1 * std::cos(b) + l2 * std::cos(b + c) + h, 1e-12) << finger << " b=" << b << " c=" << c;
        }
      }
    }
  }
}

TEST_F(RobotCell, KnuckleCouplingMirrorsTheTwoRotatingFingers) {
  SimState s = makeInitialState(m());
  for (double knuckle = 0; knuckle <= kPi / 2; knuckle += 0.1) {
    s.q.setZero();
    s.q[m().joint("sdh_knuckle")] = knuckle;
    s.q[m().joint("sdh_f1_proximal_joint")] = s.q[m().joint("sdh_f2_proximal_joint")] = 0.4;
    s.q[m().joint("sdh_f1_distal_joint")] = s.q[m().joint("sdh_f2_distal_joint")] = 0.3;
    applyCouplings(m(), s);
    forwardKinematics(m(), s);
    const Vec3 p1 = inPalm(s, "sdh_f1_tip").translation(), p2 = inPalm(s, "sdh_f2_tip").translation();
    EXPECT_NEAR(p1.x(), p2.x(), 1e-12);
    EXPECT_NEAR(p1.y(), -p2.y(), 1e-12);
    EXPECT_NEAR(p1.z(), p2.z(), 1e-12);
  }
}

TEST_F(RobotCell, KnuckleAnglesGiveParallelAndCentricGrips) {
  SimState s = makeInitialState(m());
  // Closing direction of a finger in the palm plane: its proximal link's +x (grasp face) axis.
  auto closing = [&](const char* finger) {
    Vec3 d = inPalm(s, std::string("sdh_") + finger + "_proximal").linear().col(0);
    d.z() = 0;
    return d.normalized();
  };
  s.q[m().joint("sdh_knuckle")] = 0;
  applyCouplings(m(), s);
  forwardKinematics(m(), s);
  EXPECT_NEAR(closing("f1").dot(Vec3(-1, 0, 0)), 1.0, 1e-12);  // parallel: both towards the thumb
  EXPECT_NEAR(closing("f2").dot(Vec3(-1, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(closing("thumb").dot(Vec3(1, 0, 0)), 1.0, 1e-12);
  s.q[m().joint("sdh_knuckle")] = kPi / 3;
  applyCouplings(m(), s);
  forwardKinematics(m(), s);
  for (const char* finger : {"f1", "f2", "thumb"}) {  // centric: every finger towards the palm axis
    const Vec3 base = inPalm(s, std::string("sdh_") + finger + "_proximal").translation();
    const Vec3 to_centre = Vec3(-base.x(), -base.y(), 0).normalized();
    // The URDF base positions (19.05, 33) mm put the bases at 60.003 deg, hence the tolerance.
    EXPECT_NEAR(closing(finger).dot(to_centre), 1.0, 1e-7) << finger;
    EXPECT_NEAR(Vec3(base.x(), base.y(), 0).norm(), 0.0381, 1e-4) << finger;  // bases on a 38.1 mm circle
  }
}

TEST_F(RobotCell, TactilePadsFaceOutOfTheGraspFaces) {
  SimState s = makeInitialState(m());
  for (const auto& sensor : m().sensors) {
    if (sensor.kind != SensorKind::Tactile) continue;
    const Pose X_WP = s.X_WF[sensor.frame] * sensor.X_FS;
    const Mat3 R_WL = s.X_WF[sensor.frame].linear();
    EXPECT_NEAR(X_WP.linear().col(2).dot(R_WL.col(0)), 1.0, 1e-12) << sensor.name;  // normal = link +x
    EXPECT_NEAR(X_WP.linear().col(0).dot(R_WL.col(2)), 1.0, 1e-12) << sensor.name;  // rows along the link
    const auto& p = std::get<TactileParams>(sensor.params);
    EXPECT_EQ(p.cols, 6);
    EXPECT_EQ(p.rows, sensor.name.find("proximal") != std::string::npos ? 14 : 13);
    EXPECT_DOUBLE_EQ(p.pitch_x, 0.0034);
  }
}

TEST_F(RobotCell, ArmStandsStraightAtZeroAndFlangeIsAtTheSumOfLinkLengths) {
  SimState s = makeInitialState(m());
  const Pose X_mount_flange = s.X_WF[m().frame("arm_mount")].inverse() * s.X_WF[m().frame("lwa3_flange")];
  EXPECT_TRUE(X_mount_flange.translation().isApprox(Vec3(0, 0, 0.30 + 0.328 + 0.2765 + 0.2374), 1e-12));
}

}  // namespace
}  // namespace graspsim

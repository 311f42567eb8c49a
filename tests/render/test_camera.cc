// The camera model without GL: sensor -> view, projection, scaling, and the GL clip matrix.
#include <gtest/gtest.h>

#include "core/common/error.h"
#include "render/camera.h"
#include "render_test_util.h"

namespace graspsim::render {
namespace {

const char* kDownPose = "pos=\"0.1 -0.2 1.5\" rpy=\"3.14159265358979 0 0\"";

TEST(Camera, ViewFromSensorUsesFramePoseAndIntrinsics) {
  auto l = test::loadWithCamera(test::sceneWithCamera(
      "width=\"320\" height=\"200\" fx=\"300\" fy=\"310\" cx=\"150.5\" near=\"0.2\" far=\"4\"", kDownPose, ""));
  const CameraIntrinsics& K = l.view.intrinsics;
  EXPECT_EQ(K.width, 320);
  EXPECT_EQ(K.height, 200);
  EXPECT_DOUBLE_EQ(K.fx, 300);
  EXPECT_DOUBLE_EQ(K.fy, 310);
  EXPECT_DOUBLE_EQ(K.cx, 150.5);
  EXPECT_DOUBLE_EQ(K.cy, 99.5);  // default (h - 1) / 2
  EXPECT_DOUBLE_EQ(K.near, 0.2);
  EXPECT_TRUE(l.view.X_WC.translation().isApprox(Vec3(0.1, -0.2, 1.5)));
  // Looking down: optical axis (camera z) is world -z.
  EXPECT_TRUE(l.view.X_WC.linear().col(2).isApprox(Vec3(0, 0, -1), 1e-12));
}

TEST(Camera, ProjectFollowsThePinholeFormulaAndBackProjectInverts) {
  auto l = test::loadWithCamera(
      test::sceneWithCamera("width=\"640\" height=\"480\" fx=\"600\" fy=\"560\" cx=\"330.3\" cy=\"231.7\"", kDownPose, ""));
  const Vec3 p_W(0.25, -0.1, 0.3);
  const Vec3 p_C = l.view.X_WC.inverse() * p_W;
  const PixelPoint px = project(l.view, p_W);
  EXPECT_NEAR(px.u, 600 * p_C.x() / p_C.z() + 330.3, 1e-9);
  EXPECT_NEAR(px.v, 560 * p_C.y() / p_C.z() + 231.7, 1e-9);
  EXPECT_NEAR(px.depth, 1.2, 1e-12);  // camera z, 1.5 - 0.3
  EXPECT_TRUE(backProject(l.view, px.u, px.v, px.depth).isApprox(p_W, 1e-12));
  // The ray through the pixel passes through the point.
  const Vec3 dir = rayDirection(l.view, px.u, px.v);
  const Vec3 to_point = (p_W - l.view.X_WC.translation()).normalized();
  EXPECT_TRUE(dir.isApprox(to_point, 1e-12));
  // Image x runs along world +x, image y along world -y for this camera.
  EXPECT_GT(project(l.view, p_W + Vec3(0.01, 0, 0)).u, px.u);
  EXPECT_GT(project(l.view, p_W + Vec3(0, -0.01, 0)).v, px.v);
}

TEST(Camera, PointsBehindTheCameraHaveNegativeDepth) {
  auto l = test::loadWithCamera(test::sceneWithCamera("fx=\"500\"", kDownPose, ""));
  EXPECT_LT(project(l.view, Vec3(0.1, -0.2, 2.0)).depth, 0);
}

TEST(Camera, ClipMatrixMatchesProjectAtPixelCentres) {
  CameraIntrinsics K;
  K.width = 640;
  K.height = 480;
  K.fx = 600;
  K.fy = 560;
  K.cx = 330.3;
  K.cy = 231.7;
  K.near = 0.1;
  K.far = 3;
  const Eigen::Matrix4d P = clipFromCamera(K);
  for (const Vec3& p_C : {Vec3(0.1, -0.05, 1.0), Vec3(-0.3, 0.2, 2.5), Vec3(0, 0, 0.5)}) {
    const Eigen::Vector4d clip = P * p_C.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    // GL viewport: window = (ndc + 1) / 2 * size; window pixel i has its centre at i + 0.5.
    const double u = (ndc.x() + 1) / 2 * K.width - 0.5, v = (ndc.y() + 1) / 2 * K.height - 0.5;
    EXPECT_NEAR(u, K.fx * p_C.x() / p_C.z() + K.cx, 1e-9);
    EXPECT_NEAR(v, K.fy * p_C.y() / p_C.z() + K.cy, 1e-9);
  }
  // Near and far planes land on NDC -1 and +1.
  const Eigen::Vector4d n = P * Vec3(0, 0, K.near).homogeneous(), f = P * Vec3(0, 0, K.far).homogeneous();
  EXPECT_NEAR(n.z() / n.w(), -1, 1e-12);
  EXPECT_NEAR(f.z() / f.w(), 1, 1e-12);
}

TEST(Camera, ScalingKeepsRaysOnTheSamePartOfTheImage) {
  CameraIntrinsics K;  // 640 x 480, f 500, centred
  const CameraIntrinsics H = K.scaledTo(1280, 960);
  EXPECT_DOUBLE_EQ(H.fx, 1000);
  EXPECT_DOUBLE_EQ(H.cx, 639.5);  // still the image centre
  EXPECT_DOUBLE_EQ(H.cy, 479.5);
  // A ray hitting the left border (u = -0.5) still hits it.
  const double x_over_z = (-0.5 - K.cx) / K.fx;
  EXPECT_NEAR(H.fx * x_over_z + H.cx, -0.5, 1e-12);
}

TEST(Camera, SizeOverridesScaleIntrinsicsAndKeepAspectWhenOneIsGiven) {
  const std::string xml = test::sceneWithCamera("width=\"640\" height=\"480\" fx=\"500\"", kDownPose, "");
  auto l = test::loadWithCamera(xml);
  const CameraView half = cameraViewFromSensor(*l.model, l.state, "cam", 320, 240);
  EXPECT_DOUBLE_EQ(half.intrinsics.fx, 250);
  EXPECT_DOUBLE_EQ(half.intrinsics.cx, 159.5);
  const CameraView w_only = cameraViewFromSensor(*l.model, l.state, "cam", 1024, 0);
  EXPECT_EQ(w_only.intrinsics.height, 768);
  const CameraView h_only = cameraViewFromSensor(*l.model, l.state, "cam", 0, 120);
  EXPECT_EQ(h_only.intrinsics.width, 160);
}

TEST(Camera, BadSizesAndSensorsAreInputErrors) {
  auto l = test::loadWithCamera(test::sceneWithCamera(
      "fx=\"500\"", kDownPose, "<body name=\"b\" kind=\"fixed\"><sensor name=\"sw\" kind=\"switch\"/></body>"));
  EXPECT_THROW(cameraViewFromSensor(*l.model, l.state, "cam", 20000, 100), InputError);
  EXPECT_THROW(cameraViewFromSensor(*l.model, l.state, "cam", -1, 100), InputError);
  EXPECT_THROW(cameraViewFromSensor(*l.model, l.state, "sw"), InputError);
  try {
    cameraViewFromSensor(*l.model, l.state, "nope");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'cam'"), std::string::npos) << e.what();
  }
  CameraIntrinsics K;
  K.width = 0;
  EXPECT_THROW(K.validate("test"), InputError);
  K.width = 640;
  K.far = K.near;
  EXPECT_THROW(K.validate("test"), InputError);
}

TEST(Camera, InImageUsesPixelEdges) {
  CameraIntrinsics K;
  EXPECT_TRUE(inImage(K, -0.5, -0.5));
  EXPECT_FALSE(inImage(K, -0.51, 0));
  EXPECT_TRUE(inImage(K, 639.49, 479.49));
  EXPECT_FALSE(inImage(K, 639.5, 0));
}

}  // namespace
}  // namespace graspsim::render

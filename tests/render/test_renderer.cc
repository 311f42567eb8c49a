// OSMesa rendering against analytic answers: silhouettes, pixel-centre convention, metric depth,
// declared colours, determinism, presets, and clear errors. Needs a GL context (label "render").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <iostream>

#include "core/common/error.h"
#include "core/io/scene_xml.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "render_test_util.h"

namespace graspsim::render {
namespace {

using test::sharedRenderer;

const char* kDown = "pos=\"0 0 1\" rpy=\"3.14159265358979 0 0\"";
// Off-centre principal point and non-square pixels, so a convention error cannot cancel out.
const char* kIntrinsics = "width=\"640\" height=\"480\" fx=\"600\" fy=\"560\" cx=\"330.3\" cy=\"231.7\" near=\"0.1\" far=\"3\"";

const Vec3 kBoxSize(0.2, 0.12, 0.08);
const Vec3 kBoxPos(0.03, -0.02, 0.04);
const Vec3 kBoxRpy(0, 0, 0.4);
const Rgba kBoxColor{0.2f, 0.6f, 0.85f, 1.0f};  // no channel at x.5 / 255, so rounding is unambiguous

std::string boxBody() {
  return "<body name=\"box\" kind=\"fixed\"><geom type=\"box\" size=\"0.2 0.12 0.08\" pos=\"0.03 -0.02 0.04\" "
         "rpy=\"0 0 0.4\" color=\"0.2 0.6 0.85\"/></body>";
}

struct BoxScene {
  test::Loaded loaded = test::loadWithCamera(test::sceneWithCamera(kIntrinsics, kDown, boxBody()));
  RenderScene scene = makeRenderScene(*loaded.model, loaded.state);
  Pose X_WB = makePose(kBoxPos, kBoxRpy);
};

// A camera at p_W looking at target_W, image x roughly along world +x.
Pose lookAt(const Vec3& p_W, const Vec3& target_W) {
  const Vec3 z = (target_W - p_W).normalized();
  const Vec3 x = (Vec3::UnitX() - Vec3::UnitX().dot(z) * z).normalized();
  return makePose(p_W, Mat3((Mat3() << x, z.cross(x), z).finished()));
}

// Camera z of the point where pixel (u, v)'s ray meets the plane through p0_W with normal n_W.
double depthOnPlane(const CameraView& view, int u, int v, const Vec3& p0_W, const Vec3& n_W) {
  const Vec3 o = view.X_WC.translation(), d = rayDirection(view, u, v);
  const double t = (p0_W - o).dot(n_W) / d.dot(n_W);
  return (view.X_WC.inverse() * (o + t * d)).z();
}

void expectSilhouetteMatchesAnalyticBox(const CameraView& view, const RenderScene& scene, const Pose& X_WB) {
  const RenderedImages img = sharedRenderer().render(scene, view, RenderPreset::Plain);
  const std::vector<Eigen::Vector2d> hull = test::convexHull(test::projectedBoxCorners(view, X_WB, kBoxSize));
  const double area = test::polygonArea(hull);
  const Eigen::Vector2d centroid = test::polygonCentroid(hull);
  const test::MaskStats mask = test::depthMask(img.depth);
  ASSERT_GT(area, 1000) << "test box too small to measure";
  EXPECT_NEAR(mask.count / area, 1.0, 0.02) << "pixel area " << mask.count << " vs analytic " << area;
  EXPECT_NEAR((mask.centroid - centroid).norm(), 0.0, 1.0)
      << "centroid " << mask.centroid.transpose() << " vs analytic " << centroid.transpose();
  // Colour and depth agree on which pixels the box covers.
  long coloured = 0;
  for (const Rgb8& p : img.rgb.data) coloured += p != Rgb8{0, 0, 0};
  EXPECT_EQ(coloured, mask.count);
}

TEST(Renderer, BoxSilhouetteMatchesAnalyticProjection) {
  BoxScene s;
  expectSilhouetteMatchesAnalyticBox(s.loaded.view, s.scene, s.X_WB);
}

TEST(Renderer, BoxSilhouetteMatchesAnalyticProjectionFromATiltedCamera) {
  BoxScene s;
  CameraView view = s.loaded.view;
  view.X_WC = lookAt(Vec3(0.35, -0.3, 0.7), kBoxPos);
  expectSilhouetteMatchesAnalyticBox(view, s.scene, s.X_WB);
}

TEST(Renderer, DepthIsCameraZWithinAMillimetre) {
  BoxScene s;
  const Vec3 top_W = kBoxPos + Vec3(0, 0, kBoxSize.z() / 2);
  {
    const CameraView& view = s.loaded.view;
    const RenderedImages img = sharedRenderer().render(s.scene, view, RenderPreset::Plain);
    const PixelPoint c = project(view, top_W);
    const int u = static_cast<int>(std::lround(c.u)), v = static_cast<int>(std::lround(c.v));
    EXPECT_NEAR(img.depth.at(u, v), 1.0 - top_W.z(), 1e-3);
    EXPECT_EQ(img.depth.at(0, 0), kNoDepth);  // background
  }
  {
    // Tilted, with the box well off the optical axis: depth varies across the face; compare with
    // the ray-plane intersection, and make sure it is not the distance along the ray.
    CameraView view = s.loaded.view;
    view.X_WC = lookAt(Vec3(0.35, -0.3, 0.7), kBoxPos + Vec3(0.1, 0.1, 0));
    const RenderedImages img = sharedRenderer().render(s.scene, view, RenderPreset::Plain);
    int checked = 0;
    for (const Vec3& offset : {Vec3(0, 0, 0), Vec3(0.06, 0.03, 0), Vec3(-0.07, -0.02, 0)}) {
      const PixelPoint c = project(view, top_W + s.X_WB.linear() * offset);
      const int u = static_cast<int>(std::lround(c.u)), v = static_cast<int>(std::lround(c.v));
      const double expected = depthOnPlane(view, u, v, top_W, Vec3::UnitZ());
      EXPECT_NEAR(img.depth.at(u, v), expected, 1e-3) << "at pixel " << u << "," << v;
      const double ray_length = expected / rayDirection(view, u, v).dot(view.X_WC.linear().col(2));
      if (std::abs(ray_length - expected) > 5e-3) {
        EXPECT_GT(std::abs(img.depth.at(u, v) - ray_length), 4e-3);
        ++checked;
      }
    }
    EXPECT_GT(checked, 0) << "no pixel far enough off-axis to tell z from ray length";
  }
}

// A thin plate whose left edge projects to column u_edge and top edge to row v_edge, under the
// downward camera: pixel (u, v) is covered iff its centre (integer u, v) is inside.
RenderedImages renderPlateWithEdges(const CameraView& view, double u_edge, double v_edge) {
  const double z_top = 0.002, d = 1.0 - z_top;
  const CameraIntrinsics& K = view.intrinsics;
  const double x_edge = (u_edge - K.cx) * d / K.fx;
  const double y_edge = -(v_edge - K.cy) * d / K.fy;  // image v runs along world -y
  RenderScene scene;
  Drawable plate;
  plate.mesh = std::make_shared<const RenderMesh>(tessellateBox(Vec3(1, 1, z_top)));
  plate.X_WG = makePose(Vec3(x_edge + 0.5, y_edge - 0.5, z_top / 2));
  scene.drawables.push_back(plate);
  return sharedRenderer().render(scene, view, RenderPreset::Plain);
}

int firstCoveredColumn(const ImageDepth& depth, int v) {
  for (int u = 0; u < depth.width; ++u)
    if (std::isfinite(depth.at(u, v))) return u;
  return -1;
}
int firstCoveredRow(const ImageDepth& depth, int u) {
  for (int v = 0; v < depth.height; ++v)
    if (std::isfinite(depth.at(u, v))) return v;
  return -1;
}

TEST(Renderer, PixelCentresAreAtIntegerCoordinates) {
  BoxScene s;
  const CameraView& view = s.loaded.view;
  for (double frac : {0.25, -0.25}) {
    const RenderedImages img = renderPlateWithEdges(view, 100 + frac, 50 + frac);
    const int expected_u = static_cast<int>(std::ceil(100 + frac)), expected_v = static_cast<int>(std::ceil(50 + frac));
    EXPECT_EQ(firstCoveredColumn(img.depth, 300), expected_u) << "left edge at u = " << 100 + frac;
    EXPECT_EQ(firstCoveredRow(img.depth, 400), expected_v) << "top edge at v = " << 50 + frac;
  }
}

TEST(Renderer, FacingSurfaceShowsItsDeclaredColourUnderThePlainPreset) {
  BoxScene s;
  const RenderedImages img = sharedRenderer().render(s.scene, s.loaded.view, RenderPreset::Plain);
  const PixelPoint c = project(s.loaded.view, kBoxPos + Vec3(0, 0, kBoxSize.z() / 2));
  const Rgb8 p = img.rgb.at(static_cast<int>(std::lround(c.u)), static_cast<int>(std::lround(c.v)));
  EXPECT_EQ(p.r, test::toByte(kBoxColor.r));
  EXPECT_EQ(p.g, test::toByte(kBoxColor.g));
  EXPECT_EQ(p.b, test::toByte(kBoxColor.b));
  EXPECT_EQ(img.rgb.at(0, 0), (Rgb8{0, 0, 0}));  // plain background is black
}

TEST(Renderer, SameStateGivesIdenticalPixels) {
  BoxScene s;
  for (RenderPreset preset : {RenderPreset::Plain, RenderPreset::Report}) {
    const RenderedImages a = sharedRenderer().render(s.scene, s.loaded.view, preset);
    const RenderedImages b = sharedRenderer().render(s.scene, s.loaded.view, preset);
    EXPECT_EQ(a.rgb.data, b.rgb.data);
    EXPECT_EQ(a.depth.data, b.depth.data);
    Renderer other;  // a fresh context draws the same
    const RenderedImages c = other.render(s.scene, s.loaded.view, preset);
    EXPECT_EQ(a.rgb.data, c.rgb.data);
    EXPECT_EQ(a.depth.data, c.depth.data);
  }
}

TEST(Renderer, RoundShapesHaveTheirAnalyticSilhouetteAreas) {
  // On the optical axis of the downward camera: a sphere's outline is an ellipse of semi-axes
  // f r / sqrt(D^2 - r^2); an upright cylinder's is its top disc at distance 1 - top.
  const std::string sphere = "<body name=\"s\" kind=\"fixed\"><geom type=\"sphere\" radius=\"0.05\" pos=\"0 0 0.05\"/></body>";
  const std::string cylinder =
      "<body name=\"c\" kind=\"fixed\"><geom type=\"cylinder\" radius=\"0.04\" length=\"0.1\" pos=\"0 0 0.05\"/></body>";
  const char* centred = "width=\"640\" height=\"480\" fx=\"600\" fy=\"560\" near=\"0.1\" far=\"3\"";
  {
    auto l = test::loadWithCamera(test::sceneWithCamera(centred, kDown, sphere));
    const RenderedImages img = sharedRenderer().render(makeRenderScene(*l.model, l.state), l.view);
    const double D = 0.95, r = 0.05;
    const double area = kPi * 600 * 560 * r * r / (D * D - r * r);
    EXPECT_NEAR(test::depthMask(img.depth).count / area, 1.0, 0.01);
    EXPECT_NEAR(img.depth.at(320, 240), 0.9, 1e-3);  // on axis (319.5, 239.5 is the centre), near the pole
  }
  {
    auto l = test::loadWithCamera(test::sceneWithCamera(centred, kDown, cylinder));
    const RenderedImages img = sharedRenderer().render(makeRenderScene(*l.model, l.state), l.view);
    const double area = kPi * 600 * 560 * 0.04 * 0.04 / (0.9 * 0.9);
    EXPECT_NEAR(test::depthMask(img.depth).count / area, 1.0, 0.01);
  }
}

TEST(Renderer, MeshGeometryDrawsLikeTheSamePrimitive) {
  BoxScene s;
  // The box as a TriMesh with shared corners: same silhouette, same depth, same colour.
  TriMesh cube;
  for (int i = 0; i < 8; ++i)
    cube.vertices.emplace_back(((i & 1) - 0.5) * kBoxSize.x(), (((i >> 1) & 1) - 0.5) * kBoxSize.y(),
                               (((i >> 2) & 1) - 0.5) * kBoxSize.z());
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  RenderScene mesh_scene = s.scene;
  mesh_scene.drawables[0].mesh = std::make_shared<const RenderMesh>(tessellateTriMesh(cube, 0.7));
  const RenderedImages a = sharedRenderer().render(s.scene, s.loaded.view, RenderPreset::Plain);
  const RenderedImages b = sharedRenderer().render(mesh_scene, s.loaded.view, RenderPreset::Plain);
  EXPECT_EQ(test::depthMask(a.depth).count, test::depthMask(b.depth).count);
  const PixelPoint c = project(s.loaded.view, kBoxPos);
  const int u = static_cast<int>(std::lround(c.u)), v = static_cast<int>(std::lround(c.v));
  EXPECT_EQ(a.rgb.at(u, v), b.rgb.at(u, v));
  EXPECT_NEAR(a.depth.at(u, v), b.depth.at(u, v), 1e-6);
}

TEST(Renderer, ReportPresetCastsShadowsAndSmoothsEdges) {
  // A tall box on a large plate, key light from +x at 45 degrees above: the shadow lies on -x.
  const std::string bodies =
      "<body name=\"plate\" kind=\"fixed\"><geom type=\"box\" size=\"1 1 0.02\" pos=\"0 0 -0.01\" color=\"0.8 0.8 0.8\"/></body>"
      "<body name=\"post\" kind=\"fixed\"><geom type=\"box\" size=\"0.06 0.06 0.1\" pos=\"0 0 0.05\" color=\"0.8 0.2 0.2\"/></body>";
  auto l = test::loadWithCamera(test::sceneWithCamera(kIntrinsics, kDown, bodies));
  const RenderScene scene = makeRenderScene(*l.model, l.state);
  RenderOptions options = presetOptions(RenderPreset::Report);
  options.key_direction = Vec3(1, 0, 1);
  const RenderedImages img = sharedRenderer().render(scene, l.view, options);
  EXPECT_EQ(img.supersampling, 3);
  auto at = [&](const Vec3& p_W) {
    const PixelPoint c = project(l.view, p_W);
    return img.rgb.at(static_cast<int>(std::lround(c.u)), static_cast<int>(std::lround(c.v)));
  };
  const Rgb8 shadowed = at(Vec3(-0.08, 0, 0)), lit = at(Vec3(0.15, 0, 0)), far_lit = at(Vec3(-0.3, 0.3, 0));
  EXPECT_LT(shadowed.r + 30, lit.r) << "no shadow behind the post";
  EXPECT_EQ(lit, far_lit) << "lit floor should shade uniformly";
  // Anti-aliasing: along the post's edge there are pixels between floor and post colour.
  int blended = 0;
  for (int u = 0; u < img.rgb.width; ++u) {
    const Rgb8 p = img.rgb.at(u, static_cast<int>(std::lround(project(l.view, Vec3(0, 0, 0.1)).v)));
    blended += p.g > 60 && p.g < 190 && p.r > p.g + 5;
  }
  EXPECT_GT(blended, 0);
  // The plain preset of the same scene has no shadow: both floor points equal.
  const RenderedImages plain = sharedRenderer().render(scene, l.view, RenderPreset::Plain);
  const PixelPoint a = project(l.view, Vec3(-0.08, 0, 0)), b = project(l.view, Vec3(0.15, 0, 0));
  EXPECT_EQ(plain.rgb.at(static_cast<int>(std::lround(a.u)), static_cast<int>(std::lround(a.v))),
            plain.rgb.at(static_cast<int>(std::lround(b.u)), static_cast<int>(std::lround(b.v))));
}

TEST(Renderer, SupersamplingKeepsDepthExact) {
  BoxScene s;
  RenderOptions ss = presetOptions(RenderPreset::Plain);
  ss.supersampling = 3;
  const RenderedImages a = sharedRenderer().render(s.scene, s.loaded.view, RenderPreset::Plain);
  const RenderedImages b = sharedRenderer().render(s.scene, s.loaded.view, ss);
  const PixelPoint c = project(s.loaded.view, kBoxPos);
  const int u = static_cast<int>(std::lround(c.u)), v = static_cast<int>(std::lround(c.v));
  EXPECT_NEAR(a.depth.at(u, v), b.depth.at(u, v), 1e-5);
  // The depth mask (centre samples) is the same set of pixels up to edge ties.
  EXPECT_NEAR(test::depthMask(a.depth).count, test::depthMask(b.depth).count, 10);
}

// Pictures only people look at skip the depth read-back: the colour image must not change, and
// a later render that wants depth still gets it (the kept read-back buffers are sized anew).
TEST(Renderer, WithoutDepthTheColourIsTheSameAndDepthStaysEmpty) {
  BoxScene s;
  for (RenderPreset preset : {RenderPreset::Plain, RenderPreset::Report}) {
    RenderOptions no_depth = presetOptions(preset);
    no_depth.read_depth = false;
    const RenderedImages with = sharedRenderer().render(s.scene, s.loaded.view, preset);
    const RenderedImages without = sharedRenderer().render(s.scene, s.loaded.view, no_depth);
    EXPECT_TRUE(with.rgb.data == without.rgb.data) << renderPresetName(preset);
    EXPECT_TRUE(without.depth.data.empty());
    const RenderedImages again = sharedRenderer().render(s.scene, s.loaded.view, preset);
    EXPECT_TRUE(again.rgb.data == with.rgb.data && again.depth.data == with.depth.data) << renderPresetName(preset);
    EXPECT_GT(test::depthMask(again.depth).count, 0);
  }
}

// Reports render pictures at 2 x 2 samples a pixel: allowed only without depth (no centre sample),
// and the picture is the 3 x 3 one up to its edges' blending.
TEST(Renderer, EvenSupersamplingIsForPicturesWithoutDepth) {
  BoxScene s;
  RenderOptions two = presetOptions(RenderPreset::Report);
  two.supersampling = 2;
  EXPECT_THROW(sharedRenderer().render(s.scene, s.loaded.view, two), InputError);
  two.read_depth = false;
  RenderOptions three = two;
  three.supersampling = 3;
  const RenderedImages a = sharedRenderer().render(s.scene, s.loaded.view, two);
  const RenderedImages b = sharedRenderer().render(s.scene, s.loaded.view, three);
  EXPECT_EQ(a.supersampling, 2);
  ASSERT_EQ(a.rgb.data.size(), b.rgb.data.size());
  auto channel = [](const Rgb8& p, int c) { return int(c == 0 ? p.r : c == 1 ? p.g : p.b); };
  double mean_difference = 0;
  int far_apart = 0;  // channels more than 64 levels apart: only possible on an edge
  for (size_t i = 0; i < a.rgb.data.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(channel(a.rgb.data[i], c) - channel(b.rgb.data[i], c));
      mean_difference += d;
      far_apart += d > 64;
    }
  mean_difference /= 3.0 * a.rgb.data.size();
  EXPECT_LT(mean_difference, 1.0);
  EXPECT_LT(far_apart, static_cast<int>(a.rgb.data.size() / 200));
  EXPECT_FALSE(a.rgb.data == b.rgb.data) << "the two sample counts should blend edges differently";
}

TEST(Renderer, SizeOverrideRendersTheSameScaledImage) {
  BoxScene s;
  const CameraView half = cameraViewFromSensor(*s.loaded.model, s.loaded.state, "cam", 320, 240);
  const RenderedImages full = sharedRenderer().render(s.scene, s.loaded.view);
  const RenderedImages small = sharedRenderer().render(s.scene, half);
  ASSERT_EQ(small.rgb.width, 320);
  EXPECT_NEAR(test::depthMask(small.depth).count * 4.0 / test::depthMask(full.depth).count, 1.0, 0.02);
  const Eigen::Vector2d c_full = test::depthMask(full.depth).centroid, c_small = test::depthMask(small.depth).centroid;
  EXPECT_NEAR(((c_small.array() + 0.5) * 2 - 0.5 - c_full.array()).matrix().norm(), 0.0, 1.0);
}

TEST(Renderer, BadSizesAreClearErrorsNotCrashes) {
  BoxScene s;
  CameraView view = s.loaded.view;
  view.intrinsics.width = 0;
  EXPECT_THROW(sharedRenderer().render(s.scene, view), InputError);
  view.intrinsics.width = 20000;
  EXPECT_THROW(sharedRenderer().render(s.scene, view), InputError);
  view.intrinsics.width = 16384;
  view.intrinsics.height = 16384;
  try {
    sharedRenderer().render(s.scene, view);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("16384x16384"), std::string::npos) << e.what();
  }
  RenderOptions bad;
  bad.supersampling = 2;
  EXPECT_THROW(sharedRenderer().render(s.scene, s.loaded.view, bad), InputError);
  EXPECT_THROW(OffscreenContext::create(0, 10), InputError);
  EXPECT_THROW(OffscreenContext::create(10, 16385), InputError);
  // Too wide to supersample: falls back to one sample a pixel instead of failing.
  view.intrinsics = s.loaded.view.intrinsics.scaledTo(6000, 60);
  RenderOptions ss;
  ss.supersampling = 3;
  EXPECT_EQ(sharedRenderer().render(s.scene, view, ss).supersampling, 1);
  // The renderer still works after errors.
  EXPECT_GT(test::depthMask(sharedRenderer().render(s.scene, s.loaded.view).depth).count, 1000);
}

TEST(Renderer, ContextReportsAtLeastGl33) {
  auto ctx = OffscreenContext::create(4, 4);
  int major = 0, minor = 0;
  ASSERT_EQ(std::sscanf(ctx->glVersion().c_str(), "%d.%d", &major, &minor), 2) << ctx->glVersion();
  EXPECT_GE(major * 10 + minor, 33);
  std::cout << "[ info ] OpenGL " << sharedRenderer().glInfo() << "\n";
}

TEST(Renderer, DefaultSceneShowsTheObjectInItsColour) {
  // Whatever object the default scene holds: the free rigid body that belongs to no device.
  const SceneModelPtr model = loadScene(std::string(GRASPSIM_ASSET_DIR) + "/scenes/default.xml");
  int object = -1;
  for (size_t b = 0; b < model->bodies.size(); ++b)
    if (model->bodies[b].kind == BodyKind::Rigid && model->bodies[b].device < 0) object = static_cast<int>(b);
  ASSERT_GE(object, 0) << "default.xml should hold an object";
  const SimState state = makeInitialState(*model);
  const CameraView view = cameraViewFromSensor(*model, state, "overhead");
  const RenderedImages img = sharedRenderer().render(makeRenderScene(*model, state), view);
  // Its upward-facing surface shows the declared colour (within rounding), on a fair patch of pixels.
  const Rgba c = model->bodies[object].geometries[0].color;
  long exact = 0;
  for (const Rgb8& p : img.rgb.data)
    exact += std::abs(p.r - test::toByte(c.r)) <= 1 && std::abs(p.g - test::toByte(c.g)) <= 1 &&
             std::abs(p.b - test::toByte(c.b)) <= 1;
  EXPECT_GT(exact, 100) << "object '" << model->bodies[object].name << "' not seen in its colour";
}

}  // namespace
}  // namespace graspsim::render

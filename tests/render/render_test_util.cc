#include "render_test_util.h"

#include <algorithm>
#include <cmath>

#include "core/io/scene_xml.h"

namespace graspsim::render::test {

Renderer& sharedRenderer() {
  static Renderer renderer;
  return renderer;
}

std::string sceneWithCamera(const std::string& camera_attributes, const std::string& camera_pose_xml,
                            const std::string& bodies_xml) {
  return "<graspsim name=\"render_test\">\n"
         "  <frame name=\"cam_mount\" " + camera_pose_xml + ">\n"
         "    <sensor name=\"cam\" kind=\"camera\" " + camera_attributes + "/>\n"
         "  </frame>\n" + bodies_xml + "\n</graspsim>\n";
}

Loaded loadWithCamera(const std::string& xml) {
  Loaded l;
  l.model = loadSceneString(xml, "render_test.xml", GRASPSIM_ASSET_DIR);
  l.state = makeInitialState(*l.model);
  l.view = cameraViewFromSensor(*l.model, l.state, "cam");
  return l;
}

MaskStats depthMask(const ImageDepth& depth) {
  MaskStats s;
  for (int v = 0; v < depth.height; ++v)
    for (int u = 0; u < depth.width; ++u)
      if (std::isfinite(depth.at(u, v))) {
        ++s.count;
        s.centroid += Eigen::Vector2d(u, v);
      }
  if (s.count > 0) s.centroid /= static_cast<double>(s.count);
  return s;
}

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  // Andrew's monotone chain.
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0) --k;
    hull[k++] = p[i - 1];
  }
  hull.resize(k - 1);
  return hull;
}

double polygonArea(const std::vector<Eigen::Vector2d>& q) {
  double a = 0;
  for (size_t i = 0; i < q.size(); ++i) {
    const auto &p0 = q[i], &p1 = q[(i + 1) % q.size()];
    a += p0.x() * p1.y() - p1.x() * p0.y();
  }
  return 0.5 * std::abs(a);
}

Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& q) {
  double a = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < q.size(); ++i) {
    const auto &p0 = q[i], &p1 = q[(i + 1) % q.size()];
    const double w = p0.x() * p1.y() - p1.x() * p0.y();
    a += w;
    c += w * (p0 + p1);
  }
  return c / (3.0 * a);
}

std::vector<Eigen::Vector2d> projectedBoxCorners(const CameraView& view, const Pose& X_WB, const Vec3& size) {
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                      ((i & 4) ? 0.5 : -0.5) * size.z());
    const PixelPoint px = project(view, X_WB * corner);
    out.emplace_back(px.u, px.v);
  }
  return out;
}

int toByte(double c) { return static_cast<int>(std::lround(255.0 * c)); }

}  // namespace graspsim::render::test

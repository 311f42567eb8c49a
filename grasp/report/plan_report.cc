#include "grasp/report/plan_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace graspsim {

namespace {
cv::Mat toMat(const render::ImageRGB8& img) {
  cv::Mat m(img.height, img.width, CV_8UC3);
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const auto& p = img.at(u, v);
      m.at<cv::Vec3b>(v, u) = cv::Vec3b(p.r, p.g, p.b);  // kept RGB: we convert back the same way
    }
  return m;
}

render::ImageRGB8 fromMat(const cv::Mat& m) {
  render::ImageRGB8 img(m.cols, m.rows);
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u) {
      const auto p = m.at<cv::Vec3b>(v, u);
      img.at(u, v) = {p[0], p[1], p[2]};
    }
  return img;
}

// Blue (low f2D) to red (high), on a log scale between the best and worst shown.
cv::Scalar scoreColour(double score, double lo, double hi) {
  const double t = hi > lo ? std::clamp(std::log(score / lo + 1e-12) / std::log(hi / lo), 0.0, 1.0) : 0.0;
  return cv::Scalar(255 * t, 60, 255 * (1 - t));
}

void text(cv::Mat& m, const std::string& s, int x, int y, double scale = 0.5, cv::Scalar c = {20, 20, 20}) {
  cv::putText(m, s, {x, y}, cv::FONT_HERSHEY_SIMPLEX, scale, c, 1, cv::LINE_AA);
}
}  // namespace

render::ImageRGB8 drawPlanReport(const Perception& p, const PlanResult& plan, const std::string& title) {
  const int W = 640, H = 480, pad = 10, header = 40;
  cv::Mat canvas(header + H + 104, 2 * W + 3 * pad, CV_8UC3, cv::Scalar(245, 245, 245));
  text(canvas, title, pad, 27, 0.7);

  // Left: the camera image with the sub-pixel outline.
  cv::Mat cam = toMat(p.image);
  std::vector<cv::Point> outline;
  for (const auto& q : p.blob.outline_px) outline.emplace_back(int(std::lround(q.x())), int(std::lround(q.y())));
  if (!outline.empty()) cv::polylines(cam, outline, true, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
  cam.copyTo(canvas(cv::Rect(pad, header, W, H)));
  char buf[256];
  std::snprintf(buf, sizeof buf, "camera '%s': blob %.0f px, contour %.1f cm2", p.camera.name.c_str(), p.blob.area_px,
                p.blob.contour.area() * 1e4);
  text(canvas, buf, pad, header + H + 20, 0.45);

  // Right: top view of the bounding volume, 2.5 px per mm around the contour centroid.
  cv::Mat top(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const Vec2 c = plan.volume.contour.size() ? plan.volume.contour.centroid() : Vec2::Zero();
  const double s = 2500;  // px per metre
  auto px = [&](const Vec2& q) { return cv::Point2d(W / 2 + (q.x() - c.x()) * s, H / 2 - (q.y() - c.y()) * s); };
  for (int k = -10; k <= 10; ++k) {  // 2 cm grid
    cv::line(top, px(c + Vec2(k * 0.02, -0.2)), px(c + Vec2(k * 0.02, 0.2)), cv::Scalar(235, 235, 235));
    cv::line(top, px(c + Vec2(-0.2, k * 0.02)), px(c + Vec2(0.2, k * 0.02)), cv::Scalar(235, 235, 235));
  }
  std::vector<cv::Point> poly;
  for (const auto& q : plan.volume.contour.points) poly.push_back(px(q));
  if (!poly.empty()) {
    cv::fillPoly(top, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255, 225, 200), cv::LINE_AA);
    cv::polylines(top, poly, true, cv::Scalar(230, 120, 40), 2, cv::LINE_AA);
  }
  // Candidates: hand centres coloured by score; rejected ones as crosses.
  double lo = 1e300, hi = 0;
  for (const auto& a : plan.ranked) lo = std::min(lo, std::max(a.score, 1e-9)), hi = std::max(hi, a.score);
  for (const auto& a : plan.best_rejected) {
    const auto q = px({a.x, a.y});
    cv::drawMarker(top, q, cv::Scalar(200, 60, 60), cv::MARKER_TILTED_CROSS, 10, 1, cv::LINE_AA);
    for (const auto& f : a.objective.touches)
      cv::line(top, px(f.open_point), px(f.open_point + 0.012 * f.direction), cv::Scalar(230, 170, 170), 1, cv::LINE_AA);
  }
  for (const auto& a : plan.ranked) cv::circle(top, px({a.x, a.y}), 4, scoreColour(std::max(a.score, 1e-9), lo, hi), -1, cv::LINE_AA);
  if (plan.found()) {
    const Approach& a = plan.chosen();
    for (const auto& f : a.objective.touches) {
      cv::circle(top, px(f.open_point), 6, cv::Scalar(40, 40, 40), 2, cv::LINE_AA);
      cv::arrowedLine(top, px(f.open_point), px(f.point), cv::Scalar(30, 30, 200), 2, cv::LINE_AA, 0, 0.08);
      cv::circle(top, px(f.point), 4, cv::Scalar(0, 160, 0), -1, cv::LINE_AA);
      cv::arrowedLine(top, px(f.point), px(f.point + 0.015 * f.normal), cv::Scalar(0, 160, 0), 1, cv::LINE_AA, 0, 0.2);
    }
  }
  cv::line(top, {W - 90, H - 20}, {W - 90 + int(0.02 * s), H - 20}, cv::Scalar(0, 0, 0), 2);
  text(top, "2 cm", W - 80, H - 28, 0.45);
  text(top, "top view (x right, y up)", 8, 20, 0.45, {90, 90, 90});
  top.copyTo(canvas(cv::Rect(2 * pad + W, header, W, H)));
  if (plan.found()) {
    const Approach& a = plan.chosen();
    std::snprintf(buf, sizeof buf, "chosen: x %.3f y %.3f m, theta %.1f deg, phi %.1f deg, f2D %.4f", a.x, a.y,
                  a.theta * 180 / kPi, a.phi * 180 / kPi, a.objective.terms.f2d);
    text(canvas, buf, 2 * pad + W, header + H + 20, 0.45);
    std::snprintf(buf, sizeof buf, "E_orth %.4f  E_F %.4f  E_T %.4f  E_S %.4f", a.objective.terms.orth, a.objective.terms.force,
                  a.objective.terms.torque, a.objective.terms.simultaneous);
    text(canvas, buf, 2 * pad + W, header + H + 40, 0.45);
  } else {
    text(canvas, "no collision-free, reachable approach found", 2 * pad + W, header + H + 20, 0.45, {0, 0, 200});
  }
  // Two lines: one would run into the right column's text.
  std::snprintf(buf, sizeof buf, "%d sampled (%d miss the boundary), %d verified in %.2f s:", plan.evaluated,
                plan.missed_boundary, plan.verified, plan.seconds);
  text(canvas, buf, pad, header + H + 40, 0.45);
  std::snprintf(buf, sizeof buf, "%zu accepted, %d collide, %d unreachable", plan.ranked.size(), plan.rejected_collision,
                plan.rejected_unreachable);
  text(canvas, buf, pad, header + H + 60, 0.45);
  text(canvas, "dots: accepted candidates (blue = low f2D, red = high); x: best rejected; arrows: chosen fingers' closing paths, green: touch points and normals",
       pad, header + H + 88, 0.42, {80, 80, 80});
  return fromMat(canvas);
}

}  // namespace graspsim

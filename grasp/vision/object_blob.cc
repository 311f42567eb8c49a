#include "grasp/vision/object_blob.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

namespace graspsim {

ObjectBlob extractObjectBlob(const render::ImageRGB8& image, const render::ImageRGB8& background,
                             const render::CameraView& camera, const BlobOptions& o) {
  ObjectBlob blob;
  if (image.width != background.width || image.height != background.height || image.empty()) {
    blob.problem = "the image and the background differ in size (or are empty)";
    return blob;
  }
  const int w = image.width, h = image.height;
  // 1. Foreground: colour distance from the empty workspace.
  cv::Mat fg(h, w, CV_8U, cv::Scalar(0));
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const auto& p = image.at(u, v);
      const auto& q = background.at(u, v);
      const double dr = p.r - q.r, dg = p.g - q.g, db = p.b - q.b;
      if (std::sqrt(dr * dr + dg * dg + db * db) > o.color_threshold) fg.at<uint8_t>(v, u) = 255;
    }
  }
  // 2. The largest connected blob.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(fg, labels, stats, centroids, 8, CV_32S);
  int best = -1, best_area = 0;
  for (int k = 1; k < n; ++k) {
    const int area = stats.at<int>(k, cv::CC_STAT_AREA);
    if (area > best_area) best_area = area, best = k;
  }
  if (best < 0 || best_area < o.min_area_px) {
    blob.problem = best < 0 ? "no object in the image (nothing differs from the empty workspace)"
                            : "the largest blob has only " + std::to_string(best_area) + " pixels";
    return blob;
  }
  blob.area_px = best_area;
  blob.centroid_px = {centroids.at<double>(best, 0), centroids.at<double>(best, 1)};
  cv::Mat mask = (labels == best);
  blob.mask = render::ImageRGB8(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (mask.at<uint8_t>(v, u)) blob.mask.at(u, v) = {255, 255, 255};
  // 3. Sub-pixel outline: 0.5 level line of the blurred mask. For a binary edge the blurred
  // field crosses 0.5 halfway between the last object and first table pixel centres.
  cv::Mat field;
  mask.convertTo(field, CV_32F, 1.0 / 255.0);
  if (o.blur_sigma > 0) cv::GaussianBlur(field, field, cv::Size(0, 0), o.blur_sigma);
  std::vector<float> values(field.begin<float>(), field.end<float>());
  const auto loops = levelLines(values, w, h, 0.5f);
  if (loops.empty()) {
    blob.problem = "could not trace the blob's outline";
    return blob;
  }
  blob.outline_px = loops.front();
  // 4. Back-project onto the table plane.
  const Vec3 c = camera.X_WC.translation();
  for (const auto& px : blob.outline_px) {
    const Vec3 d = render::rayDirection(camera, px.x(), px.y());
    if (std::abs(d.z()) < 1e-12) continue;
    const double s = (o.table_height - c.z()) / d.z();
    if (s <= 0) continue;
    const Vec3 p = c + s * d;
    blob.contour.points.emplace_back(p.x(), p.y());
  }
  blob.contour.makeCounterClockwise();
  blob.found = blob.contour.size() >= 3;
  if (!blob.found) blob.problem = "the outline does not project onto the table";
  return blob;
}

}  // namespace graspsim

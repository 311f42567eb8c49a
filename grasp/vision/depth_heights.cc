#include "grasp/vision/depth_heights.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

MeasuredHeights measureObjectHeights(const render::ImageDepth& depth, const ObjectBlob& blob,
                                     const render::CameraView& camera, double table_height) {
  MeasuredHeights out;
  if (!blob.found || blob.mask.width != depth.width || blob.mask.height != depth.height) return out;
  double top = -std::numeric_limits<double>::infinity();
  for (int v = 0; v < depth.height; ++v) {
    for (int u = 0; u < depth.width; ++u) {
      const float d = depth.at(u, v);
      if (blob.mask.at(u, v).r == 0 || !std::isfinite(d)) continue;
      top = std::max(top, render::backProject(camera, u, v, d).z() - table_height);
      ++out.pixels;
    }
  }
  if (out.pixels > 0) out.top = top;
  return out;
}

}  // namespace graspsim

#include "render/camera.h"

#include <cmath>
#include <sstream>

#include "core/common/error.h"

namespace graspsim::render {

CameraIntrinsics CameraIntrinsics::scaledTo(int new_width, int new_height) const {
  CameraIntrinsics K = *this;
  const double sx = static_cast<double>(new_width) / width, sy = static_cast<double>(new_height) / height;
  K.width = new_width;
  K.height = new_height;
  K.fx = fx * sx;
  K.fy = fy * sy;
  // Scale about the image's outer edge (-0.5), not about pixel 0's centre.
  K.cx = (cx + 0.5) * sx - 0.5;
  K.cy = (cy + 0.5) * sy - 0.5;
  return K;
}

void CameraIntrinsics::validate(const std::string& what, const SourceLoc& where) const {
  auto fail = [&](const std::string& message) {
    if (where.file.empty()) throw InputError(SourceLoc{what, 0}, message);
    throw InputError(where, what + ": " + message);
  };
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    std::ostringstream out;
    out << "image size " << width << "x" << height << " is not in 1.." << kMaxImageSide << " per side";
    fail(out.str());
  }
  if (!(fx > 0 && fy > 0 && std::isfinite(fx) && std::isfinite(fy))) fail("focal lengths must be > 0");
  if (!std::isfinite(cx) || !std::isfinite(cy)) fail("principal point must be finite");
  if (!(near > 0 && far > near && std::isfinite(far))) fail("need 0 < near < far");
}

CameraView cameraViewFromSensor(const SceneModel& model, const SimState& state, int sensor, int width, int height) {
  GRASPSIM_CHECK(sensor >= 0 && sensor < static_cast<int>(model.sensors.size()), "sensor index out of range");
  GRASPSIM_CHECK(state.X_WF.size() == model.frames.size(), "state.X_WF not computed (run forwardKinematics)");
  const Sensor& s = model.sensors[sensor];
  const auto* params = std::get_if<CameraParams>(&s.params);
  if (!params) throw InputError(s.loc, "sensor '" + s.name + "' is a " + sensorKindName(s.kind) + ", not a camera");

  CameraView view;
  view.name = s.name;
  CameraIntrinsics& K = view.intrinsics;
  K.width = params->width;
  K.height = params->height;
  K.fx = params->fx;
  K.fy = params->fy;
  K.cx = params->cx;
  K.cy = params->cy;
  K.near = params->near;
  K.far = params->far;
  if (width < 0 || height < 0)
    throw InputError(s.loc, "camera '" + s.name + "': width and height overrides must be positive");
  if (width > 0 || height > 0) {
    if (width == 0) width = static_cast<int>(std::lround(static_cast<double>(height) * K.width / K.height));
    if (height == 0) height = static_cast<int>(std::lround(static_cast<double>(width) * K.height / K.width));
    K = K.scaledTo(width, height);
  }
  K.validate("camera '" + s.name + "'", s.loc);
  view.X_WC = state.X_WF[s.frame] * s.X_FS;
  return view;
}

CameraView cameraViewFromSensor(const SceneModel& model, const SimState& state, const std::string& sensor_name,
                                int width, int height) {
  const int index = model.findSensor(sensor_name);
  if (index < 0) {
    std::string cameras;
    for (const auto& s : model.sensors)
      if (s.kind == SensorKind::Camera) cameras += (cameras.empty() ? "'" : ", '") + s.name + "'";
    throw InputError(SourceLoc{model.source, 0}, "no sensor named '" + sensor_name + "'; cameras in this scene: " +
                                                     (cameras.empty() ? std::string("none") : cameras));
  }
  return cameraViewFromSensor(model, state, index, width, height);
}

PixelPoint project(const CameraView& view, const Vec3& p_W) {
  const Vec3 p_C = view.X_WC.inverse() * p_W;
  const CameraIntrinsics& K = view.intrinsics;
  PixelPoint px;
  px.depth = p_C.z();
  if (p_C.z() > 0) {
    px.u = K.fx * p_C.x() / p_C.z() + K.cx;
    px.v = K.fy * p_C.y() / p_C.z() + K.cy;
  }
  return px;
}

Vec3 backProject(const CameraView& view, double u, double v, double depth) {
  const CameraIntrinsics& K = view.intrinsics;
  const Vec3 p_C((u - K.cx) / K.fx * depth, (v - K.cy) / K.fy * depth, depth);
  return view.X_WC * p_C;
}

Vec3 rayDirection(const CameraView& view, double u, double v) {
  const CameraIntrinsics& K = view.intrinsics;
  return view.X_WC.linear() * Vec3((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0).normalized();
}

bool inImage(const CameraIntrinsics& K, double u, double v) {
  return u >= -0.5 && u < K.width - 0.5 && v >= -0.5 && v < K.height - 0.5;
}

Eigen::Matrix4d clipFromCamera(const CameraIntrinsics& K) {
  // Window x of pixel u's centre is u + 0.5, so x_ndc = 2 (u + 0.5) / W - 1 with u = fx x/z + cx;
  // multiplying by w_clip = z gives the linear rows below. Same for y, without GL's usual flip.
  const double W = K.width, H = K.height, n = K.near, f = K.far;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2 * K.fx / W;
  P(0, 2) = (2 * K.cx + 1) / W - 1;
  P(1, 1) = 2 * K.fy / H;
  P(1, 2) = (2 * K.cy + 1) / H - 1;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2 * f * n / (f - n);
  P(3, 2) = 1;
  return P;
}

}  // namespace graspsim::render

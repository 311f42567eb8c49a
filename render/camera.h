// The pinhole camera model shared by the renderer, the tests and the planner's back-projection.
//
// Convention (OpenCV, as declared in the scene format): the camera frame C looks along +z, x to
// the right of the image, y down. A point p_C projects to
//     u = fx * x / z + cx,   v = fy * y / z + cy
// and pixel (u, v) with integer u, v is the CENTRE of column u, row v; pixel (0, 0) covers
// [-0.5, 0.5) x [-0.5, 0.5). Depth means camera z (along the optical axis), not ray length.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/common/math.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim::render {

// Largest image side the renderer accepts (OSMesa's and llvmpipe's framebuffer limit).
constexpr int kMaxImageSide = 16384;

struct CameraIntrinsics {
  int width = 640, height = 480;  // [px]
  double fx = 500, fy = 500;      // focal lengths [px]
  double cx = 319.5, cy = 239.5;  // principal point [px], pixel-centre convention above
  double near = 0.05, far = 5.0;  // clip distances along camera z [m]

  // The same camera at another resolution: the image plane is stretched so every ray keeps its
  // place in the picture (pixel edges -0.5 and width-0.5 stay the image borders).
  CameraIntrinsics scaledTo(int new_width, int new_height) const;
  // Throws InputError naming `what` (e.g. "camera 'overhead'"), at `where` when given (the sensor's
  // declaration), for a size outside 1..kMaxImageSide, non-positive focal lengths or bad clip distances.
  void validate(const std::string& what, const SourceLoc& where = {}) const;
};

// A camera placed in the world: intrinsics plus the pose X_WC of its optical frame.
struct CameraView {
  std::string name;  // for messages
  CameraIntrinsics intrinsics;
  Pose X_WC = Pose::Identity();
};

// The view of a camera sensor declared in the scene, at the state's frame poses (state.X_WF must be
// up to date, as makeInitialState/forwardKinematics leave it). width/height 0 keep the declared
// size; when only one is given the other follows the declared aspect ratio. Throws InputError when
// the sensor is not a camera or the size is bad.
CameraView cameraViewFromSensor(const SceneModel& model, const SimState& state, int sensor, int width = 0,
                                int height = 0);
// Same by name; an unknown name lists the scene's cameras in the message.
CameraView cameraViewFromSensor(const SceneModel& model, const SimState& state, const std::string& sensor_name,
                                int width = 0, int height = 0);

struct PixelPoint {
  double u = 0, v = 0;  // image coordinates [px] (meaningful only when depth > 0)
  double depth = 0;     // camera z [m]; <= 0 means behind the camera
};

// Where a world point appears in the image, and its depth.
PixelPoint project(const CameraView& view, const Vec3& p_W);
// The world point seen at (u, v) whose camera z equals `depth` (inverse of project).
Vec3 backProject(const CameraView& view, double u, double v, double depth);
// Unit direction in the world of the ray through pixel (u, v).
Vec3 rayDirection(const CameraView& view, double u, double v);
// Whether (u, v) falls on the image: u in [-0.5, width - 0.5), v likewise.
bool inImage(const CameraIntrinsics& K, double u, double v);

// The GL clip-space matrix for camera-frame points (OpenCV axes, not GL's), built exactly from the
// intrinsics so that the rasterised pixel centres agree with project(): after the perspective
// divide and the viewport transform to width x height, window pixel (u, v) is image pixel (u, v),
// i.e. window row v is image row v and glReadPixels returns rows top first. The y flip this implies
// reverses triangle winding, so the renderer does not cull. z maps near..far to NDC -1..1.
Eigen::Matrix4d clipFromCamera(const CameraIntrinsics& K);

}  // namespace graspsim::render

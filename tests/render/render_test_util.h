// Helpers shared by the render tests: one renderer per test process (creating a GL context and
// compiling shaders costs ~0.1 s), image statistics, and analytic polygon measures.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/scene/model.h"
#include "core/scene/state.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/renderer.h"

namespace graspsim::render::test {

Renderer& sharedRenderer();

// A scene file's text with one camera "cam" (on frame "cam_mount" at pose `camera_pose_xml`,
// e.g. pos="0 0 1" rpy="3.14159265358979 0 0") and the given body elements.
std::string sceneWithCamera(const std::string& camera_attributes, const std::string& camera_pose_xml,
                            const std::string& bodies_xml);

struct Loaded {
  SceneModelPtr model;
  SimState state;
  CameraView view;
};
Loaded loadWithCamera(const std::string& xml);

// Pixels with finite depth: count and centroid (u, v).
struct MaskStats {
  long count = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};
MaskStats depthMask(const ImageDepth& depth);

// Convex hull (counter-clockwise) of 2D points, and a simple polygon's area and area centroid.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);
Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon);

// The 8 corners of a box of full size `size` at pose X_WB, projected into the view.
std::vector<Eigen::Vector2d> projectedBoxCorners(const CameraView& view, const Pose& X_WB, const Vec3& size);

// round(255 c), the 8-bit value a colour channel c in [0, 1] must render to.
int toByte(double c);

}  // namespace graspsim::render::test

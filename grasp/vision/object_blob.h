// Step 1.1 of the method: find the unknown object in the overhead camera image as a 2D blob and
// turn its outline into a polygon on the table, in metres.
//
// Segmentation compares the image with the known appearance of the empty workspace (a background
// image: the robot cell rendered without the object, which the robot knows) and keeps pixels that
// differ in colour, so shading of the table or the robot does not matter; the largest connected
// blob is the object. Its outline is extracted with sub-pixel precision as the 0.5 level line of
// the lightly blurred mask (marching squares), then every outline point is back-projected through
// the camera onto the table plane z = 0.
#pragma once

#include <string>
#include <vector>

#include "grasp/planning/contour.h"
#include "render/camera.h"
#include "render/image.h"

namespace graspsim {

struct BlobOptions {
  double color_threshold = 40;  // [0..441] RGB distance from the background that marks the object
  int min_area_px = 20;         // smaller blobs are noise
  double blur_sigma = 0.8;      // [px] before the sub-pixel level line
  double table_height = 0.0;    // [m] plane the outline is back-projected to
};

struct ObjectBlob {
  bool found = false;
  std::string problem;               // why nothing was found
  double area_px = 0;                // pixel count of the blob
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> outline_px;  // sub-pixel outline, image coordinates
  Contour2D contour;                 // back-projected to the table [m], counter-clockwise
  render::ImageRGB8 mask;            // the segmented blob (white), for reports
};

ObjectBlob extractObjectBlob(const render::ImageRGB8& image, const render::ImageRGB8& background,
                             const render::CameraView& camera, const BlobOptions& options = {});

// The sub-pixel level line of a scalar field at `level` (marching squares), as closed loops in
// pixel coordinates; the longest loop first.
std::vector<std::vector<Eigen::Vector2d>> levelLines(const std::vector<float>& field, int width, int height, float level);

}  // namespace graspsim

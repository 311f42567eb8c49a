// The depth planner mode's measurement (docs/approach-objective.md, "Heights"): how high the object
// stands, from the overhead camera's metric depth image over the object's blob. Every blob pixel
// with a depth is back-projected through the camera; the object's top is the highest of those
// points above the table. The renderer's depth is the centre sample of each pixel (never an
// average across an edge), so no height is invented between the object and the table.
#pragma once

#include "grasp/planning/approach_planner.h"
#include "grasp/vision/object_blob.h"
#include "render/camera.h"
#include "render/image.h"

namespace graspsim {

// Heights above the plane z = table_height [m]. A blob without any depth gives pixels = 0.
MeasuredHeights measureObjectHeights(const render::ImageDepth& depth, const ObjectBlob& blob,
                                     const render::CameraView& camera, double table_height = 0.0);

}  // namespace graspsim

// The planning report image: the camera image with the extracted contour, and a top view of the
// bounding volume with the candidates coloured by f2D, the best rejected ones and the chosen
// approach's fingers (open points, closing directions, touch points and normals).
#pragma once

#include <string>

#include "grasp/planning/approach_planner.h"
#include "grasp/trial/perception.h"

namespace graspsim {

render::ImageRGB8 drawPlanReport(const Perception& perception, const PlanResult& plan, const std::string& title);

}  // namespace graspsim

// Where the object stands on the table in a trial (docs/placements.md): its support pose turned
// about the vertical and moved across the table, given explicitly (graspsim trial --x --y --yaw)
// or drawn per seed from a campaign's region (`placements`). Every placement is checked before the
// trial uses it: the object wholly on the table top, wholly inside the overhead camera's image,
// touching nothing but the table with the robot at home.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/collision/collision_world.h"
#include "core/common/math.h"
#include "core/scene/model.h"
#include "core/scene/state.h"
#include "grasp/results/trial_result.h"

namespace graspsim {

// The region the default placements are drawn from, and why (docs/placements.md derives it):
// the LWA3's shoulder is at (-0.45, 0, 0.40); with the SDH palm-down at grasp height its wrist is
// about as high, and the planner finds grasps of a box at every yaw for x in [-0.10, 0.10] and
// |y| <= 0.20, never at x >= 0.15 (out of reach) or x <= -0.15 on the axis (the hand folds onto
// the forearm). The camera (1 m up, fovy 0.6 rad, 640 x 480) sees +-0.41 m x +-0.31 m of the
// table, +-0.37 m x +-0.28 m at zmax = 0.10 m: |y| <= 0.12 leaves room for the object's extent.
constexpr double kPlacementXMin = -0.10, kPlacementXMax = 0.10;  // [m]
constexpr double kPlacementYMin = -0.12, kPlacementYMax = 0.12;  // [m]

// A campaign's placements: `count` per object, support mode and case, drawn per seed.
struct PlacementSampling {
  int count = 1;
  double x_min = kPlacementXMin, x_max = kPlacementXMax;  // [m] of the centre of mass
  double y_min = kPlacementYMin, y_max = kPlacementYMax;  // [m]
  double yaw_min = -kPi, yaw_max = kPi;                   // [rad]
  bool first_centred = true;  // placement 0 is the table centre, yaw 0: the paper's setting
  void validate() const;      // InputError naming the field
};

// The support pose X_centre (centre of mass above the table centre) at placement p.
Pose placedPose(const ObjectPlacement& p, const Pose& X_centre);

// The placement checks against one scene, the robot at home.
class PlacementCheck {
 public:
  // `home`: the scene's state with the robot at home (the object's pose in it is replaced).
  PlacementCheck(SceneModelPtr model, int object, SimState home, const std::string& camera = "overhead");
  ~PlacementCheck();
  // What is wrong with the object at X_WO ("" when nothing is): off the table, out of the
  // camera's image, or touching something other than the table.
  std::string problem(const Pose& X_WO) const;

 private:
  SceneModelPtr model_;
  int object_;
  SimState home_;
  std::string camera_;
  std::vector<Vec3> points_B_;  // the object's hull points in its body frame
  Eigen::AlignedBox2d table_top_;  // [m] xy extent of the table's top face (z = 0)
  BodySet table_;                  // the bodies whose geometry forms the table top
  std::unique_ptr<CollisionWorld> world_;
};

// Placement `index` for `object` under seed `seed`: the centre when the sampling says so for
// index 0, otherwise the first draw from the region that passes `check`. The draws depend only on
// (seed, object, index), so the same campaign and seed give the same placements bit for bit
// whatever the order or number of workers, and every support mode and case of an object share
// them (unless a support mode's footprint refuses a draw). Throws InputError when no draw passes.
ObjectPlacement samplePlacement(const PlacementSampling& sampling, uint64_t seed, const std::string& object, int index,
                                const Pose& X_centre, const PlacementCheck& check);

}  // namespace graspsim

// An object's support modes as every trial uses them, whatever its engine (docs/support-poses.md):
// the quasi-static resting poses of its convex hull (support_poses.h), merged when they are the
// same pose up to the object's symmetry (pose_symmetry.h), each checked by letting it settle in
// one reference engine; the modes that tip over there are dropped. Computed once per object and
// stored next to it (support_modes_file.h).
#pragma once

#include <string>
#include <vector>

#include "core/common/math.h"
#include "core/scene/model.h"

namespace graspsim {

// The engine whose settling decides which quasi-static poses are real resting poses. ODE: the
// default campaign's engine, and the one whose settling agreed best with the quasi-static model.
inline constexpr const char* kSupportReferenceEngine = "ode";

struct SupportMode {
  int rank = 0;                   // 0 = most probable
  Pose X_WB = Pose::Identity();   // quasi-static pose: support face on z = 0, COM above (0, 0)
  double probability = 0;         // quasi-static, summed over the symmetric copies merged into it
  Vec3 face_normal_B = -Vec3::UnitZ();  // support face's outward normal in the body frame
  int faces = 1;                  // hull faces in its resting family
  int copies = 1;                 // poses equal to it up to yaw that were merged into it
  double com_height = 0;          // [m] of the COM above the table
  double height = 0;              // [m] of the object's top above the table
  double settle_rotation = 0;     // [rad] how much it turned when released in the reference engine
  double settle_shift = 0;        // [m] how far it moved there
};

// A quasi-static pose that is not a mode, and why.
struct DroppedPose {
  double probability = 0;
  Vec3 face_normal_B = -Vec3::UnitZ();
  std::string reason;  // "tipped over in ode (rotated 0.61 rad, moved 12 mm)"
};

struct ObjectSupportModes {
  std::string object;            // the body's name
  std::string geometry_key;      // supportGeometryKey() of the geometry they were computed from
  std::string reference_engine;  // kSupportReferenceEngine
  std::vector<SupportMode> modes;
  std::vector<DroppedPose> dropped;
};

// A fingerprint of everything the modes depend on: the body's hull points, COM and mass, and the
// algorithm's version. A stored file whose key differs is stale.
std::string supportGeometryKey(const SceneModel& model, int body);

// Height of the body's highest point in a pose.
double bodyTopHeight(const SceneModel& model, int body, const Pose& X_WB);

// The modes of `body` in `model` (a scene with the table; other bodies stay at their initial
// state while it settles). Throws InputError as computeSupportPoses does.
ObjectSupportModes computeObjectSupportModes(const SceneModelPtr& model, int body, double settle_time = 1.0);

}  // namespace graspsim

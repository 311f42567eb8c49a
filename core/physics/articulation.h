// How the bodies of a scene hang together, as the engines need it: which joint constraints to
// create between which bodies, and where. Shared by every backend so they agree exactly, and used
// above the engine to read joint positions back from body poses.
#pragma once

#include <vector>

#include "core/scene/model.h"

namespace graspsim {

// A joint whose child is a rigid body: the engine must create it as a constraint.
struct JointAttachment {
  int joint = -1;
  int parent_body = -1;  // -1: the world
  int child_body = -1;
  Pose X_PJ = Pose::Identity();  // joint frame at q = 0 in the parent body frame (world if none);
                                 // the joint frame coincides with the child body frame at q = 0
  Vec3 axis_J = Vec3::UnitZ();   // unit axis in the joint (= child) frame
};

// A rigid body welded (no joint) to another body or the world: a fixed constraint.
struct WeldAttachment {
  int parent_body = -1;  // -1: the world
  int child_body = -1;
  Pose X_PC = Pose::Identity();  // child body frame in the parent body frame
};

struct Articulation {
  std::vector<JointAttachment> joints;  // in model joint order, only those with rigid children
  std::vector<WeldAttachment> welds;
  std::vector<int> joint_attachment;    // (njoint) index into `joints`, or -1
};

Articulation describeArticulation(const SceneModel& model);

// Every body's pose with all joints at q = 0 (not clamped into their limits) and floating frames
// at their declared poses: the configuration at which JointAttachment::X_PJ holds exactly, in
// which engines place jointed bodies so that their joint position 0 is ours.
std::vector<Pose> zeroConfigurationPoses(const SceneModel& model);

// Joint position and velocity from the two bodies' world states (the inverse of forward
// kinematics for one joint). Revolute angles are in (-pi, pi] relative to the zero position.
double jointPositionFromPoses(const SceneModel& model, const JointAttachment& a, const Pose& X_WP, const Pose& X_WC);
double jointVelocityFromTwists(const SceneModel& model, const JointAttachment& a, const Pose& X_WP,
                               const Vec3& w_WP, const Vec3& v_WPo, const Pose& X_WC, const Vec3& w_WC,
                               const Vec3& v_WCo);

}  // namespace graspsim

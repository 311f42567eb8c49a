// The grasp scene of the engine group (bench/sdh_grasp.xml): the SDH, mounted fixed above the
// table, closes on a block under PD joint control. Every side (graspsim on Bullet/ODE, raw
// Bullet, raw ODE, MuJoCo) runs the same episode from the same compiled model and computes its
// joint efforts with the same PdController from its own joint readings.
#pragma once

#include <memory>
#include <string>

#include "core/control/pd_controller.h"
#include "core/physics/physics_config.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim::bench {

struct GraspScene {
  SceneModelPtr model;
  PhysicsConfig config;  // engine unset; dt, iterations, contact model as graspsim's defaults
  SimState initial;      // hand open, forward kinematics current
  int device = -1;       // the hand
  int object = -1;       // the block's body
  int table = -1;        // the table's body
  long steps = 0;        // of one episode
  std::vector<int> fingers;  // proximal and distal joints, reported in the sanity check

  static GraspScene load();      // bench/sdh_grasp.xml: the hand mounted fixed, the episode closes
  static GraspScene loadLift();  // bench/sdh_grasp_lift.xml: close, lift 10 cm at 5 cm/s, hold 1 s

  // The lift (loadLift): the palm's body, on a floating frame, -1 when the hand is mounted fixed.
  int palm = -1;
  Pose X_W_palm0 = Pose::Identity();  // the palm's pose at the start
  double lift_start = 0;   // [s] when the palm starts rising (the close is over)
  double lift_height = 0;  // [m]
  double lift_speed = 0;   // [m/s]; then held at the top until the episode ends
  // The palm's commanded pose and (world) velocity at time t: up along world z during the lift.
  Pose palmPose(double t) const;
  Vec3 palmVelocity(double t) const;
  // The hand's controller (stable gains for a control period of dt), references at time t: a
  // linear ramp from the open pose to a pose past the block's faces, then held (squeezing).
  PdController controller() const;
  void setReferences(PdController& pd, double t) const;
};

// What one side reports at the end of an episode.
struct GraspEnd {
  VecX q;                 // (njoint)
  int hand_contacts = 0;  // contact points between the hand and the block in the last step
  Vec3 object_com = Vec3::Zero();  // [m]
  Vec3 palm_origin = Vec3::Zero();  // [m] (the lift scene's palm; zero when the hand is mounted fixed)
};

// One side: built (untimed), then stepped through the episode (timed).
class GraspSide {
 public:
  virtual ~GraspSide() = default;
  virtual void step() = 0;  // controller + one physics step
  virtual GraspEnd end() const = 0;
};

// MuJoCo (bench/mujoco_reference.cc). writeMujocoScene writes the scene as MJCF; false with `why`
// when MuJoCo was not found at build time. makeMujocoSide loads that file (mj_loadXML).
bool writeMujocoScene(const GraspScene& scene, const std::string& mjcf_path, std::string& why);
std::unique_ptr<GraspSide> makeMujocoSide(const GraspScene& scene, const std::string& mjcf_path);
// The close-lift-hold scene as MJCF for the raw side: the model the mujoco engine loads
// (MjcfTarget::Engine: the floating palm a free 10^6 kg body, which makeMujocoSide drives by PD
// through qfrc_applied), not `graspsim export --mjcf`'s, where it is a mocap body: a mocap body
// has no velocity, so fingers on it cannot carry the block up by friction.
bool writeMujocoLiftScene(const GraspScene& scene, const std::string& mjcf_path, std::string& why);

// graspsim's Simulator on `engine`, driven as a trial drives it (bench_hand.cc).
std::unique_ptr<GraspSide> makeGraspsimSide(const GraspScene& scene, const std::string& engine);
std::string mujocoVersion();  // "" when not built with MuJoCo

}  // namespace graspsim::bench

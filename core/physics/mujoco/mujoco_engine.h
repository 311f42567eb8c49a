// The MuJoCo backend of PhysicsEngine (contract: core/physics/README.md; mapping: README.md here).
// Private to this folder: it includes MuJoCo headers; the rest of graspsim reaches the engine only
// through the registry (engine_registry.h), under the name "mujoco".
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "core/physics/mjcf_layout.h"
#include "core/physics/mujoco/mujoco_runtime.h"
#include "core/physics/physics_engine.h"

namespace graspsim {

// Where one graspsim body lives in the compiled mjModel.
struct MjBodyIds {
  int body = -1;  // MuJoCo body id
  int qpos = -1;  // address of its own joint's coordinates (free or hinge/slide), -1: none
  int dof = -1;   // address of its own joint's velocities, -1: none
  int nq = 0, nv = 0;
  bool moves = false;  // it or a MuJoCo body it is nested in has degrees of freedom
};

// A MuJoCo geom's origin in the SceneModel.
struct MjGeomOrigin {
  int body = -1;
  int geom = -1;  // index in the body's geometries
};

class MujocoEngine final : public PhysicsEngine {
 public:
  MujocoEngine(SceneModelPtr model, const PhysicsConfig& config);

 private:
  void DoSetBodyStates(const std::vector<BodyState>& states) override;
  void DoGetBodyStates(std::vector<BodyState>& states) const override;
  void DoStep(const StepInput& input) override;
  void DoGetContacts(ContactList& contacts) const override;
  EngineCapabilities DoCapabilities() const override;

  void findIds();
  bool setBodyState(int b, const BodyState& s, const std::vector<BodyState>& all);
  BodyState bodyState(int b) const;
  void applyInputs(const StepInput& input);
  void applyWrenches();
  void placeKinematicBodies(const StepInput& input);
  bool checkWarnings();
  void checkRigidStates();
  void poison(int b);
  void freezePoisoned(bool after_step);
  void forwardToNextStep();
  void forwardGuarded();
  void finishStep();
  void fail(const MujocoFailure& e);

  MjLayout layout_;
  MjModelPtr mj_model_;
  MjDataPtr mj_data_;
  std::vector<MjBodyIds> ids_;           // (nbody)
  std::vector<MjGeomOrigin> geom_origin_;  // (MuJoCo ngeom)
  std::vector<BodyState> kinematic_;      // (nbody) last pose and velocity given to each kinematic body
  // A body whose state stopped being finite or sane (and its subtree): reported as NaN, held
  // still inside MuJoCo (its coordinates restored after each step), revived by a finite
  // setBodyStates(). MuJoCo itself would reset the whole mjData on a bad number, hiding it.
  std::vector<char> poisoned_;            // (nbody)
  std::vector<mjtNum> qpos_before_, qvel_before_;  // state at the start of the current step
  std::vector<mjtNum> qvel_forward_;  // qvel the first half of the next step was computed with
  ContactList contacts_;
  // (6 MuJoCo nbody) scratch of applyInputs: each body's wrench at its COM (force, torque), and as
  // a spatial force about its tree's reference point summed over its subtree (torque, force).
  std::vector<mjtNum> wrench_, spatial_;              // of the last step (its start), with the forces applied in it
  std::array<int, mjNWARNING> warnings_{};  // MuJoCo's warning counters as last seen
  bool failed_ = false;  // MuJoCo raised an error: every state is NaN from then on
};

}  // namespace graspsim

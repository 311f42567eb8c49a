// The free-space part of the approach: how long the arm can follow its path before anything of
// the robot could touch a body the engine makes contacts with, so that part is moved kinematically
// without stepping the physics (TrialConfig::free_space_kinematic; docs/method.md "Evaluation",
// docs/performance.md "The free-space approach").
#pragma once

#include "core/control/joint_trajectory.h"
#include "grasp/trial/trial_phases.h"

namespace graspsim {

struct FreeSpaceOptions {
  // [s] the path is checked at this interval (the recording's default frame period).
  double check_period = 0.01;
  // [s] full dynamics start at least this long before the first check interval in which a contact
  // is possible: the object, frozen at its support pose until then, settles on the table (its
  // contact spring's time constant is a few ms) and the finger PD reaches steady tracking of the
  // moving palm before anything touches.
  double lead_time = 0.1;
  // [m] the engine's contact distance (PhysicsConfig::contact.margin): contacts are made this far
  // out, so the gap must exceed it.
  double contact_margin = 0.001;
};

// How many physics steps of dt [s] from the start of `path` (arm joint positions over time, the
// robot otherwise as in `start`) can be taken without dynamics: the path is sampled every
// check_period, and an interval is free when the robot's distance to every body it could touch
// (the object and anything else with a rigid body on one side of the pair: the hand's finger
// links against the table too) exceeds twice the largest displacement of any robot point over
// the interval plus the contact margin. The count ends lead_time before the first interval that
// is not free, and is 0 when that is within lead_time of the start.
long freeSpaceSteps(const TrialSetup& setup, const SimState& start, const JointTrajectory& path, double dt,
                    const FreeSpaceOptions& options = {});

}  // namespace graspsim

// The grasp controllers of the method's Step 2 behind one interface, and the one place that picks
// them: with all of b1, b2, b3 zero (case 1) the controller is a ClosingMotion alone and is never
// given the tactile arrays, so it cannot read them; with any weight (case 2, or case 0 with
// weights) it is the TactileGraspController, the same closing motion plus eq. 5 on the tilts.
#pragma once

#include <memory>

#include "grasp/control/hand_interface.h"
#include "grasp/control/tactile_control_params.h"
#include "grasp/control/tactile_interface.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

enum class GraspPhase { Closing, WaitingForOthers, Controlling, Done, TimedOut };
const char* graspPhaseName(GraspPhase p);

class GraspController {
 public:
  virtual ~GraspController() = default;
  // Start closing from the hand's current reading (phi and the approach's pre-shape as they are).
  virtual void start(const HandInterface& hand) = 0;
  // One control period: reads the hand (and, with eq. 5, the pads) and commands the finger
  // joints' targets. dt: the control period [s].
  virtual void update(HandInterface& hand, double dt) = 0;
  virtual GraspPhase phase() const = 0;
  bool finished() const { return phase() == GraspPhase::Done || phase() == GraspPhase::TimedOut; }
};

// The controller for `params` (validated): case 1 (no weights) never receives `tactile`.
std::unique_ptr<GraspController> makeGraspController(const HandModel& hand, const TactileInterface& tactile,
                                                     const TactileControlParams& params);

}  // namespace graspsim

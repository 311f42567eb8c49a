// The grasp controllers of the method's Step 2 behind one interface, and the one place that picks
// them: with all of b1, b2, b3 zero (case 1) the controller is a ClosingMotion alone and is never
// given the tactile arrays, so it cannot read them; with any weight (case 2, or case 0 with
// weights) it is the TactileGraspController, the same closing motion plus eq. 5 on the tilts.
#pragma once

#include <memory>

#include "core/control/pd_controller.h"
#include "core/sensors/tactile_array.h"
#include "grasp/control/tactile_control_params.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

enum class GraspPhase { Closing, WaitingForOthers, Controlling, Done, TimedOut };
const char* graspPhaseName(GraspPhase p);

class GraspController {
 public:
  virtual ~GraspController() = default;
  // Start closing from the current state (phi and the approach's pre-shape as they are).
  virtual void start(const SimState& state, const PdController& pd) = 0;
  // One control period: sets the finger joints' PD references. dt: the control period [s].
  virtual void update(const SimState& state, double dt, PdController& pd) = 0;
  virtual GraspPhase phase() const = 0;
  bool finished() const { return phase() == GraspPhase::Done || phase() == GraspPhase::TimedOut; }
};

// What a controller may read of the tactile arrays: the current frame of a pad, by the model's
// sensor index (null when the scene has no such array).
class TactileReadings {
 public:
  virtual ~TactileReadings() = default;
  virtual const TactileFrame* frame(int sensor) const = 0;
};

// The readings of a TactileSystem (the trial's arrays).
class TactileSystemReadings : public TactileReadings {
 public:
  TactileSystemReadings(const SceneModel& model, const TactileSystem& tactile) : model_(model), tactile_(tactile) {}
  const TactileFrame* frame(int sensor) const override;

 private:
  const SceneModel& model_;
  const TactileSystem& tactile_;
};

// The controller for `params` (validated): case 1 (no weights) never receives `tactile`.
std::unique_ptr<GraspController> makeGraspController(const HandModel& hand, const TactileReadings& tactile,
                                                     const TactileControlParams& params);

}  // namespace graspsim

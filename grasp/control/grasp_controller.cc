#include "grasp/control/grasp_controller.h"

#include "grasp/control/closing_motion.h"
#include "grasp/control/joint_rest.h"
#include "grasp/control/tactile_grasp_controller.h"

namespace graspsim {

const char* graspPhaseName(GraspPhase p) {
  switch (p) {
    case GraspPhase::Closing: return "closing";
    case GraspPhase::WaitingForOthers: return "waiting_for_others";
    case GraspPhase::Controlling: return "controlling";
    case GraspPhase::Done: return "done";
    case GraspPhase::TimedOut: return "timed_out";
  }
  return "?";
}

namespace {

// Case 1: keep closing after the touch. Joint states only; it is done when every finger joint is
// blocked: at rest for stopped_time (JointRest) with its reference at its squeeze lead.
class ClosingController : public GraspController {
 public:
  ClosingController(const HandModel& hand, const TactileControlParams& params)
      : hand_(hand), p_(params), motion_(hand, params),
        rest_(motion_.fingerJoints(), params.stopped_speed, params.stopped_time) {}

  void start(const HandInterface& hand) override {
    motion_.start(hand);
    rest_.reset();
    phase_ = GraspPhase::Closing;
    elapsed_ = 0;
  }

  // Once finished, the references stay where they are (the PD keeps squeezing through the lift
  // and hold), as for the tactile controller.
  void update(HandInterface& hand, double dt) override {
    if (finished()) return;
    const SimState& state = hand.reading();
    elapsed_ += dt;
    for (int i = 0; i < hand_.numFingers(); ++i) motion_.advance(state, dt, i, true);
    const bool at_rest = rest_.update(state, dt);
    if (at_rest && motion_.allAtLead(state)) phase_ = GraspPhase::Done;
    else if (elapsed_ > p_.timeout) phase_ = GraspPhase::TimedOut;
    motion_.command(hand);
  }

  GraspPhase phase() const override { return phase_; }

 private:
  const HandModel& hand_;
  TactileControlParams p_;
  ClosingMotion motion_;
  JointRest rest_;
  GraspPhase phase_ = GraspPhase::Closing;
  double elapsed_ = 0;  // [s]
};

}  // namespace

std::unique_ptr<GraspController> makeGraspController(const HandModel& hand, const TactileInterface& tactile,
                                                     const TactileControlParams& params) {
  params.validate();
  if (!params.usesTactile()) return std::make_unique<ClosingController>(hand, params);
  return std::make_unique<TactileGraspController>(hand, tactile, params);
}

}  // namespace graspsim

// The grasp controller's parameters (docs/method.md, Step 2): the objective's weights and the
// closing motion's speeds, efforts and stopping rule. Campaigns and results carry them.
#pragma once

namespace graspsim {

struct TactileControlParams {
  double b1 = 0, b2 = 0, b3 = 0;      // objective weights (case 1: 0 0 0; case 2: 0 1 0)
  double closing_speed = 0.5;         // [rad/s] proximal; distal at distal_ratio of it
  double distal_ratio = 0.5;
  double touch_force = 0.2;           // [N] a finger has touched when its pads report this much (eq. 5 only)
  double squeeze_lead = 0.15;         // [rad] most the reference may lead a joint (anti-windup); the
                                      //       squeeze lead of a joint is at most this
  double grip_effort = 0.8;           // fraction of the effort limit the strongest finger squeezes with
  double step_size = 0.02;            // [rad per (N^2 or N^2 m^2)] of the projected gradient step
  double max_alpha_rate = 0.5;        // [rad/s] tilt changes are rate-limited
  double stopped_speed = 0.02;        // [rad/s] joints slower than this on average over stopped_time
                                      //         count as stopped (grasp/control/joint_rest.h)
  double stopped_time = 0.15;         // [s] all finger joints stopped this long: grasp done
  double timeout = 4.0;               // [s] closing + control give up after this
  void validate() const;
  // Whether the objective (eq. 5) has any weight: only then does the controller read tactile data.
  bool usesTactile() const { return b1 > 0 || b2 > 0 || b3 > 0; }
};

}  // namespace graspsim

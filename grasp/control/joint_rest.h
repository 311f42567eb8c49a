// Whether a set of joints has come to rest: the method's "until the finger joints stop" (docs/
// method.md, Step 2). Judged from positions, not from the instantaneous joint speeds: a hand
// squeezing an object in any of the engines has velocities that chatter (single steps at 0.03 to
// 0.5 rad/s on joints that stay within a milliradian), so a test on every step's speed waits for
// a quiet stretch that may never come and closing runs to its timeout (docs/performance.md, "When
// the finger joints stop").
#pragma once

#include <vector>

#include "core/scene/state.h"

namespace graspsim {

class JointRest {
 public:
  // At rest once every joint has stayed within stopped_speed x stopped_time of where it was at the
  // start of a stretch of stopped_time: on average slower than stopped_speed over that stretch.
  JointRest(std::vector<int> joints, double stopped_speed, double stopped_time);

  // Forgets the stretch so far: the next update starts a new one.
  void reset();
  // One control period of dt; true when the joints have now been at rest for stopped_time.
  bool update(const SimState& state, double dt);

 private:
  std::vector<int> joints_;
  double band_;          // [rad] how far a joint may move during the stretch
  double stopped_time_;  // [s]
  std::vector<double> anchor_;  // [rad] the joints at the start of the stretch (empty: none yet)
  double held_ = 0;             // [s] length of the stretch so far
};

}  // namespace graspsim

#include "core/physics/engine_registry.h"

namespace graspsim {

const std::vector<EngineEntry>& engineRegistry() {
  static const std::vector<EngineEntry> entries = {
#ifdef GRASPSIM_HAVE_BULLET
      {"bullet", &makeBulletEngine},
#endif
#ifdef GRASPSIM_HAVE_ODE
      {"ode", &makeOdeEngine},
#endif
  };
  return entries;
}

}  // namespace graspsim

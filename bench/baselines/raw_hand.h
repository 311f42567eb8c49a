// Raw-engine baselines for the benchmarks (bench/bench_hand.cc): an articulated scene (the SDH
// closing on a block) built from a compiled SceneModel and stepped by plain Bullet or ODE code,
// so graspsim's engine overhead on a grasp can be measured against the engine alone. The model's
// bodies, geometries (primitives), masses, hinge joints with limits and contact parameters are
// read as input; everything that steps is the engine's own API. Joint efforts are applied as
// equal and opposite torques about the hinge axes, as graspsim's Simulator does. The
// implementations live in bench/baselines/bullet/ and bench/baselines/ode/, the only bench files
// that include engine headers; this header has none. They are part of graspsim_bench only.
#pragma once

#include <memory>
#include <vector>

#include "core/physics/contact_spring.h"
#include "core/physics/physics_config.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

class RawArticulatedScene {
 public:
  virtual ~RawArticulatedScene() = default;
  // One step of config.dt with joint efforts tau (njoint; only joints with rigid children count).
  virtual void step(const VecX& tau) = 0;
  // Positions and velocities of the joints with rigid children, read from the engine's own joint
  // (hinge angle and rate); other entries are left as they are.
  virtual void jointStates(VecX& q, VecX& qd) const = 0;
  // Contact points of the last step between body_a and body_b (-1: any body).
  virtual int contacts(int body_a, int body_b = -1) const = 0;
  // World position of a rigid body's centre of mass [m].
  virtual Vec3 comPosition(int body) const = 0;
};

// The contact parameters of every geometry pair, computed as graspsim's backends compute them
// (docs/contact-model.md): the material pair's friction and restitution, and the spring-damper of
// core/physics/contact_spring.h, also as ERP/CFM for config.dt. Precomputed once, so the raw
// baselines only look them up.
struct RawPairContact {
  double friction = 0, restitution = 0;
  ContactSpring spring;  // m_eff, k, c
  SoftConstraint soft;   // the spring as erp, cfm for config.dt
};
class RawContactTable {
 public:
  RawContactTable(const SceneModel& model, const PhysicsConfig& config);
  // Geometry `geom` of body `body` (-1: the body's first) against another.
  const RawPairContact& at(int body_a, int geom_a, int body_b, int geom_b) const {
    return pairs_[index(body_a, geom_a) * ngeom_ + index(body_b, geom_b)];
  }

 private:
  int index(int body, int geom) const { return first_[body] + (geom < 0 ? 0 : geom); }
  std::vector<int> first_;  // (nbody) index of each body's first geometry
  int ngeom_ = 0;
  std::vector<RawPairContact> pairs_;  // (ngeom x ngeom)
};

// Both start from `initial` (forward kinematics current). Kinematic bodies stay where they are
// (zero velocity); only primitive geometries and revolute joints are supported (InputError
// otherwise). Contacts: the pair's friction, the spring k / c = 2 zeta sqrt(k m_eff) of
// config.contact, margin, at most max_contacts_per_pair points; dt, iterations and gravity as given.
std::unique_ptr<RawArticulatedScene> makeRawBulletScene(const SceneModel& model, const PhysicsConfig& config,
                                                        const SimState& initial);
std::unique_ptr<RawArticulatedScene> makeRawOdeScene(const SceneModel& model, const PhysicsConfig& config,
                                                     const SimState& initial);

}  // namespace graspsim

// Tunables of the physics layer, engine-independent; each backend maps them to its own
// parameters (docs/contact-model.md says how).
#pragma once

#include <string>

namespace graspsim {

struct ContactModelConfig {
  // Compliance of contacts, expressed physically: a contact behaves like a spring-damper of this
  // stiffness [N/m] and damping ratio (mapped to ERP/CFM in ODE, to contact ERP/CFM in Bullet).
  double stiffness = 2.0e4;
  double damping_ratio = 1.0;
  double margin = 0.001;            // [m] collision margin/contact distance within which contacts are made
  double restitution_threshold = 0.2;  // [m/s] normal speeds below this do not bounce
  int max_contacts_per_pair = 8;
};

struct FailureBounds {
  double max_linear_speed = 20.0;    // [m/s] any body faster than this means the simulation blew up
  double max_angular_speed = 500.0;  // [rad/s]
  double max_penetration = 0.02;     // [m]
};

// The engine single commands (`graspsim trial`, `sim`, the Python module) use unless told: the
// fastest of the three on a database trial (soda can, case 1, measured side by side: ODE 13 s,
// MuJoCo 27 s, Bullet 62 s wall; docs/performance.md). The library's own default below stays
// Bullet, which its tests were written against.
inline constexpr const char* kCommandDefaultEngine = "ode";

struct PhysicsConfig {
  std::string engine = "bullet";  // a registered engine: "bullet", "mujoco" or "ode" (availableEngines())
  double dt = 0.0005;              // [s] physics step
  int solver_iterations = 50;
  ContactModelConfig contact;
  FailureBounds failure;
  unsigned seed = 1;  // for engines with internal randomness; results are bit-identical per seed
  // Throws InputError naming the field when a value is out of range.
  void validate() const;
};

}  // namespace graspsim

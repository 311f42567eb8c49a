// The contact compliance of docs/contact-model.md, computed once for every backend: a contact
// point is a spring of stiffness k with damping c = 2 zeta sqrt(k m_eff), and for solvers that
// take constraint softness instead (ODE's soft contacts, the rows Bullet builds from k and c) the
// same spring as ERP/CFM for the step dt. No engine types: the Bullet and ODE backends and the
// benchmark baselines all call this, so the mapping cannot drift apart.
#pragma once

#include "core/physics/physics_config.h"

namespace graspsim {

// The effective mass a contact's damping is scaled with [kg]: the lighter of two rigid bodies,
// or the rigid one's against a fixed or kinematic body. Masses are 0 for bodies that are not
// rigid; two such bodies give 0.
double effectiveContactMass(double mass_a, double mass_b);

struct ContactSpring {
  double mass = 0;       // m_eff [kg]
  double stiffness = 0;  // k [N/m]
  double damping = 0;    // c = 2 zeta sqrt(k m_eff) [N s/m]; 0 when m_eff is 0
};
// The spring of a contact between bodies of masses mass_a and mass_b (0: not rigid) [kg].
ContactSpring contactSpring(const ContactModelConfig& config, double mass_a, double mass_b);

// The spring as constraint softness for an implicit step of dt [s]: erp = dt k / (dt k + c),
// cfm = 1 / (dt k + c) [m/(N s)]. A velocity row (J M^-1 J^T + cfm/dt) lambda = erp depth/dt - v_n
// then applies exactly the force of the implicit spring-damper, k depth_end - c v_end.
struct SoftConstraint {
  double erp = 0;
  double cfm = 0;
};
SoftConstraint softConstraint(const ContactSpring& spring, double dt);

}  // namespace graspsim

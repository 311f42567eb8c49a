#include "core/physics/contact_spring.h"

#include <algorithm>
#include <cmath>

namespace graspsim {

double effectiveContactMass(double mass_a, double mass_b) {
  return mass_a > 0 && mass_b > 0 ? std::min(mass_a, mass_b) : std::max(mass_a, mass_b);
}

ContactSpring contactSpring(const ContactModelConfig& config, double mass_a, double mass_b) {
  ContactSpring s;
  s.mass = effectiveContactMass(mass_a, mass_b);
  s.stiffness = config.stiffness;
  if (s.mass > 0) s.damping = 2 * config.damping_ratio * std::sqrt(config.stiffness * s.mass);
  return s;
}

SoftConstraint softConstraint(const ContactSpring& spring, double dt) {
  const double k = spring.stiffness, c = spring.damping;
  return {dt * k / (dt * k + c), 1.0 / (dt * k + c)};
}

}  // namespace graspsim

#include "bench/baselines/raw_boxes.h"

#include <cmath>

namespace graspsim::raw_boxes {

double boxMass() { return kDensity * kBox * kBox * kBox; }
ContactSpring boxContactSpring() {
  ContactModelConfig contact;
  contact.stiffness = kStiffness;
  contact.damping_ratio = kDampingRatio;
  return contactSpring(contact, boxMass(), boxMass());
}

// Box i of n on a grid centred on the table, resting (bottom face at z = 0).
void boxPosition(int i, int n, double& x, double& y, double& z) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double off = 0.5 * (side - 1) * kSpacing;
  x = (i % side) * kSpacing - off;
  y = (i / side) * kSpacing - off;
  z = 0.5 * kBox;
}

}  // namespace graspsim::raw_boxes

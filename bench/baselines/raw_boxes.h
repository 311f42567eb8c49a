// Raw-engine baselines for the benchmarks (bench/bench_engine.cc): a pile of resting boxes built
// and stepped by plain Bullet or ODE code, so graspsim's engine overhead can be measured against
// the engine alone in the same run. The implementations live in bench/baselines/bullet/ and
// bench/baselines/ode/, the only bench files that include engine headers; this header has none.
#pragma once

#include <memory>
#include <string>

#include "core/physics/contact_spring.h"

namespace graspsim {

class RawBoxes {
 public:
  virtual ~RawBoxes() = default;
  virtual void step(long n) = 0;          // n steps of the fixed dt
  virtual int contacts() const = 0;       // contact points of the last step
  virtual double maxSpeed() const = 0;    // fastest box [m/s] (they should rest)
};

// n boxes (5 cm, wood, resting on a grid) on a table, dt 0.5 ms, 50 iterations, friction 0.5,
// contact stiffness 2e4 N/m with damping ratio 1: the same physics as graspsim's defaults.
std::unique_ptr<RawBoxes> makeRawBulletBoxes(int n);
std::unique_ptr<RawBoxes> makeRawOdeBoxes(int n, bool hash_space);

std::string bulletVersion();     // e.g. "3.24 (double)"
std::string odeConfiguration();  // dGetConfiguration()

// The box layout both the raw baselines and graspsim's scene use.
namespace raw_boxes {
constexpr double kDt = 0.0005;
constexpr int kIterations = 50;
constexpr double kBox = 0.05;        // edge [m]
constexpr double kDensity = 600;     // wood [kg/m^3]
constexpr double kMu = 0.5;          // wood on wood (default material table)
constexpr double kStiffness = 2.0e4; // ContactModelConfig defaults
constexpr double kDampingRatio = 1.0;
constexpr double kMargin = 0.001;
constexpr int kMaxContacts = 8;
constexpr double kSpacing = 0.08;
double boxMass();
// The contact spring of a box on the table or on another box (k, c; m_eff = one box's mass).
ContactSpring boxContactSpring();
void boxPosition(int i, int n, double& x, double& y, double& z);
}  // namespace raw_boxes

}  // namespace graspsim

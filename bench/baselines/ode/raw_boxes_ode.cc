// Raw ODE baseline for the benchmarks (see bench/baselines/raw_boxes.h).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "bench/baselines/ode/raw_ode_world.h"
#include "bench/baselines/raw_boxes.h"

namespace graspsim {
namespace {
using namespace raw_boxes;

class RawOde : public RawBoxes {
 public:
  RawOde(int n, bool hash) : ode_(0, 0, -9.81, kIterations, hash) {
    dGeomID table = dCreateBox(ode_.space(), 2.0, 2.0, 0.1);
    dGeomSetPosition(table, 0, 0, -0.05);
    soft_ = softConstraint(boxContactSpring(), kDt);
    for (int i = 0; i < n; ++i) {
      double x, y, z;
      boxPosition(i, n, x, y, z);
      dBodyID b = dBodyCreate(ode_.world());
      dMass m;
      dMassSetBoxTotal(&m, boxMass(), kBox, kBox, kBox);
      dBodySetMass(b, &m);
      dBodySetPosition(b, x, y, z);
      dGeomID g = dCreateBox(ode_.space(), kBox, kBox, kBox);
      dGeomSetBody(g, b);
      bodies_.push_back(b);
    }
    poses_.resize(bodies_.size() * 3);
  }
  void step(long n) override {
    for (long i = 0; i < n; ++i) {
      contacts_ = 0;
      ode_.step(kDt, &RawOde::nearCallback, this);
      for (size_t k = 0; k < bodies_.size(); ++k) {
        const dReal* p = dBodyGetPosition(bodies_[k]);
        poses_[3 * k] = p[0], poses_[3 * k + 1] = p[1], poses_[3 * k + 2] = p[2];
      }
    }
  }
  int contacts() const override { return contacts_; }
  double maxSpeed() const override {
    double v = 0;
    for (dBodyID b : bodies_) {
      const dReal* l = dBodyGetLinearVel(b);
      v = std::max(v, std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]));
    }
    return v;
  }

 private:
  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    auto* self = static_cast<RawOde*>(data);
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    dContact c[kMaxContacts];
    const int n = dCollide(a, b, kMaxContacts, &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      c[i].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c[i].surface.mu = kMu;
      c[i].surface.soft_erp = self->soft_.erp;
      c[i].surface.soft_cfm = self->soft_.cfm;
      dJointID j = dJointCreateContact(self->ode_.world(), self->ode_.contactGroup(), &c[i]);
      dJointAttach(j, ba, bb);
    }
    self->contacts_ += n;
  }
  raw_ode::RawOdeWorld ode_;
  std::vector<dBodyID> bodies_;
  std::vector<double> poses_;
  SoftConstraint soft_;  // contact spring as ERP/CFM
  int contacts_ = 0;
};

}  // namespace

std::unique_ptr<RawBoxes> makeRawOdeBoxes(int n, bool hash_space) { return std::make_unique<RawOde>(n, hash_space); }

std::string odeConfiguration() { return dGetConfiguration(); }

}  // namespace graspsim

// Raw Bullet baseline for the benchmarks (see bench/baselines/raw_boxes.h).
#include <memory>
#include <string>
#include <vector>

#include "bench/baselines/bullet/raw_bullet_world.h"
#include "bench/baselines/raw_boxes.h"

namespace graspsim {
namespace {
using namespace raw_boxes;

class RawBullet : public RawBoxes {
 public:
  explicit RawBullet(int n) : world_(btVector3(0, 0, -9.81), kIterations) {
    table_shape_ = std::make_unique<btBoxShape>(btVector3(1.0, 1.0, 0.05));
    table_shape_->setMargin(kMargin);
    box_shape_ = std::make_unique<btBoxShape>(btVector3(kBox / 2, kBox / 2, kBox / 2));
    box_shape_->setMargin(kMargin);
    btRigidBody* table = world_.addBody(table_shape_.get(), 0, btVector3(0, 0, 0), btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -0.05)));
    table->setFriction(1.0);                          // 1.0 * 0.5: Bullet multiplies frictions
    table->setContactStiffnessAndDamping(1e15, 1e15);  // combined ≈ the box's (harmonic mean)
    btVector3 inertia;
    box_shape_->calculateLocalInertia(boxMass(), inertia);
    const ContactSpring spring = boxContactSpring();
    for (int i = 0; i < n; ++i) {
      double x, y, z;
      boxPosition(i, n, x, y, z);
      btRigidBody* b = world_.addBody(box_shape_.get(), boxMass(), inertia, btTransform(btQuaternion::getIdentity(), btVector3(x, y, z)));
      b->setFriction(kMu);
      b->setContactStiffnessAndDamping(spring.stiffness, spring.damping);
      boxes_.push_back(b);
    }
    poses_.resize(boxes_.size());
  }
  void step(long n) override {
    for (long i = 0; i < n; ++i) {
      world_.step(kDt);
      for (size_t k = 0; k < boxes_.size(); ++k) poses_[k] = boxes_[k]->getWorldTransform();
    }
  }
  int contacts() const override { return world_.contacts(); }
  double maxSpeed() const override {
    double v = 0;
    for (const btRigidBody* b : boxes_) v = std::max(v, static_cast<double>(b->getLinearVelocity().length()));
    return v;
  }

 private:
  std::unique_ptr<btBoxShape> table_shape_, box_shape_;  // declared before the world, destroyed after it
  raw_bullet::RawBulletWorld world_;
  std::vector<btRigidBody*> boxes_;
  std::vector<btTransform> poses_;
};

}  // namespace

std::unique_ptr<RawBoxes> makeRawBulletBoxes(int n) { return std::make_unique<RawBullet>(n); }

std::string bulletVersion() {
  return std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100) +
         (sizeof(btScalar) == 8 ? " (double)" : " (float)");
}

}  // namespace graspsim

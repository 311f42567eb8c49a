// Raw Bullet baseline for the benchmarks (see core/physics/raw_boxes.h).
#include <memory>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "core/physics/raw_boxes.h"

namespace graspsim {
namespace {
using namespace raw_boxes;

// ---------------------------------------------------------------- raw Bullet
class RawBullet : public RawBoxes {
 public:
  explicit RawBullet(int n) {
    config_ = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher_ = std::make_unique<btCollisionDispatcher>(config_.get());
    broadphase_ = std::make_unique<btDbvtBroadphase>();
    solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
    world_ = std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(), config_.get());
    world_->setGravity(btVector3(0, 0, -9.81));
    world_->getSolverInfo().m_numIterations = kIterations;
    table_shape_ = std::make_unique<btBoxShape>(btVector3(1.0, 1.0, 0.05));
    table_shape_->setMargin(kMargin);
    box_shape_ = std::make_unique<btBoxShape>(btVector3(kBox / 2, kBox / 2, kBox / 2));
    box_shape_->setMargin(kMargin);
    add(table_shape_.get(), 0, btVector3(0, 0, -0.05), 1.0);  // 1.0 * 0.5: Bullet multiplies frictions
    table_->setContactStiffnessAndDamping(1e15, 1e15);       // combined ≈ the box's (harmonic mean)
    for (int i = 0; i < n; ++i) {
      double x, y, z;
      boxPosition(i, n, x, y, z);
      btRigidBody* b = add(box_shape_.get(), boxMass(), btVector3(x, y, z), kMu);
      b->setContactStiffnessAndDamping(kStiffness, contactDamping());
    }
  }
  ~RawBullet() {
    for (auto& b : bodies_) world_->removeRigidBody(b.get());
  }
  void step(long n) override {
    for (long i = 0; i < n; ++i) {
      world_->stepSimulation(kDt, 0, kDt);
      for (size_t k = 0; k < bodies_.size(); ++k) poses_[k] = bodies_[k]->getWorldTransform();
    }
  }
  int contacts() const override {
    int c = 0;
    for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) c += dispatcher_->getManifoldByIndexInternal(m)->getNumContacts();
    return c;
  }
  double maxSpeed() const override {
    double v = 0;
    for (auto& b : bodies_) v = std::max(v, static_cast<double>(b->getLinearVelocity().length()));
    return v;
  }

 private:
  btRigidBody* add(btCollisionShape* shape, double mass, const btVector3& p, double mu) {
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform.setOrigin(p);
    info.m_friction = mu;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    world_->addRigidBody(body.get());
    btRigidBody* raw = body.get();
    if (mass == 0) table_ = raw;
    bodies_.push_back(std::move(body));
    poses_.emplace_back();
    return raw;
  }
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> world_;
  std::unique_ptr<btBoxShape> table_shape_, box_shape_;
  std::vector<std::unique_ptr<btRigidBody>> bodies_;
  std::vector<btTransform> poses_;
  btRigidBody* table_ = nullptr;
};

}  // namespace

std::unique_ptr<RawBoxes> makeRawBulletBoxes(int n) { return std::make_unique<RawBullet>(n); }

std::string bulletVersion() {
  return std::to_string(BT_BULLET_VERSION / 100) + "." + std::to_string(BT_BULLET_VERSION % 100) +
         (sizeof(btScalar) == 8 ? " (double)" : " (float)");
}

}  // namespace graspsim

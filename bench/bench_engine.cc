// Group 1, engine overhead: the same resting-box scenes stepped by raw Bullet / raw ODE code
// written here, and through graspsim's PhysicsEngine interface (same dt, iterations, friction,
// contact compliance). Raw and ours alternate in rounds; the ratio is taken per round.
#include <btBulletDynamicsCommon.h>
#include <ode/ode.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "bench/bench_common.h"
#include "core/io/scene_xml.h"
#include "core/physics/physics_engine.h"
#include "core/scene/state.h"

namespace graspsim::bench {
namespace {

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

double boxMass() { return kDensity * kBox * kBox * kBox; }
double contactDamping() { return 2 * kDampingRatio * std::sqrt(kStiffness * boxMass()); }

// Box i of n on a grid centred on the table, resting (bottom face at z = 0).
void boxPosition(int i, int n, double& x, double& y, double& z) {
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double off = 0.5 * (side - 1) * kSpacing;
  x = (i % side) * kSpacing - off;
  y = (i / side) * kSpacing - off;
  z = 0.5 * kBox;
}

// ---------------------------------------------------------------- raw Bullet
class RawBullet {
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
  void step(long n) {
    for (long i = 0; i < n; ++i) {
      world_->stepSimulation(kDt, 0, kDt);
      for (size_t k = 0; k < bodies_.size(); ++k) poses_[k] = bodies_[k]->getWorldTransform();
    }
  }
  int contacts() const {
    int c = 0;
    for (int m = 0; m < dispatcher_->getNumManifolds(); ++m) c += dispatcher_->getManifoldByIndexInternal(m)->getNumContacts();
    return c;
  }
  double maxSpeed() const {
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

// ---------------------------------------------------------------- raw ODE
class RawOde {
 public:
  RawOde(int n, bool hash) {
    static bool init = [] {
      dInitODE2(0);
      return true;
    }();
    (void)init;
    dAllocateODEDataForThread(dAllocateMaskAll);
    world_ = dWorldCreate();
    dWorldSetGravity(world_, 0, 0, -9.81);
    dWorldSetQuickStepNumIterations(world_, kIterations);
    dWorldSetERP(world_, 0.2);
    dWorldSetCFM(world_, 1e-10);
    space_ = hash ? dHashSpaceCreate(nullptr) : dSimpleSpaceCreate(nullptr);
    group_ = dJointGroupCreate(0);
    dGeomID table = dCreateBox(space_, 2.0, 2.0, 0.1);
    dGeomSetPosition(table, 0, 0, -0.05);
    const double k = kStiffness, c = contactDamping();
    erp_ = kDt * k / (kDt * k + c);
    cfm_ = 1.0 / (kDt * k + c);
    for (int i = 0; i < n; ++i) {
      double x, y, z;
      boxPosition(i, n, x, y, z);
      dBodyID b = dBodyCreate(world_);
      dMass m;
      dMassSetBoxTotal(&m, boxMass(), kBox, kBox, kBox);
      dBodySetMass(b, &m);
      dBodySetPosition(b, x, y, z);
      dGeomID g = dCreateBox(space_, kBox, kBox, kBox);
      dGeomSetBody(g, b);
      bodies_.push_back(b);
    }
    poses_.resize(bodies_.size() * 3);
  }
  ~RawOde() {
    dJointGroupDestroy(group_);
    dSpaceDestroy(space_);
    dWorldDestroy(world_);
  }
  void step(long n) {
    for (long i = 0; i < n; ++i) {
      contacts_ = 0;
      dSpaceCollide(space_, this, &RawOde::nearCallback);
      dWorldQuickStep(world_, kDt);
      dJointGroupEmpty(group_);
      for (size_t k = 0; k < bodies_.size(); ++k) {
        const dReal* p = dBodyGetPosition(bodies_[k]);
        poses_[3 * k] = p[0], poses_[3 * k + 1] = p[1], poses_[3 * k + 2] = p[2];
      }
    }
  }
  int contacts() const { return contacts_; }
  double maxSpeed() const {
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
      c[i].surface.soft_erp = self->erp_;
      c[i].surface.soft_cfm = self->cfm_;
      dJointID j = dJointCreateContact(self->world_, self->group_, &c[i]);
      dJointAttach(j, ba, bb);
    }
    self->contacts_ += n;
  }
  dWorldID world_;
  dSpaceID space_;
  dJointGroupID group_;
  std::vector<dBodyID> bodies_;
  std::vector<double> poses_;
  double erp_ = 0, cfm_ = 0;
  int contacts_ = 0;
};

// ---------------------------------------------------------------- graspsim
std::string boxesXml(int n) {
  std::ostringstream s;
  s << "<graspsim>\n<body name=\"table\" kind=\"fixed\" material=\"wood\">"
       "<geom type=\"box\" size=\"2 2 0.1\" pos=\"0 0 -0.05\"/></body>\n";
  for (int i = 0; i < n; ++i) {
    double x, y, z;
    boxPosition(i, n, x, y, z);
    s << "<body name=\"box" << i << "\" kind=\"rigid\" material=\"wood\" density=\"" << kDensity << "\" pos=\"" << x
      << " " << y << " " << z << "\"><geom type=\"box\" size=\"" << kBox << " " << kBox << " " << kBox
      << "\"/></body>\n";
  }
  s << "</graspsim>";
  return s.str();
}

class Ours {
 public:
  Ours(int n, const std::string& engine) {
    model_ = loadSceneString(boxesXml(n));
    PhysicsConfig config;
    config.engine = engine;
    config.dt = kDt;
    config.solver_iterations = kIterations;
    config.contact.stiffness = kStiffness;
    config.contact.damping_ratio = kDampingRatio;
    config.contact.margin = kMargin;
    config.contact.max_contacts_per_pair = kMaxContacts;
    engine_ = createPhysicsEngine(model_, config);
    SimState state = makeInitialState(*model_);
    bodies_ = bodyStatesFromState(*model_, state);
    engine_->setBodyStates(bodies_);
    input_.resize(model_->bodies.size());
  }
  void step(long n) {
    for (long i = 0; i < n; ++i) {
      engine_->step(input_);
      engine_->getBodyStates(bodies_);
    }
  }
  int contacts() const {
    ContactList c;
    engine_->getContacts(c);
    return static_cast<int>(c.size());
  }
  double maxSpeed() const {
    double v = 0;
    for (const auto& b : bodies_) v = std::max(v, b.V_WB.linear.norm());
    return v;
  }

 private:
  SceneModelPtr model_;
  std::unique_ptr<PhysicsEngine> engine_;
  std::vector<BodyState> bodies_;
  StepInput input_;
};

// Alternating rounds raw/ours; value = ours µs/step, plus a raw row.
template <class Raw>
void compare(const Options& o, std::vector<Row>& rows, const std::string& label, Raw& raw, Ours& ours, int nbox) {
  auto fr = [&](long n) { raw.step(n); };
  auto fo = [&](long n) { ours.step(n); };
  const long nr = calibrate(fr, o.warmup_seconds() + o.run_seconds(), 50) * o.run_seconds() /
                  (o.warmup_seconds() + o.run_seconds());
  const long no = calibrate(fo, o.warmup_seconds() + o.run_seconds(), 50) * o.run_seconds() /
                  (o.warmup_seconds() + o.run_seconds());
  std::vector<double> tr, to, ratio;
  for (int r = 0; r < o.runs(); ++r) {
    const double a = timePer(fr, std::max(1L, nr)) * 1e6;
    const double b = timePer(fo, std::max(1L, no)) * 1e6;
    tr.push_back(a), to.push_back(b), ratio.push_back(b / a);
  }
  char note[160];
  std::snprintf(note, sizeof note, "%d box(es); contacts/step raw %d, ours %d; max speed raw %.1e, ours %.1e m/s", nbox,
                raw.contacts(), ours.contacts(), raw.maxSpeed(), ours.maxSpeed());
  rows.push_back({"engine", "raw " + label + ", " + std::to_string(nbox) + (nbox == 1 ? " box" : " boxes"), "us/step", Stats::of(tr), "", {},
                  note});
  rows.push_back({"engine", "graspsim " + label + ", " + std::to_string(nbox) + (nbox == 1 ? " box" : " boxes"), "us/step", Stats::of(to),
                  "ours/raw", Stats::of(ratio), note});
  std::fprintf(stderr, "  %-8s %3d boxes: raw %.1f us, ours %.1f us, ratio %.2f\n", label.c_str(), nbox,
               rows[rows.size() - 2].value.median, rows.back().value.median, rows.back().ratio.median);
}

}  // namespace

void runEngineGroup(const Options& o, std::vector<Row>& rows) {
  for (int n : {1, 10, 100}) {
    {
      RawBullet raw(n);
      Ours ours(n, "bullet");
      compare(o, rows, "bullet", raw, ours, n);
    }
    {
      RawOde raw(n, /*hash=*/false);
      Ours ours(n, "ode");
      compare(o, rows, "ode", raw, ours, n);
    }
  }
  if (!o.quick) {  // ODE's hash space instead of the simple space graspsim uses, 100 boxes
    RawOde raw(100, /*hash=*/true);
    Ours ours(100, "ode");
    compare(o, rows, "ode (raw: dHashSpace)", raw, ours, 100);
  }
}

}  // namespace graspsim::bench

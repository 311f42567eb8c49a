// The ODE backend of PhysicsEngine (contract: core/physics/README.md; mapping: README.md here).
// Private to this folder: it includes ODE headers; the rest of graspsim reaches the engine only
// through the registry (engine_registry.h), under the name "ode".
#pragma once

#include <ode/ode.h>

#include <memory>
#include <string>
#include <vector>

#include "core/physics/ode/ode_contacts.h"
#include "core/physics/ode/ode_geometry.h"
#include "core/physics/ode/ode_joints.h"
#include "core/physics/physics_engine.h"

namespace graspsim {

// World, collision space and contact joint group of one engine, created and destroyed together.
struct OdeWorld {
  dWorldID world = nullptr;
  dSpaceID space = nullptr;  // simple space: pairs in geom-list order, independent of addresses
  dJointGroupID contact_group = nullptr;
  OdeWorld() = default;
  ~OdeWorld() { destroy(); }
  OdeWorld(const OdeWorld&) = delete;
  OdeWorld& operator=(const OdeWorld&) = delete;
  void create();
  void destroy();
  // Forgets the handles without destroying them: after an ODE error the space may be left
  // locked mid-collision, and destroying it would make ODE abort.
  void leak() { world = nullptr, space = nullptr, contact_group = nullptr; }
};

struct OdeBody {
  BodyKind kind = BodyKind::Fixed;
  dBodyID id = nullptr;          // null for fixed bodies
  Pose X_BC = Pose::Identity();  // ODE body frame (COM, principal axes) in the body frame
  Vec3 moments = Vec3::Zero();   // principal moments [kg m^2] (rigid)
  double mass = 0;               // [kg] (rigid)
  Pose X_WB_fixed = Pose::Identity();  // fixed bodies' constant pose
  std::vector<dGeomID> geoms;    // (ngeometry of the body)
  std::vector<int> joints;       // indices into OdeEngine::joints_ that touch this body
  // False once the body's state stopped being finite or sane: then it is disabled in ODE (no
  // collisions, no joints), reported as NaN, and revived by a finite setBodyStates().
  bool valid = true;
};

class OdeEngine final : public PhysicsEngine {
 public:
  OdeEngine(SceneModelPtr model, const PhysicsConfig& config);
  ~OdeEngine() override;

 private:
  void DoSetBodyStates(const std::vector<BodyState>& states) override;
  void DoGetBodyStates(std::vector<BodyState>& states) const override;
  void DoStep(const StepInput& input) override;
  void DoGetContacts(ContactList& contacts) const override;
  EngineCapabilities DoCapabilities() const override;

  void build();
  void configureWorld();
  void createBodies(const std::vector<Pose>& X_WB_zero);
  void createGeoms(int b, const Pose& X_WB_zero);
  void setOdeState(int b, const BodyState& s);
  void applyInputs(const StepInput& input);
  void predictMotion(const StepInput& input);
  void placeKinematicBodies(const StepInput& input);
  void checkRigidStates();
  void setValid(int b, bool valid);

  std::vector<std::unique_ptr<OdeMeshData>> meshes_;  // declared first: outlives the geoms using it
  OdeWorld ode_;
  std::vector<OdeBody> bodies_;          // (nbody)
  std::vector<GeomTag> tags_;            // indexed by ODE geom user data
  std::vector<OdeJoint> joints_;
  std::vector<ContactBody> contact_bodies_;  // (nbody)
  OdeContacts contacts_;
  unsigned long seed_;  // this engine's state of ODE's random generator (see quickStepWithSeed)
  bool failed_ = false;  // ODE raised an internal error: every state is NaN from then on
};

}  // namespace graspsim

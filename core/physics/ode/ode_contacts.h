// Contact generation and read-back for the ODE backend: the near callback that filters pairs,
// asks ODE for contact points, sets per-pair friction, restitution and compliance, creates one
// contact joint per point with force feedback, and turns the feedback into graspsim Contacts.
#pragma once

#include <ode/ode.h>

#include <vector>

#include "core/physics/contact.h"
#include "core/physics/physics_config.h"
#include "core/scene/model.h"

namespace graspsim {

// What contact generation needs to know about one body, refreshed before each step.
struct ContactBody {
  bool rigid = false;
  double mass = 0;       // [kg], rigid bodies only
  int parent = -1;       // model.parentBody(): contacts with it are never made
  // Motion the body would have at the end of the step without contacts: for the friction
  // direction. Rigid: velocity after gravity and applied wrenches; kinematic: its set velocity.
  Vec3 p_WC = Vec3::Zero();  // centre of mass [m]
  Vec3 v_WC = Vec3::Zero();  // [m/s]
  Vec3 w_W = Vec3::Zero();   // [rad/s]
};

// Where an ODE geom comes from; its index in this list is stored as the geom's user data.
struct GeomTag {
  int body = -1;
  int geom = -1;      // index in the body's geometries
  int material = 0;
};

class OdeContacts {
 public:
  OdeContacts(const SceneModel& model, const PhysicsConfig& config);

  // Collides every geom in `space` and creates the contact joints of this step in `group`
  // (which the caller emptied). `bodies` is (nbody), `tags` indexed by geom user data.
  void generate(dWorldID world, dSpaceID space, dJointGroupID group, const std::vector<ContactBody>& bodies,
                const std::vector<GeomTag>& tags);
  // The contacts of the last step with the forces from their joints' feedback (valid after the step).
  void read(ContactList& out) const;

 private:
  struct Record {
    int body_a, geom_a, body_b, geom_b;  // b: the body of ODE's geom 1 (always rigid), a: geom 2
    dContact contact;                     // ODE normal points from a to b
  };
  static void nearCallback(void* self, dGeomID o1, dGeomID o2);
  void collidePair(dGeomID o1, dGeomID o2);
  void mergeCoincidentContacts(int n);
  void selectSpreadContacts(int n);
  void setSurface(Record& r, const ContactProperties& p, const ContactBody& a, const ContactBody& b) const;

  ContactModelConfig contact_;
  double dt_;
  int nmaterial_;
  std::vector<ContactProperties> pair_;  // (nmaterial x nmaterial) model.contact() table
  std::vector<dContactGeom> buffer_;     // (kCandidateContacts) dCollide output of one pair
  std::vector<int> candidates_;          // indices into buffer_ after merging coincident points
  std::vector<int> selected_;            // indices into buffer_ kept for the pair
  std::vector<Record> records_;          // this step's contacts, in creation order
  std::vector<dJointFeedback> feedback_;  // (records) forces ODE writes during the step
  // Valid only during generate():
  const std::vector<ContactBody>* bodies_ = nullptr;
  const std::vector<GeomTag>* tags_ = nullptr;
};

}  // namespace graspsim

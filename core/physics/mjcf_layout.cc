#include "core/physics/mjcf_layout.h"

#include <cmath>

#include "core/physics/principal_frame.h"

namespace graspsim {

namespace {

void checkRigidMass(const Body& body, const PrincipalFrame& pf) {
  const bool mass_ok = std::isfinite(body.mass.mass) && body.mass.mass > 0;
  if (!mass_ok) throw InputError(body.loc, "rigid body '" + body.name + "' needs a mass > 0 for the MuJoCo engine");
  if (!pf.moments.allFinite() || pf.moments.minCoeff() <= 0 || !pf.X_BC.matrix().allFinite())
    throw InputError(body.loc, "rigid body '" + body.name + "' has an inertia that is not positive definite (MuJoCo engine)");
}

// A kinematic body that its frame welds (through welded frames only) to the world, or to a fixed
// or kinematic body, can only move with that: nothing commands it on its own (a target other than
// that follows from forward kinematics, as the Simulator computes them). It carries no degrees
// of freedom then: static, or nested without joint in that body. Only one on a floating frame or
// a joint, or welded to a rigid body, keeps the free heavy mount (README.md of the backend).
void mountKinematicBody(const SceneModel& model, int b, MjBodyPlan& p) {
  for (int f = model.bodies[b].frame; f > 0; f = model.frames[f].parent) {
    const Frame& frame = model.frames[f];
    if (frame.motion != FrameMotion::Welded) return;  // moves on its own: Free
    const int owner = model.frames[frame.parent].body;
    if (frame.parent > 0 && owner >= 0 && owner != b) {
      if (model.bodies[owner].kind == BodyKind::Rigid) return;
      p.mount = MjMount::Welded;
      p.parent = owner;
      return;
    }
  }
  p.mount = MjMount::Static;
}

// Mount, parent and attachment of every body, from describeArticulation().
void assignMounts(const SceneModel& model, MjLayout& layout) {
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    MjBodyPlan& p = layout.bodies[b];
    p.mount = model.bodies[b].kind == BodyKind::Fixed ? MjMount::Static : MjMount::Free;
  }
  const Articulation& art = layout.articulation;
  for (size_t i = 0; i < art.joints.size(); ++i) {
    MjBodyPlan& p = layout.bodies[art.joints[i].child_body];
    p.mount = MjMount::Joint;
    p.parent = art.joints[i].parent_body;
    p.attachment = static_cast<int>(i);
  }
  for (const WeldAttachment& w : art.welds) {
    layout.bodies[w.child_body].mount = MjMount::Welded;
    layout.bodies[w.child_body].parent = w.parent_body;
  }
  for (size_t b = 0; b < model.bodies.size(); ++b)
    if (model.bodies[b].kind == BodyKind::Kinematic) mountKinematicBody(model, static_cast<int>(b), layout.bodies[b]);
}

// X_PC of every body: C in its MuJoCo parent's frame at the zero configuration.
void placeBodies(const SceneModel& model, MjLayout& layout) {
  const Articulation& art = layout.articulation;
  std::vector<Pose> X_P_child(model.bodies.size(), Pose::Identity());  // child body frame in parent body frame
  for (const JointAttachment& a : art.joints) X_P_child[a.child_body] = a.X_PJ;
  for (const WeldAttachment& w : art.welds) X_P_child[w.child_body] = w.X_PC;
  for (size_t b = 0; b < model.bodies.size(); ++b) {  // kinematic bodies nested by mountKinematicBody
    const MjBodyPlan& p = layout.bodies[b];
    if (model.bodies[b].kind == BodyKind::Kinematic && p.mount == MjMount::Welded)
      X_P_child[b] = layout.X_WB_zero[p.parent].inverse() * layout.X_WB_zero[b];
  }
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    MjBodyPlan& p = layout.bodies[b];
    const bool nested = p.mount == MjMount::Joint || p.mount == MjMount::Welded;
    const Pose X_WorP_B = nested ? X_P_child[b] : layout.X_WB_zero[b];
    const Pose X_C_parent = p.parent < 0 ? Pose::Identity() : layout.bodies[p.parent].X_BC.inverse();
    p.X_PC = (nested ? X_C_parent : Pose::Identity()) * X_WorP_B * p.X_BC;
  }
}

// MuJoCo collides every mesh geom as its convex hull: a concave closed mesh of a rigid body
// becomes its convex pieces, so a mug's handle keeps its hole. Fixed and kinematic bodies keep
// their hulls (nothing in the scenes that move them is concave where it matters).
void decomposeConcaveMeshes(const SceneModel& model, MjLayout& layout) {
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    layout.bodies[b].pieces.resize(body.geometries.size());
    if (body.kind != BodyKind::Rigid) continue;
    for (size_t k = 0; k < body.geometries.size(); ++k) {
      const auto* mesh = std::get_if<MeshShape>(&body.geometries[k].shape);
      if (!mesh || !mesh->mesh || !findMeshDefect(*mesh->mesh).empty()) continue;
      std::vector<ConvexPiece> pieces = convexDecomposition(*mesh->mesh);
      if (pieces.size() > 1) layout.bodies[b].pieces[k] = std::move(pieces);
    }
  }
}

// A pair of two rigid bodies' boxes uses the first box's hull twin, the hull of its eight corners
// (mjcf_layout.h, box_hull), instead of MuJoCo 2.2.2's analytic box-box collider: that collider
// can report, for two boxes nearly face to face, a phantom point as deep as a box is long (the
// lying tube: two pad boxes 1.4 mm apart "penetrating" by 47 mm, which the solver would answer by
// throwing the fingers apart), and half the true depth otherwise; the twin goes through MuJoCo's
// general convex collider. A box's other pairs keep the box and their analytic colliders, which
// are cheaper than the convex one; that includes boxes against a fixed or kinematic body's box
// (the table, the palm), where the phantom has not been seen in a trial.
bool twinPair(const SceneModel& model, int a, int ga, int b, int gb) {
  const auto rigidBox = [&](int body, int geom) {
    return model.bodies[body].kind == BodyKind::Rigid && std::holds_alternative<BoxShape>(model.bodies[body].geometries[geom].shape);
  };
  return rigidBox(a, ga) && rigidBox(b, gb);
}

// The collision units of a geometry: its pieces, or -1 for the geometry itself.
std::vector<int> unitsOf(const MjLayout& layout, int body, int geom) {
  const size_t n = layout.bodies[body].pieces[geom].size();
  std::vector<int> units;
  for (size_t i = 0; i < n; ++i) units.push_back(static_cast<int>(i));
  if (units.empty()) units.push_back(-1);
  return units;
}

void addPairs(const SceneModel& model, const PhysicsConfig& config, MjLayout& layout) {
  const int n = static_cast<int>(model.bodies.size());
  auto massOf = [&](int b) { return model.bodies[b].kind == BodyKind::Rigid ? model.bodies[b].mass.mass : 0.0; };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const Body &A = model.bodies[a], &B = model.bodies[b];
      if (A.kind != BodyKind::Rigid && B.kind != BodyKind::Rigid) continue;
      if (model.parentBody(a) == b || model.parentBody(b) == a) continue;
      const ContactSpring spring = contactSpring(config.contact, massOf(a), massOf(b));
      for (size_t ga = 0; ga < A.geometries.size(); ++ga)
        for (size_t gb = 0; gb < B.geometries.size(); ++gb) {
          const double mu = model.contact(A.geometries[ga].material, B.geometries[gb].material).friction;
          const int ia = static_cast<int>(ga), ib = static_cast<int>(gb);
          if (twinPair(model, a, ia, b, ib)) {
            layout.bodies[a].box_hull[ia] = 1;
            layout.pairs.push_back({a, ia, b, ib, kBoxHull, -1, mu, spring});
            continue;
          }
          for (int pa : unitsOf(layout, a, ia))
            for (int pb : unitsOf(layout, b, ib)) layout.pairs.push_back({a, ia, b, ib, pa, pb, mu, spring});
        }
    }
}

}  // namespace

MjLayout planMujocoLayout(const SceneModel& model, const PhysicsConfig& config) {
  MjLayout layout;
  layout.articulation = describeArticulation(model);
  layout.bodies.resize(model.bodies.size());
  layout.X_WB_zero = zeroConfigurationPoses(model);
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const Body& body = model.bodies[b];
    if (body.kind != BodyKind::Rigid) continue;
    const PrincipalFrame pf = principalFrame(body.mass);
    checkRigidMass(body, pf);
    layout.bodies[b].X_BC = pf.X_BC;
    layout.bodies[b].moments = pf.moments;
  }
  assignMounts(model, layout);
  placeBodies(model, layout);
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    const int parent = layout.bodies[b].parent;
    (parent < 0 ? layout.roots : layout.bodies[parent].children).push_back(static_cast<int>(b));
  }
  decomposeConcaveMeshes(model, layout);
  for (size_t b = 0; b < model.bodies.size(); ++b) layout.bodies[b].box_hull.assign(model.bodies[b].geometries.size(), 0);
  addPairs(model, config, layout);
  return layout;
}

std::vector<int> treeOrder(const MjLayout& layout) {
  std::vector<int> order, stack(layout.roots.rbegin(), layout.roots.rend());
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    order.push_back(b);
    const std::vector<int>& c = layout.bodies[b].children;
    stack.insert(stack.end(), c.rbegin(), c.rend());
  }
  return order;
}

}  // namespace graspsim

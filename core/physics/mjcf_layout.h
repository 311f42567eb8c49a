// How a SceneModel maps onto MuJoCo's kinematic tree, computed without MuJoCo types: which body
// is nested in which, through which joint, in which frame, and which geometry pairs may collide
// with which friction and contact spring. The MJCF writer (mjcf_writer.h) and the engine's state
// conversions (core/physics/mujoco/mujoco_engine.cc) both read this one plan, so they cannot disagree.
#pragma once

#include <vector>

#include "core/mesh/convex_decomposition.h"
#include "core/physics/articulation.h"
#include "core/physics/contact_spring.h"
#include "core/physics/physics_config.h"
#include "core/scene/model.h"

namespace graspsim {

// Where a body hangs in MuJoCo's tree.
enum class MjMount {
  Static,  // a fixed body: a MuJoCo body of the world without joint, at its zero-configuration pose
  Free,    // a free joint at the top level: a rigid body with no joint or weld parent, or a kinematic
           // body on a floating frame or a joint (driven through its velocity, with a huge mass:
           // see README.md)
  Joint,   // nested in its parent's MuJoCo body through a hinge or slide joint
  Welded,  // nested in its parent's MuJoCo body without joint (also a kinematic body whose frame is
           // welded to a kinematic or fixed body's; one welded to the world is Static)
};

struct MjBodyPlan {
  MjMount mount = MjMount::Static;
  int parent = -1;      // graspsim body whose MuJoCo body contains this one, -1: the world
  int attachment = -1;  // index into MjLayout::articulation.joints (mount Joint)
  // MuJoCo body frame C in the graspsim body frame B: the principal centre-of-mass frame of a
  // rigid body (principal_frame.h), the body frame itself otherwise.
  Pose X_BC = Pose::Identity();
  Vec3 moments = Vec3::Zero();  // principal moments about the COM along C [kg m^2] (rigid)
  // C in the parent's MuJoCo frame (the world's if none) at the zero configuration (q = 0,
  // floating frames at their declared poses).
  Pose X_PC = Pose::Identity();
  std::vector<int> children;  // graspsim bodies nested directly in this one, in model order
  // (ngeom) the convex pieces MuJoCo collides a concave mesh geometry as (convexDecomposition,
  // points in the geometry frame); empty: the geometry itself (a primitive or a convex mesh).
  std::vector<std::vector<ConvexPiece>> pieces;
  // (ngeom) 1: a rigid body's box that also has a hull twin, the hull of its eight corners
  // (piece kBoxHull), which its pairs with other rigid bodies' boxes use (twinPair, mjcf_layout.cc).
  std::vector<char> box_hull;
};

// MjPairPlan::piece of a box's hull twin.
constexpr int kBoxHull = -2;

// A geometry pair MuJoCo may collide: an explicit <pair>, the only way contacts arise.
struct MjPairPlan {
  int body_a = -1, geom_a = -1;  // graspsim body index and geometry index within it
  int body_b = -1, geom_b = -1;
  int piece_a = -1, piece_b = -1;  // index into MjBodyPlan::pieces of the geometry, -1: the whole geometry, kBoxHull: its hull twin
  double friction = 0;           // model.contact(material a, material b).friction
  ContactSpring spring;          // contactSpring() of the two bodies' masses
};

struct MjLayout {
  Articulation articulation;
  std::vector<MjBodyPlan> bodies;  // (nbody)
  std::vector<int> roots;          // bodies nested directly in the world, in model order
  std::vector<MjPairPlan> pairs;   // graspsim's collision filter applied (core/physics/README.md)
  std::vector<Pose> X_WB_zero;     // (nbody) body poses at the zero configuration
};

// Throws InputError naming the body for a rigid body without a finite mass > 0 or a positive
// definite inertia.
MjLayout planMujocoLayout(const SceneModel& model, const PhysicsConfig& config);

// The bodies in an order where every parent precedes its children (depth first from the roots).
std::vector<int> treeOrder(const MjLayout& layout);

}  // namespace graspsim

#include "grasp/trial/free_space.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/collision/collision_world.h"
#include "core/kinematics/forward.h"
#include "core/kinematics/ik.h"
#include "grasp/support/body_points.h"

namespace graspsim {

namespace {

// The chord between two samples understates how far a point moved along a curved path by a term
// of order acceleration x interval^2 (sub-millimetre here); the displacement bound is doubled.
constexpr double kDisplacementSafety = 2.0;
// [m] added around each body's hull points: they lie on curved surfaces at discrete angles (64
// per circle), and the surface between them bulges out by up to 0.12 % of its radius.
constexpr double kBoxPadding = 0.001;

// A body's geometry bounded by a box in its own frame [m].
struct LocalBox {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
};

// The world-aligned box around a local box posed at X_WB (its 8 corners bounded).
struct WorldBox {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
};

WorldBox worldBox(const LocalBox& box, const Pose& X_WB) {
  WorldBox w;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? box.hi.x() : box.lo.x(), (c & 2) ? box.hi.y() : box.lo.y(), (c & 4) ? box.hi.z() : box.lo.z());
    const Vec3 p = X_WB * corner;
    w.lo = w.lo.cwiseMin(p);
    w.hi = w.hi.cwiseMax(p);
  }
  return w;
}

// [m] a lower bound on the distance between what two boxes bound.
double boxDistance(const WorldBox& a, const WorldBox& b) {
  const Vec3 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.norm();
}

// One body of the robot or of the rest of the scene, with its bounds in its own frame.
struct BoundedBody {
  int body = -1;
  bool rigid = false;
  LocalBox box;
  double radius = 0;  // [m] largest distance of its geometry from its frame's origin
};

std::vector<BoundedBody> boundedBodies(const SceneModel& m, const BodySet& set) {
  std::vector<BoundedBody> out;
  for (int b : set.bodies) {
    if (m.bodies[b].geometries.empty()) continue;  // nothing to touch with
    BoundedBody bb{b, m.bodies[b].kind == BodyKind::Rigid, {}, 0.0};
    const std::vector<Vec3> points = bodyHullPoints(m, b);
    bb.box = {points.front(), points.front()};
    for (const Vec3& p : points) {
      bb.box.lo = bb.box.lo.cwiseMin(p);
      bb.box.hi = bb.box.hi.cwiseMax(p);
      bb.radius = std::max(bb.radius, p.norm());
    }
    bb.box.lo -= Vec3::Constant(kBoxPadding);  // hull points of curved surfaces lie on them, at
    bb.box.hi += Vec3::Constant(kBoxPadding);  // discrete angles: the surface bulges past them
    bb.radius += kBoxPadding;
    out.push_back(bb);
  }
  return out;
}

// The robot and the rest of the scene, and the exact query over the pairs the engine can make
// contacts in: a contact needs a rigid body on one side (kinematic and fixed bodies never touch
// each other in the engine; the hand's rigid finger links can touch the table).
struct Surroundings {
  std::vector<BoundedBody> robot, others;
  std::vector<WorldBox> others_at_rest;  // the others do not move in free space
  BodySet all_robot, rigid_robot, all_others, rigid_others;
};

BodySet rigidOnly(const SceneModel& m, const BodySet& set) {
  BodySet out;
  for (int b : set.bodies)
    if (m.bodies[b].kind == BodyKind::Rigid) out.addBody(b);
  return out;
}

Surroundings surroundings(const TrialSetup& setup, const SimState& start) {
  const SceneModel& m = *setup.scene.model;
  Surroundings s;
  s.all_robot = BodySet::ofDevice(m, setup.arm).add(BodySet::ofDevice(m, setup.hand.device()));
  s.all_others = BodySet::allExcept(m, s.all_robot);
  s.rigid_robot = rigidOnly(m, s.all_robot);
  s.rigid_others = rigidOnly(m, s.all_others);
  s.robot = boundedBodies(m, s.all_robot);
  s.others = boundedBodies(m, s.all_others);
  for (const BoundedBody& o : s.others) s.others_at_rest.push_back(worldBox(o.box, start.X_WF[m.bodies[o.body].frame]));
  return s;
}

// [m] an upper bound on how far any point of the robot moves from the poses of `a` to those of
// `b` (frame poses of the same robot): translation of each body's frame plus angle x radius.
double largestDisplacement(const SceneModel& m, const Surroundings& s, const SimState& a, const SimState& b) {
  double d = 0;
  for (const BoundedBody& r : s.robot) {
    const int f = m.bodies[r.body].frame;
    const double angle = Eigen::AngleAxisd(a.X_WF[f].linear().transpose() * b.X_WF[f].linear()).angle();
    d = std::max(d, (b.X_WF[f].translation() - a.X_WF[f].translation()).norm() + angle * r.radius);
  }
  return d;
}

// Whether the bounding boxes of a pair that can touch come within `gap` [m]: cheap, conservative.
bool boxesWithin(const SceneModel& m, const Surroundings& s, const SimState& state, double gap) {
  for (const BoundedBody& r : s.robot) {
    const WorldBox box = worldBox(r.box, state.X_WF[m.bodies[r.body].frame]);
    for (size_t i = 0; i < s.others.size(); ++i)
      if ((r.rigid || s.others[i].rigid) && boxDistance(box, s.others_at_rest[i]) <= gap) return true;
  }
  return false;
}

// Whether the geometry of a pair that can touch comes within `gap` [m] (world at `state`).
bool geometryWithin(CollisionWorld& world, const Surroundings& s, const SimState& state, double gap) {
  world.update(state);
  return world.distance(s.all_robot, s.rigid_others, gap).found() || world.distance(s.rigid_robot, s.all_others, gap).found();
}

}  // namespace

long freeSpaceSteps(const TrialSetup& setup, const SimState& start, const JointTrajectory& path, double dt,
                    const FreeSpaceOptions& options) {
  const SceneModel& m = *setup.scene.model;
  const Surroundings around = surroundings(setup, start);
  std::optional<CollisionWorld> world;  // built only when the boxes come near (FCL's trees cost ms)
  const long check_steps = std::max(1L, std::lround(options.check_period / dt));
  const long lead_steps = std::lround(options.lead_time / dt);
  const long path_steps = static_cast<long>(std::floor(path.duration() / dt));
  auto stateAt = [&](long step) {
    SimState s = start;
    VecX q, qd;
    path.sample(std::min(step * dt, path.duration()), q, qd);
    setDeviceDofs(m, s, setup.arm, q);
    forwardKinematics(m, s);
    return s;
  };
  SimState here = stateAt(0);
  long free_until = 0;  // [steps] every interval before this one is free
  while (free_until < path_steps) {
    const long next_step = std::min(free_until + check_steps, path_steps);
    SimState next = stateAt(next_step);
    const double gap = kDisplacementSafety * largestDisplacement(m, around, here, next) + options.contact_margin;
    if (boxesWithin(m, around, here, gap)) {
      if (!world) world.emplace(setup.scene.model);
      if (geometryWithin(*world, around, here, gap)) break;
    }
    free_until = next_step;
    here = std::move(next);
  }
  return std::max(0L, free_until - lead_steps);
}

}  // namespace graspsim

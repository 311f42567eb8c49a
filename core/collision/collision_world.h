// CollisionWorld: collision and distance queries over a scene's geometry, on FCL. Like Drake's query
// object, the engine stays behind this header (pimpl): nothing here names an FCL type.
//
// One FCL object per scene geometry (meshes become one OBBRSS bounding-volume hierarchy per TriMesh,
// built once and shared) in a dynamic AABB tree broad phase. update(state) moves everything to the
// poses of a SimState; queries then compare two BodySets.
//
// Conventions shared by every query:
//  - Elements of the same body never collide with each other.
//  - Pairs of bodies joined directly by a joint or weld (model.parentBody(b) == other) are filtered,
//    as are pairs of two Fixed bodies (they cannot move, so any overlap is authored, as in Drake's
//    anchored-geometry filter) and pairs given to ignorePair(). The filter applies to all queries,
//    so "hand vs everything" does not report the hand's own joints.
//  - Results are in the world frame W.
//  - Primitives (box, sphere, cylinder, capsule) and ExtraMode::Convex volumes are solids: depths,
//    normals and signed distances are those of the solids.
//  - Meshes are surfaces (triangle soups): a shape strictly inside a closed mesh neither collides
//    with it nor has negative distance to it, and each contact carries one triangle's own depth and
//    normal (a sliver triangle crossing a capsule may report a sideways normal). Positive distances
//    to meshes are exact; negative ones only say "penetrating, by roughly this much". Extra
//    geometry meant as a solid volume (the planner's bounding prism) should use ExtraMode::Convex.
//
// Thread safety: queries are const and, as far as FCL 0.7's code shows, write nothing shared; but
// the supported (and tested) use is one instance per thread, and an instance must never be mutated
// (update, extra geometry, ignorePair) while another thread queries it. Copying is cheap and shares the immutable FCL geometry (mesh
// hierarchies); make the copies before the threads start, because creating FCL objects rewrites
// the cached local bounding box of the shared geometry.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/collision/body_set.h"
#include "core/common/math.h"
#include "core/scene/geometry.h"
#include "core/scene/model.h"
#include "core/scene/state.h"

namespace graspsim {

// One collision element: a geometry of a scene body, or an extra geometry.
struct ElementId {
  int body = -1;      // body index; -1 for extra geometry
  int geometry = -1;  // index into model.bodies[body].geometries; -1 for extra geometry
  int extra = -1;     // extra-geometry id; -1 for scene geometry
  bool isExtra() const { return extra >= 0; }
  bool operator==(const ElementId& o) const { return body == o.body && geometry == o.geometry && extra == o.extra; }
};

struct CollisionContact {
  ElementId a, b;           // a from the query's first set, b from the second
  Vec3 p_W = Vec3::Zero();  // contact point [m]
  Vec3 n_W = Vec3::Zero();  // unit normal pointing from a's geometry into b's (moving b along it separates)
  double depth = 0;         // penetration depth [m], >= 0
};

struct DistanceResult {
  // Signed minimum distance [m]: > 0 the gap between the nearest pair; < 0 the pair penetrates, and
  // its value is minus the deepest penetration depth (0 for touching). +infinity when no pair was
  // within the query's max_distance (or the sets were empty).
  double distance = std::numeric_limits<double>::infinity();
  ElementId a, b;             // the nearest pair, a from the first set
  Vec3 p_WA = Vec3::Zero();   // nearest point on a (when penetrating: the deepest contact's point)
  Vec3 p_WB = Vec3::Zero();   // nearest point on b (when penetrating: the same point)
  bool found() const { return distance < std::numeric_limits<double>::infinity(); }
};

// How an extra MeshShape is represented. Primitive shapes ignore it.
enum class ExtraMode {
  Surface,  // triangle soup (BVH): for arbitrary meshes; anything fully inside does not collide
  Convex,   // the mesh is a closed convex polytope (checked when added): solid, so a capsule inside it
            // collides; exact depths and ~10x faster than Surface (see the benchmark test)
};

class CollisionWorld {
 public:
  // Builds FCL geometry for every body geometry and places it at makeInitialState(model).
  explicit CollisionWorld(SceneModelPtr model);
  ~CollisionWorld();
  // Copies share the immutable FCL geometry but own their poses, broad phase and extra geometry.
  CollisionWorld(const CollisionWorld& other);
  CollisionWorld& operator=(const CollisionWorld& other);
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  const SceneModel& model() const;

  // Moves every scene geometry to X_WF[body frame] * X_BG of the state (forwardKinematics must have
  // run: state.X_WF has one pose per frame) and refits the broad phase.
  void update(const SimState& state);

  // Static geometry that is not part of the scene, posed in the world. Returns an id for BodySets;
  // ids are never reused. Throws InputError for an invalid shape (non-positive sizes, empty mesh,
  // a Convex mesh that is open or not convex).
  int addExtraGeometry(const std::string& name, const Shape& shape, const Pose& X_WG,
                       ExtraMode mode = ExtraMode::Surface);
  void setExtraPose(int id, const Pose& X_WG);
  void removeExtraGeometry(int id);
  void clearExtra();
  bool hasExtra(int id) const;
  const std::string& extraName(int id) const;

  // Never report collisions or distances between these two bodies (symmetric).
  void ignorePair(int body_a, int body_b);
  // Whether the pair is filtered for any reason (same body, adjacent, both fixed, ignored).
  bool isFiltered(int body_a, int body_b) const;

  // All bodies plus all current extra geometry.
  BodySet everything() const;

  // Whether any element of a touches or penetrates any element of b (stops at the first hit).
  bool inCollision(const BodySet& a, const BodySet& b) const;

  // Contacts between elements of a and of b, at most max_per_pair per geometry pair.
  std::vector<CollisionContact> contacts(const BodySet& a, const BodySet& b, int max_per_pair = 4) const;

  // Nearest (or most deeply penetrating) pair between a and b. Pairs farther apart than max_distance
  // are skipped, which prunes the search (inside a mesh's tree too: a small max_distance makes
  // "is anything within it?" cheap); then an empty result (distance = +inf) means "all farther".
  DistanceResult distance(const BodySet& a, const BodySet& b,
                          double max_distance = std::numeric_limits<double>::infinity()) const;

  // Self-collision inside a set: unordered body pairs (lower index first, sorted, unique) whose
  // geometries collide. Only bodies count; extra geometry in the set is ignored here (test bodies
  // against extra geometry with inCollision / contacts).
  std::vector<std::pair<int, int>> collidingPairs(const BodySet& set) const;

  // Opaque: defined in core/collision/collision_world_impl.h, which only this module includes.
  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace graspsim

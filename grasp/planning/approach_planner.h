// Step 1 of the method: search the approach (x, y, theta, phi) minimising f2D, every candidate
// verified collision-free by the collision checker (descent from above zmax, then closing until
// touch at h_touch) and reachable by the arm (IK within limits). See docs/approach-objective.md.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "grasp/planning/approach_objective.h"
#include "grasp/planning/bounding_volume.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

// Where the planner's object heights come from (docs/approach-objective.md, "Heights"):
// blind, the paper's protocol: the object is somewhere in [zmin, zmax], the database's extreme
// heights, and the fingers touch at h_touch below zmin; depth: the overhead camera's depth image
// gives the object's top, the volume ends just above it and the fingers touch in a band below it.
enum class HeightSource { Blind, Depth };
const char* heightSourceName(HeightSource s);

// The object's height as the depth image shows it (grasp/vision/depth_heights.h measures it).
struct MeasuredHeights {
  double top = 0;  // [m] highest visible point of the object above the table
  int pixels = 0;  // object pixels with a depth
};

struct PlannerConfig {
  BoundingVolumeKind volume = BoundingVolumeKind::Prism;
  HeightSource height_source = HeightSource::Blind;
  // [m] blind height limits. NaN (the default, "database" in JSON): the database's tallest and
  // lowest object heights over their support modes, filled in by resolveBlindHeights().
  double zmax = std::numeric_limits<double>::quiet_NaN();
  double zmin = std::numeric_limits<double>::quiet_NaN();
  double h_touch = 0.032;  // [m] blind fingertip touch height, < zmin; in depth mode the band's floor
  // Depth mode: the volume's top is the measured top + top_clearance; the fingers touch in the band
  // [max(h_touch, top - touch_band_depth), top - touch_below_top].
  double top_clearance = 0.005;     // [m]
  double touch_below_top = 0.012;   // [m] keeps the pad's touch point on the object, below its top edge
  double touch_band_depth = 0.07;   // [m] about the SDH's reach below the volume's top (the proximal
                                    //     links must stay clear of it while closing)
  ObjectiveWeights weights;
  ClosingConfig closing;
  // Global stage: random samples of (x, y) within `xy_radius` of the contour centroid, all yaw,
  // phi in [0, phi_max]; then the best are verified in f2D order.
  int global_samples = 3000;
  double xy_radius = 0.02;  // [m]
  double phi_max = kPi / 2;
  int max_verified = 300;   // candidates verified (collision + IK) at most
  int keep = 8;             // accepted approaches wanted before refinement
  int refine_iterations = 40;  // local (coordinate) refinement steps on the best accepted
  // Collision checks.
  double descent_clearance = 0.05;  // [m] the descent starts with the fingertips this far above zmax
  double descent_step = 0.01;       // [m] between checked descent poses
  int closing_steps = 6;            // checked poses during closing
  double touch_backoff = 0.002;     // [m] the last bit before touch is not checked (it touches)
  // Arm.
  std::string arm_device = "lwa3";
  std::string arm_flange = "lwa3_flange";
  // [rad] folded back behind the pedestal, out of the overhead camera's view
  std::vector<double> arm_home = {0.0, -0.6, 0.0, -1.6, 0.0, -0.8, 0.0};
  // Combined objective a1 (h - zmax) + a2 f2D (paper eq. 1), h the approach's touch height; off:
  // a1 = 0. In blind mode h is always h_touch, so a1 only shifts every score equally.
  double a1 = 0.0, a2 = 1.0;
  uint64_t seed = 1;
  int threads = 1;  // verification workers; results do not depend on it

  void validate() const;  // InputError naming the field
};

// The blind heights the planner uses: zmin/zmax as configured, or, where they are NaN, the
// database's (`database_zmin`, `database_zmax`). InputError when they end up inconsistent.
void resolveBlindHeights(PlannerConfig& config, double database_zmin, double database_zmax);

// The heights one plan works with: the volume's top and the band the fingertips touch in.
struct PlanHeights {
  HeightSource source = HeightSource::Blind;
  double zmax = 0;                   // [m] top of the bounding volume
  double touch_low = 0, touch_high = 0;  // [m] touch band (equal in blind mode: h_touch)
  double measured_top = std::numeric_limits<double>::quiet_NaN();  // [m] depth mode only
};

enum class CandidateStatus { Accepted, MissedBoundary, Collision, Unreachable };
const char* candidateStatusName(CandidateStatus s);

// A robot link meeting an obstacle in the pose that rejected a candidate.
struct CollisionHit {
  std::string link;             // robot body (hand or arm link)
  std::string obstacle;         // a fixed body of the cell (the table) or "bounding_volume"
  Vec3 point_W = Vec3::Zero();  // [m] a contact point of the pair, world frame
};

// Where verification rejected a candidate (docs/approach-objective.md, "Output").
struct Rejection {
  // "closing_range" (a finger cannot close far enough), "descent", "closing", "arm_reach" (no IK
  // solution), "arm" (the arm at the grasp pose collides); empty: not rejected by verification
  std::string phase;
  double palm_z = std::numeric_limits<double>::quiet_NaN();  // [m] palm height of the rejected pose
  int closing_step = 0;          // "closing": which of closing_steps (1-based)
  std::vector<CollisionHit> hits;  // collisions: each colliding (link, obstacle) pair, at most kMaxHits
  static constexpr int kMaxHits = 8;
};

// The hand as posed along the chosen approach, for inspection: each hand body's world pose.
struct HandPose {
  std::string label;  // "descent start", "grasp height", "closing k/N", "touch"
  Vec3 palm_W = Vec3::Zero();  // [m] palm frame origin
  std::vector<std::pair<std::string, Pose>> bodies;  // hand body name, body frame in the world
};

struct Approach {
  double x = 0, y = 0, theta = 0, phi = 0;
  double h = 0;              // touch height of the fingertips [m]
  double z = 0;              // palm height at grasp [m]
  ObjectiveResult objective;
  std::vector<double> closing;  // per finger, the closing parameter at touch [rad]
  std::vector<double> arm_q;    // arm joint positions at grasp height
  CandidateStatus status = CandidateStatus::MissedBoundary;
  std::string detail;           // why it was rejected
  Rejection rejection;          // where it was rejected (verified and rejected candidates)
  bool refinement = false;      // verified by the local refinement (else by the global stage)
  double score = 0;             // f2D, or the combined objective
};

struct PlanResult {
  BoundingVolume volume;
  PlanHeights heights;
  std::vector<Approach> ranked;          // accepted, best first
  std::vector<Approach> best_rejected;   // the best few rejected ones, for the report
  std::vector<Approach> verified_candidates;  // every verified candidate, in the order verified
  std::vector<HandPose> chosen_poses;    // the chosen approach: descent start, grasp height, closing
  int evaluated = 0, missed_boundary = 0, rejected_collision = 0, rejected_unreachable = 0, verified = 0;
  std::vector<std::vector<double>> arm_path;  // home, pre-approach (above zmax), descent..., grasp
  double seconds = 0;
  bool found() const { return !ranked.empty(); }
  const Approach& chosen() const { return ranked.front(); }
};

class ApproachPlanner {
 public:
  // `robot` is the scene the planner may know: robot cell without the object.
  ApproachPlanner(SceneModelPtr robot, PlannerConfig config, HandNames names = {});
  // `measured` (the depth image's heights) is required in depth mode and ignored when blind.
  PlanResult plan(const Contour2D& contour, const Vec3& camera_W, const MeasuredHeights* measured = nullptr) const;
  // The heights a plan uses for this config (and measurement, in depth mode).
  PlanHeights planHeights(const MeasuredHeights* measured) const;
  // Verify one candidate (exposed for tests): fills status, detail, z, closing and arm_q.
  void verify(Approach& a, const BoundingVolume& volume) const;
  const HandModel& hand() const { return hand_; }
  // The collision world candidates are checked in (robot, fixed bodies, the volume's pieces), built
  // once per plan; each verification works in a copy of it (approach_planner.cc says why). Opaque
  // outside approach_planner.cc.
  struct CheckWorld;

 private:
  // f2D on the volume's cross-section at the touch height h, and the eq. 1 score.
  Approach evaluate(double x, double y, double theta, double phi, double h, const BoundingVolume& volume) const;
  std::vector<std::vector<double>> armPath(const Approach& a, double zmax) const;
  // The hand's poses along the chosen approach: descent start, grasp height, each closing step.
  std::vector<HandPose> handPoses(const Approach& a, double zmax) const;
  // [m] palm height where the descent starts: the fingertips descent_clearance above zmax.
  double descentStartHeight(const Approach& a, double zmax) const;
  // The plan's stages: f2D on random samples; verification in score order (accepted and the first
  // rejected ones collected, counts in `result`); local refinement of the best accepted approach.
  std::vector<Approach> sampleCandidates(const PlanResult& plan) const;
  std::shared_ptr<const CheckWorld> checkWorld(const BoundingVolume& volume) const;
  void verifyIn(const CheckWorld& world, Approach& a, const BoundingVolume& volume) const;
  void verifyInScoreOrder(const CheckWorld& world, std::vector<Approach>& candidates, PlanResult& result,
                          std::vector<Approach>& accepted, std::vector<Approach>& rejected) const;
  Approach refine(const CheckWorld& world, Approach best, PlanResult& result) const;

  SceneModelPtr model_;
  PlannerConfig config_;
  HandModel hand_;
};

}  // namespace graspsim

// Step 1 of the method: search the approach (x, y, theta, phi) minimising f2D, every candidate
// verified collision-free by the collision checker (descent from above zmax, then closing until
// touch at h_touch) and reachable by the arm (IK within limits). See docs/approach-objective.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "grasp/planning/approach_objective.h"
#include "grasp/planning/bounding_volume.h"
#include "grasp/planning/hand_model.h"

namespace graspsim {

struct PlannerConfig {
  BoundingVolumeKind volume = BoundingVolumeKind::Prism;
  double zmax = 0.10;     // [m] upper height limit: the tallest database object in any support mode
  double zmin = 0.036;    // [m] lower height limit: the lowest (the banana lying, 36.8 mm)
  double h_touch = 0.032;  // [m] fingertip touch height, < zmin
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
  // Combined objective a1 (z - zmax) + a2 f2D (paper eq. 1) over touch heights; off: a1 = 0.
  double a1 = 0.0, a2 = 1.0;
  uint64_t seed = 1;
  int threads = 1;  // verification workers; results do not depend on it

  void validate() const;  // InputError naming the field
};

enum class CandidateStatus { Accepted, MissedBoundary, Collision, Unreachable };
const char* candidateStatusName(CandidateStatus s);

struct Approach {
  double x = 0, y = 0, theta = 0, phi = 0;
  double z = 0;              // palm height at grasp [m]
  ObjectiveResult objective;
  std::vector<double> closing;  // per finger, the closing parameter at touch [rad]
  std::vector<double> arm_q;    // arm joint positions at grasp height
  CandidateStatus status = CandidateStatus::MissedBoundary;
  std::string detail;           // why it was rejected
  double score = 0;             // f2D, or the combined objective
};

struct PlanResult {
  BoundingVolume volume;
  std::vector<Approach> ranked;          // accepted, best first
  std::vector<Approach> best_rejected;   // the best few rejected ones, for the report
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
  PlanResult plan(const Contour2D& contour, const Vec3& camera_W) const;
  // Verify one candidate (exposed for tests): fills status, detail, z, closing and arm_q.
  void verify(Approach& a, const BoundingVolume& volume) const;
  const HandModel& hand() const { return hand_; }

 private:
  Approach evaluate(double x, double y, double theta, double phi, const Contour2D& section) const;
  std::vector<std::vector<double>> armPath(const Approach& a) const;
  // The plan's stages: f2D on random samples; verification in score order (accepted and the first
  // rejected ones collected, counts in `result`); local refinement of the best accepted approach.
  std::vector<Approach> sampleCandidates(const Contour2D& section) const;
  void verifyInScoreOrder(std::vector<Approach>& candidates, PlanResult& result, std::vector<Approach>& accepted,
                          std::vector<Approach>& rejected) const;
  Approach refine(Approach best, const Contour2D& section, PlanResult& result) const;

  SceneModelPtr model_;
  PlannerConfig config_;
  HandModel hand_;
};

}  // namespace graspsim

#include "grasp/trial/support_modes.h"

#include <cmath>

#include "core/kinematics/forward.h"
#include "core/sim/simulator.h"
#include "grasp/support/support_poses.h"

namespace graspsim {

double objectHeight(const SceneModel& model, int body, const Pose& X_WB) {
  double top = -1e300;
  for (const Geometry& g : model.bodies[body].geometries) {
    if (const auto* m = std::get_if<MeshShape>(&g.shape)) {
      for (const Vec3& v : m->mesh->vertices) top = std::max(top, (X_WB * g.X_BG * v).z());
    } else {
      const Eigen::AlignedBox3d b = shapeBounds(g.shape);
      for (int k = 0; k < 8; ++k) top = std::max(top, (X_WB * g.X_BG * b.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k))).z());
    }
  }
  return top;
}

std::vector<SupportMode> supportModes(const ObjectScene& scene, int count, const std::string& engine, double settle_time) {
  const SceneModel& m = *scene.model;
  auto poses = computeSupportPoses(m, scene.object_body);
  if (static_cast<int>(poses.size()) < count) {
    // Too few distinct resting modes (a ball has one): take the most probable single faces, so a
    // campaign still gets `count` (equivalent) poses.
    SupportOptions faces;
    faces.merge_families = false;
    poses = computeSupportPoses(m, scene.object_body, faces);
  }
  std::vector<SupportMode> out;
  for (size_t k = 0; k < poses.size() && static_cast<int>(out.size()) < count; ++k) {
    SupportMode mode;
    mode.rank = static_cast<int>(out.size());
    mode.X_WB = poses[k].X_WB;
    mode.probability = poses[k].probability;
    if (!engine.empty()) {
      // Release it 1 mm above the table and let it settle; the arm is far away at its zero pose.
      PhysicsConfig config;
      config.engine = engine;
      SimState s = makeInitialState(m);
      Pose start = mode.X_WB;
      start.translation().z() += 0.001;
      setFloatingPose(m, s, m.bodies[scene.object_body].frame, start);
      Simulator sim(scene.model, config, s);
      const long steps = std::lround(settle_time / config.dt);
      bool ok = true;
      for (long i = 0; i < steps && ok; ++i) ok = sim.step();
      const Pose& end = sim.bodyStates()[scene.object_body].X_WB;
      mode.settle_rotation = rotationDistance(start.linear(), end.linear());
      mode.settle_shift = (end.translation() - start.translation()).norm();
      mode.verified = ok && mode.settle_rotation < 0.05 && mode.settle_shift < 0.01;
      if (!mode.verified) continue;
      mode.X_WB = end;
    }
    mode.height = objectHeight(m, scene.object_body, mode.X_WB);
    out.push_back(mode);
  }
  return out;
}

}  // namespace graspsim

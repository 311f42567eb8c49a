// Support (resting) poses of an object on a horizontal table (docs/support-poses.md): the faces of
// its convex hull it can rest on, each with its quasi-static probability and the pose that puts it
// there. Physics is not consulted; callers verify a pose by letting it settle in an engine.
#pragma once

#include <vector>

#include "core/common/math.h"
#include "core/scene/model.h"

namespace graspsim {

struct SupportOptions {
  int circle_segments = 64;         // points per circle on spheres, cylinders, capsules
  double coplanar_angle = 1e-3;     // [rad] hull triangles closer in normal than this...
  double coplanar_distance = 1e-5;  // [m] ...and with corners this close to its plane form one face
  double min_margin = 0;            // [m] a face is stable only if the COM projects deeper than this
                                    //     (and always deeper than 1e-9 of the object's size)
  // Adjacent stable faces whose normals differ by less than family_angle are one resting mode,
  // e.g. the facets of a tessellated can lying on its side, or of a ball. The mode's pose is its
  // face with the lowest COM; its probability the sum. false: every stable face is its own pose.
  bool merge_families = true;
  double family_angle = 0.25;  // [rad]
};

struct SupportPose {
  Pose X_WB = Pose::Identity();   // body pose: support face on z = 0, COM above (x, y) = (0, 0)
  double probability = 0;         // quasi-static probability of ending in this pose; all sum to 1
  Vec3 face_normal_B = -Vec3::UnitZ();  // outward normal of the support face in the body frame (→ −z in W)
  double height_of_com = 0;       // [m] COM height above the table
  double stability_margin = 0;    // [m] distance from the COM's projection to the face's nearest edge
  double face_area = 0;           // [m^2] of the support face
  std::vector<Vec3> face_B;       // the support polygon's corners in the body frame
  int faces = 1;                  // hull faces in this resting mode (> 1 for a merged family)
};

// Stable poses of a rigid body of the model, most probable first (ties: lower COM first). The
// hull is that of all the body's geometries (body_points.h); the COM is the body's. Throws
// InputError for a body without mass or geometry, a flat body, or a COM outside its hull.
std::vector<SupportPose> computeSupportPoses(const SceneModel& model, int body, const SupportOptions& options = {});

// Same for a point set (the object's surface points in its frame B) and its COM in B.
std::vector<SupportPose> computeSupportPoses(const std::vector<Vec3>& points_B, const Vec3& com_B,
                                             const SupportOptions& options = {});

}  // namespace graspsim

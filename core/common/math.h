// Math vocabulary shared by every module: Eigen types in SI units, and pose helpers.
// Naming follows Drake's monogram notation: X_AB is the pose of frame B in frame A,
// p_AQ the position of point Q in A, R_AB a rotation.
#pragma once

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace graspsim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Pose = Eigen::Isometry3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

constexpr double kPi = 3.14159265358979323846;

// Roll-pitch-yaw as in URDF: R = Rz(yaw) * Ry(pitch) * Rx(roll), angles in radians.
Mat3 rotationFromRpy(const Vec3& rpy);
Vec3 rpyFromRotation(const Mat3& R);
Pose makePose(const Vec3& p, const Vec3& rpy = Vec3::Zero());
Pose makePose(const Vec3& p, const Mat3& R);

// Rotation by angle about a unit axis, and the pose of a joint's motion.
Mat3 axisAngle(const Vec3& unit_axis, double angle);

// Angle of the rotation R_a^T * R_b (radians, in [0, pi]).
double rotationDistance(const Mat3& R_a, const Mat3& R_b);

}  // namespace graspsim

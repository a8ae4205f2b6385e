#pragma once
// How far one pose is from another, shared by the closed-form check and the
// numerical solver.

#include <cmath>

#include <Eigen/Geometry>

#include "tenon/kinematics/spatial.hpp"

namespace tenon::kinematics::detail {

/// Angle of the rotation between two rotation matrices (rad), accurate near 0
/// and near pi: atan2 of the sine (from the skew part) and the cosine (trace).
inline double RotationAngle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d r = a.transpose() * b;
  const Eigen::Vector3d v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (r.trace() - 1.0));
}

/// The rotation vector (axis times angle, world frame) that turns `current`
/// into `target`: log(target * current^T).
inline Eigen::Vector3d RotationError(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current) {
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(target * current.transpose()).normalized());
  return aa.angle() * aa.axis();
}

}  // namespace tenon::kinematics::detail

#include "tenon/kinematics/spatial.hpp"

#include <cmath>

namespace tenon::kinematics {

Axis Transform(const Pose& a_T_b, const Axis& axis_in_b) {
  return {a_T_b * axis_in_b.point, a_T_b.linear() * axis_in_b.direction};
}

Plane Transform(const Pose& a_T_b, const Plane& plane_in_b) {
  return {a_T_b * plane_in_b.point, a_T_b.linear() * plane_in_b.normal};
}

Pose PoseFromPositionQuaternion(const Eigen::Vector3d& position,
                                const Eigen::Vector4d& wxyz) {
  Eigen::Quaterniond q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  q.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = position;
  return pose;
}

bool IsRigid(const Eigen::Matrix4d& m, double tolerance) {
  if (!m.allFinite()) return false;
  if (m(3, 0) != 0.0 || m(3, 1) != 0.0 || m(3, 2) != 0.0 || m(3, 3) != 1.0) return false;
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthogonality = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return orthogonality <= tolerance && std::abs(r.determinant() - 1.0) <= tolerance;
}

double DistanceToLine(const Eigen::Vector3d& p, const Axis& axis) {
  return (p - axis.point).cross(axis.direction.normalized()).norm();
}

double SignedDistance(const Eigen::Vector3d& p, const Plane& plane) {
  return (p - plane.point).dot(plane.normal.normalized());
}

}  // namespace tenon::kinematics

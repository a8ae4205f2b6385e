#pragma once
// Frames, poses and the oriented geometric entities (points, axes, planes)
// that features and spatial relations are written in. Eigen is the vocabulary
// of this layer; nothing else is.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tenon::kinematics {

/// A rigid transform. Named by the frames it maps: `world_T_part` takes part
/// coordinates to world coordinates.
using Pose = Eigen::Isometry3d;

/// An oriented line: a point on it and a unit direction.
struct Axis {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

/// An oriented plane: a point on it and its unit normal.
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// `a_T_b * axis_in_b`: the axis expressed in frame a.
Axis Transform(const Pose& a_T_b, const Axis& axis_in_b);
/// `a_T_b * plane_in_b`: the plane expressed in frame a.
Plane Transform(const Pose& a_T_b, const Plane& plane_in_b);

/// A pose from a position and a unit quaternion given as (w, x, y, z).
/// The quaternion is normalised; the caller checks it is not zero.
Pose PoseFromPositionQuaternion(const Eigen::Vector3d& position,
                                const Eigen::Vector4d& wxyz);

/// Whether a 4x4 matrix is a rigid transform: orthonormal rotation block with
/// determinant +1 (within `tolerance`), last row exactly 0 0 0 1.
bool IsRigid(const Eigen::Matrix4d& m, double tolerance = 1e-6);

/// Distance from a point to the line of an axis.
double DistanceToLine(const Eigen::Vector3d& p, const Axis& axis);

/// Signed distance of a point from a plane, positive on the normal's side.
double SignedDistance(const Eigen::Vector3d& p, const Plane& plane);

}  // namespace tenon::kinematics

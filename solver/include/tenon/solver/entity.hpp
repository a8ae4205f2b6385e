#pragma once
// A geometric entity attached to a body: the arguments of spatial relations.

#include <Eigen/Core>

#include "tenon/kinematics/spatial.hpp"
#include "tenon/kinematics/spatial_relation.hpp"

namespace tenon::solver {

/// Which kind of entity an `Entity` is (the one vocabulary of
/// tenon/kinematics/spatial_relation.hpp).
using kinematics::EntityKind;

/// A point, axis, plane or thread rigidly attached to one body of a `Problem`.
/// Coordinates are in the body frame (`body_T_entity` style), in the problem's
/// length unit. `Problem::AddRelation` checks that the numbers are finite, the
/// direction non-zero (it is normalised there) and a thread's width positive.
struct Entity {
  /// What the entity is; decides which fields are used.
  EntityKind kind = EntityKind::kPoint;
  /// Index of the body, as returned by `Problem::AddBody`.
  int body = -1;
  /// The point (for an axis or thread: a point on the line; for a plane: a point on it), body frame.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// Axis/thread direction or plane normal, body frame, unit length. Unused for a point.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  /// Thread band width (length unit); 0 for other kinds.
  double width = 0.0;

  /// A point `p` (body frame) on body `body`.
  static Entity MakePoint(int body, const Eigen::Vector3d& p);
  /// An oriented axis (body frame) on body `body`.
  static Entity MakeAxis(int body, const kinematics::Axis& axis);
  /// An oriented plane (body frame) on body `body`.
  static Entity MakePlane(int body, const kinematics::Plane& plane);
  /// A thread: `axis.point` is the end of the band nearer the opening or free
  /// end, the band runs `width` back along `-axis.direction`.
  static Entity MakeThread(int body, const kinematics::Axis& axis, double width);
};

}  // namespace tenon::solver

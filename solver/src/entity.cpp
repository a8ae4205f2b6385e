#include "tenon/solver/entity.hpp"

namespace tenon::solver {

Entity Entity::MakePoint(int body, const Eigen::Vector3d& p) {
  Entity e;
  e.kind = EntityKind::kPoint;
  e.body = body;
  e.point = p;
  return e;
}

Entity Entity::MakeAxis(int body, const kinematics::Axis& axis) {
  Entity e;
  e.kind = EntityKind::kAxis;
  e.body = body;
  e.point = axis.point;
  e.direction = axis.direction;
  return e;
}

Entity Entity::MakePlane(int body, const kinematics::Plane& plane) {
  Entity e;
  e.kind = EntityKind::kPlane;
  e.body = body;
  e.point = plane.point;
  e.direction = plane.normal;
  return e;
}

Entity Entity::MakeThread(int body, const kinematics::Axis& axis, double width) {
  Entity e = MakeAxis(body, axis);
  e.kind = EntityKind::kThread;
  e.width = width;
  return e;
}

}  // namespace tenon::solver

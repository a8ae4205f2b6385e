#include "relation_cost.hpp"

#include <cmath>

namespace tenon::solver::internal {
namespace {

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// R(q) v for a unit quaternion q = (x, y, z, w): v + 2w (q_v x v) + 2 q_v x (q_v x v).
template <typename T>
Vec3<T> Rotate(const T* x, const Eigen::Vector3d& v) {
  const Vec3<T> qv(x[0], x[1], x[2]);
  const Vec3<T> vv = v.cast<T>();
  const Vec3<T> t = T(2) * qv.cross(vv);
  return vv + x[3] * t + qv.cross(t);
}

template <typename T>
Vec3<T> TransformPoint(const T* x, const Eigen::Vector3d& p) {
  return Rotate(x, p) + Vec3<T>(x[4], x[5], x[6]);
}

template <typename T>
T Max(const T& a, const T& b) {
  return a > b ? a : b;
}
template <typename T>
T Min(const T& a, const T& b) {
  return a < b ? a : b;
}

// Residuals, all dimensionless: differences of unit vectors (radians to first
// order) and lengths times 1/L. Each predicate uses residuals whose Jacobian
// keeps full rank at a solution (cross products and projections rather than
// squared norms), so the rank test at the solution sees every constraint.
struct PieceFunctor {
  Piece piece;

  template <typename T>
  bool operator()(const T* xa, const T* xb, T* r) const {
    const Entity& ea = piece.a;
    const Entity& eb = piece.b;
    const T s(piece.inv_length);
    const Vec3<T> pa = TransformPoint(xa, ea.point);
    const Vec3<T> pb = TransformPoint(xb, eb.point);
    const Vec3<T> da = Rotate(xa, ea.direction);
    const Vec3<T> db = Rotate(xb, eb.direction);
    auto put3 = [&r](int at, const Vec3<T>& v) {
      r[at] = v[0];
      r[at + 1] = v[1];
      r[at + 2] = v[2];
    };
    switch (piece.kind) {
      case RelationKind::kOpposed:
        put3(0, da + db);
        put3(3, (pa - pb).cross(db) * s);
        return true;
      case RelationKind::kAligned:
        put3(0, da - db);
        put3(3, (pa - pb).cross(db) * s);
        return true;
      case RelationKind::kParallel:
        put3(0, da.cross(db));
        return true;
      case RelationKind::kPerpendicular:
        r[0] = da.dot(db);
        return true;
      case RelationKind::kCoincident:
        put3(0, (pa - pb) * s);
        return true;
      case RelationKind::kColinear:  // compiled to on-line pieces
      case RelationKind::kOnLine:
        put3(0, (pa - pb).cross(db) * s);
        return true;
      case RelationKind::kOnPlane:
        r[0] = ((pa - pb).dot(db) - T(piece.offset)) * s;
        if (ea.kind == EntityKind::kAxis || ea.kind == EntityKind::kThread) r[1] = da.dot(db);
        return true;
      case RelationKind::kCoplanar:
        put3(0, da - db);
        r[3] = ((pa - pb).dot(db) - T(piece.offset)) * s;
        return true;
      case RelationKind::kAgainst:
        put3(0, da + db);
        r[3] = ((pa - pb).dot(db) - T(piece.offset)) * s;
        return true;
      case RelationKind::kEngaged: {
        put3(0, da + db);
        put3(3, (pa - pb).cross(db) * s);
        // Bands as intervals of the coordinate along b's axis. Band a runs from
        // pa back along -da; band b from pb back along -db. The hinge on the gap
        // between the intervals is zero (with zero gradient) while they overlap.
        const T a0 = pa.dot(db);
        const T a1 = (pa - da * T(ea.width)).dot(db);
        const T b1 = pb.dot(db);
        const T b0 = b1 - T(eb.width);
        const T lo = Max(Min(a0, a1), b0);
        const T hi = Min(Max(a0, a1), b1);
        r[6] = Max(T(lo - hi), T(0)) * s;
        return true;
      }
      case RelationKind::kDistance: {
        // sqrt is smoothed at 0 so that the Jacobian stays finite when the
        // points meet; the bias (1e-15 relative) is far below any tolerance.
        const Vec3<T> d = (pa - pb) * s;
        using std::sqrt;
        r[0] = sqrt(d.squaredNorm() + T(1e-30)) - T(piece.value * piece.inv_length);
        return true;
      }
    }
    return false;
  }
};

}  // namespace

PoseParameters ToParameters(const kinematics::Pose& world_T_body) {
  const Eigen::Quaterniond q(world_T_body.rotation());
  const Eigen::Quaterniond qn = q.normalized();
  const Eigen::Vector3d t = world_T_body.translation();
  return {qn.x(), qn.y(), qn.z(), qn.w(), t.x(), t.y(), t.z()};
}

kinematics::Pose FromParameters(const double* x) {
  Eigen::Quaterniond q(x[3], x[0], x[1], x[2]);
  q.normalize();
  kinematics::Pose pose = kinematics::Pose::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x[4], x[5], x[6]);
  return pose;
}

ceres::Manifold* NewPoseManifold() {
  return new ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>(
      ceres::EigenQuaternionManifold(), ceres::EuclideanManifold<3>());
}

int NumResiduals(const Piece& piece) {
  switch (piece.kind) {
    case RelationKind::kOpposed:
    case RelationKind::kAligned:
      return 6;
    case RelationKind::kParallel:
    case RelationKind::kCoincident:
    case RelationKind::kColinear:
    case RelationKind::kOnLine:
      return 3;
    case RelationKind::kPerpendicular:
    case RelationKind::kDistance:
      return 1;
    case RelationKind::kOnPlane:
      return (piece.a.kind == EntityKind::kAxis || piece.a.kind == EntityKind::kThread) ? 2 : 1;
    case RelationKind::kCoplanar:
    case RelationKind::kAgainst:
      return 4;
    case RelationKind::kEngaged:
      return 7;
  }
  return 0;
}

std::vector<Piece> CompilePieces(const Relation& relation, int relation_index, double inv_length) {
  std::vector<Piece> pieces;
  auto make = [&](RelationKind kind, const Entity& a, const Entity& b) {
    Piece p;
    p.kind = kind;
    p.a = a;
    p.b = b;
    p.offset = relation.offset.value_or(0.0);
    p.value = relation.value.value_or(0.0);
    p.inv_length = inv_length;
    p.relation = relation_index;
    pieces.push_back(p);
  };
  if (relation.kind == RelationKind::kColinear) {
    make(RelationKind::kOnLine, relation.arguments[0], relation.arguments[2]);
    make(RelationKind::kOnLine, relation.arguments[1], relation.arguments[2]);
  } else {
    make(relation.kind, relation.arguments[0], relation.arguments[1]);
  }
  return pieces;
}

ceres::CostFunction* NewPieceCost(const Piece& piece) {
  return new ceres::AutoDiffCostFunction<PieceFunctor, ceres::DYNAMIC, kPoseSize, kPoseSize>(
      new PieceFunctor{piece}, NumResiduals(piece));
}

}  // namespace tenon::solver::internal

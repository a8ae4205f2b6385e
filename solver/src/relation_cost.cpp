#include "relation_cost.hpp"

#include <algorithm>
#include <cmath>

#include <ceres/rotation.h>
#include <ceres/tiny_solver.h>
#include <ceres/tiny_solver_autodiff_function.h>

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
template <typename T>
bool PieceResiduals(const Piece& piece, const T* xa, const T* xb, T* r) {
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
    case Predicate::kOpposed:
      put3(0, da + db);
      put3(3, (pa - pb).cross(db) * s);
      return true;
    case Predicate::kAligned:
      put3(0, da - db);
      put3(3, (pa - pb).cross(db) * s);
      return true;
    case Predicate::kParallel:
      if (piece.direction_sign == 0) {
        put3(0, da.cross(db));
      } else {
        put3(0, da - db * T(piece.direction_sign));
      }
      return true;
    case Predicate::kPerpendicular:
      r[0] = da.dot(db);
      return true;
    case Predicate::kCoincident:
      put3(0, (pa - pb) * s);
      return true;
    case Predicate::kColinear:  // compiled to on-line pieces
    case Predicate::kOnLine:
      put3(0, (pa - pb).cross(db) * s);
      return true;
    case Predicate::kOnPlane:
      r[0] = ((pa - pb).dot(db) - T(piece.offset)) * s;
      if (ea.kind == EntityKind::kAxis || ea.kind == EntityKind::kThread) r[1] = da.dot(db);
      return true;
    case Predicate::kCoplanar:
      put3(0, da - db);
      r[3] = ((pa - pb).dot(db) - T(piece.offset)) * s;
      return true;
    case Predicate::kAgainst:
      put3(0, da + db);
      r[3] = ((pa - pb).dot(db) - T(piece.offset)) * s;
      return true;
    case Predicate::kEngaged: {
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
    case Predicate::kDistance: {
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

struct PieceFunctor {
  Piece piece;

  template <typename T>
  bool operator()(const T* xa, const T* xb, T* r) const {
    return PieceResiduals(piece, xa, xb, r);
  }
};

// The pieces of one body as a function of a step in a chart centred on its
// pose: the pose is exp(omega) * q, t + L v for the step (omega, v), so the
// chart is Euclidean (what TinySolver needs) out to a half turn, and every
// parameter is dimensionless like the residuals.
struct BodyChart {
  const std::vector<const Piece*>& pieces;
  const std::vector<PoseParameters>& poses;
  int body = -1;
  PoseParameters centre{};
  double length = 1.0;
  int residuals = 0;

  int NumResiduals() const { return residuals; }

  template <typename T>
  void Pose(const T* step, T* x) const {
    T q[4];  // (w, x, y, z)
    ceres::AngleAxisToQuaternion(step, q);
    const double w0 = centre[3], x0 = centre[0], y0 = centre[1], z0 = centre[2];
    x[3] = q[0] * w0 - q[1] * x0 - q[2] * y0 - q[3] * z0;
    x[0] = q[0] * x0 + q[1] * w0 + q[2] * z0 - q[3] * y0;
    x[1] = q[0] * y0 - q[1] * z0 + q[2] * w0 + q[3] * x0;
    x[2] = q[0] * z0 + q[1] * y0 - q[2] * x0 + q[3] * w0;
    for (int i = 0; i < 3; ++i) x[4 + i] = centre[static_cast<std::size_t>(4 + i)] + length * step[3 + i];
  }

  template <typename T>
  bool operator()(const T* step, T* r) const {
    T x[kPoseSize];
    Pose(step, x);
    T other[kPoseSize];
    int at = 0;
    for (const Piece* piece : pieces) {
      const bool first = piece->a.body == body;
      const PoseParameters& p = poses[static_cast<std::size_t>(first ? piece->b.body : piece->a.body)];
      for (int i = 0; i < kPoseSize; ++i) other[i] = T(p[static_cast<std::size_t>(i)]);
      if (!(first ? PieceResiduals(*piece, x, other, r + at) : PieceResiduals(*piece, other, x, r + at))) {
        return false;
      }
      at += internal::NumResiduals(*piece);
    }
    return true;
  }
};

using BodyFunction = ceres::TinySolverAutoDiffFunction<BodyChart, Eigen::Dynamic, kTangentSize>;

// A body's descent is only ended early at a cost this many times the
// squared tolerance or more: below, the next round refines a fit.
constexpr double kFarAboveTolerance = 1e4;

// Whether a body's descent has come to rest where its relations cannot all
// hold: at the chart's centre the gradient g = J^T r of the cost 1/2 |r|^2
// is all but zero against the cost, the Hessian H (J^T J plus the
// residuals' curvature, by forward differences of g) is positive
// semidefinite, so the point is a local minimum and not a saddle (from a
// saddle the descent goes on and may still fit), and the quadratic model
// 1/2 |r|^2 - 1/2 g^T H^+ g keeps more than half of the cost: no descent
// from here reaches zero. `sum_of_squares` is |r|^2 at the centre. Costs
// seven evaluations of the Jacobian, a third of a round; over the solver's
// benchmark families (chains, rings, grids, trees) it ended about half of
// the failing descents a round early and never one that the next round
// would have fitted or taken more than 1e-6 of the cost off.
bool AtNonzeroMinimum(const BodyFunction& function, double sum_of_squares) {
  const int m = function.NumResiduals();
  using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, kTangentSize>;
  Eigen::VectorXd r(m);
  Jacobian j(m, kTangentSize);
  auto gradient = [&](const Eigen::Matrix<double, kTangentSize, 1>& step, Eigen::Matrix<double, kTangentSize, 1>* g) {
    if (!function(step.data(), r.data(), j.data()) || !r.allFinite() || !j.allFinite()) return false;
    *g = j.transpose() * r;
    return true;
  };
  const Eigen::Matrix<double, kTangentSize, 1> zero = Eigen::Matrix<double, kTangentSize, 1>::Zero();
  Eigen::Matrix<double, kTangentSize, 1> g0, g;
  if (!gradient(zero, &g0)) return false;
  const double cost = 0.5 * sum_of_squares;
  const double jnorm = j.norm();
  // A stationary point: the gradient a vanishing part of what the cost and
  // the Jacobian's size would give (|J^T r| <= |J| |r|).
  if (!(g0.norm() <= 1e-4 * jnorm * std::sqrt(sum_of_squares))) return false;
  constexpr double kStep = 1e-6;  // chart units: radians, characteristic lengths
  Eigen::Matrix<double, kTangentSize, kTangentSize> h;
  for (int k = 0; k < kTangentSize; ++k) {
    Eigen::Matrix<double, kTangentSize, 1> step = zero;
    step[k] = kStep;
    if (!gradient(step, &g)) return false;
    h.col(k) = (g - g0) / kStep;
  }
  const Eigen::Matrix<double, kTangentSize, kTangentSize> sym = 0.5 * (h + h.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kTangentSize, kTangentSize>> eig(sym);
  const double top = eig.eigenvalues().maxCoeff();
  if (!(top > 0.0)) return false;
  double model = 0.0;  // what the quadratic model can take off
  for (int k = 0; k < kTangentSize; ++k) {
    const double lambda = eig.eigenvalues()[k];
    if (lambda < -1e-6 * top) return false;  // a descending direction: a saddle
    const double along = eig.eigenvectors().col(k).dot(g0);
    if (lambda <= 1e-6 * top) {
      if (along * along > 1e-12 * cost * top) return false;  // flat, yet sloping
      continue;
    }
    model += 0.5 * along * along / lambda;
  }
  return model < 0.5 * cost;
}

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
    case Predicate::kOpposed:
    case Predicate::kAligned:
      return 6;
    case Predicate::kParallel:
    case Predicate::kCoincident:
    case Predicate::kColinear:
    case Predicate::kOnLine:
      return 3;
    case Predicate::kPerpendicular:
    case Predicate::kDistance:
      return 1;
    case Predicate::kOnPlane:
      return (piece.a.kind == EntityKind::kAxis || piece.a.kind == EntityKind::kThread) ? 2 : 1;
    case Predicate::kCoplanar:
    case Predicate::kAgainst:
      return 4;
    case Predicate::kEngaged:
      return 7;
  }
  return 0;
}

std::vector<Piece> CompilePieces(const Relation& relation, int relation_index, double inv_length) {
  std::vector<Piece> pieces;
  auto make = [&](Predicate kind, const Entity& a, const Entity& b) {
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
  if (relation.kind == Predicate::kColinear) {
    make(Predicate::kOnLine, relation.arguments[0], relation.arguments[2]);
    make(Predicate::kOnLine, relation.arguments[1], relation.arguments[2]);
  } else {
    make(relation.kind, relation.arguments[0], relation.arguments[1]);
  }
  return pieces;
}

double PlaceBody(const std::vector<const Piece*>& pieces, int body, const std::vector<PoseParameters>& poses,
                 double length, double tolerance, PoseParameters* x) {
  BodyChart chart{pieces, poses, body, *x, length, 0};
  for (const Piece* p : pieces) chart.residuals += NumResiduals(*p);
  if (chart.residuals == 0) return 0.0;
  const BodyFunction function(chart);
  ceres::TinySolver<BodyFunction> solver;
  // Stop well inside the tolerance (the whole problem is checked against it
  // later), never on a small absolute change of an already small cost, and
  // soon at a minimum that is not a solution (a vanishing gradient), which is
  // where a body whose relations conflict ends.
  solver.options.cost_threshold = 0.5 * (1e-3 * tolerance) * (1e-3 * tolerance);
  solver.options.function_tolerance = 1e-30;
  solver.options.gradient_tolerance = 1e-3 * tolerance * 1e-3 * tolerance;
  solver.options.parameter_tolerance = 1e-12;
  solver.options.max_num_iterations = 20;
  double cost = HUGE_VAL;
  // A few rounds, each recentring the chart where the last one ended, so a
  // long rotation does not run off the chart's half turn.
  for (int round = 0; round < 3; ++round) {
    Eigen::Matrix<double, kTangentSize, 1> step = Eigen::Matrix<double, kTangentSize, 1>::Zero();
    const auto& summary = solver.Solve(function, &step);
    if (!std::isfinite(summary.final_cost) || !step.allFinite()) break;
    chart.Pose(step.data(), x->data());
    chart.centre = *x;
    const double previous = cost;
    cost = 2.0 * summary.final_cost;
    if (summary.status == decltype(solver)::COST_TOO_SMALL || !(cost < 0.5 * previous)) break;
    // Another round only where this one has not come to rest at a
    // minimum that is no solution (a descent whose relations conflict
    // ends there after 5 to 10 iterations and would spend the next round
    // on it).
    if (cost > kFarAboveTolerance * tolerance * tolerance && AtNonzeroMinimum(function, cost)) break;
  }
  return cost;
}

namespace {

// Whether residual `i` of a piece of kind `kind` is an angle (a difference of
// unit vectors) rather than a length divided by the characteristic length.
bool IsAngle(Predicate kind, int i) {
  switch (kind) {
    case Predicate::kOpposed:
    case Predicate::kAligned:
    case Predicate::kParallel:
    case Predicate::kCoplanar:
    case Predicate::kAgainst:
    case Predicate::kEngaged:
      return i < 3;
    case Predicate::kPerpendicular:
      return true;
    case Predicate::kOnPlane:
      return i == 1;
    case Predicate::kCoincident:
    case Predicate::kColinear:
    case Predicate::kOnLine:
    case Predicate::kDistance:
      return false;
  }
  return false;
}

bool Representable(const Entity& e) {
  return e.point.allFinite() && e.point.cwiseAbs().maxCoeff() <= kMaxMagnitude && std::abs(e.width) <= kMaxMagnitude;
}

}  // namespace

double PieceSquaredLengthError(const Piece& piece, const double* xa, const double* xb, double length, double scale) {
  if (!Representable(piece.a) || !Representable(piece.b) || !(std::abs(piece.offset) <= kMaxMagnitude) ||
      !(std::abs(piece.value) <= kMaxMagnitude) || !(length <= kMaxMagnitude)) {
    return HUGE_VAL;
  }
  for (int i = 0; i < kPoseSize; ++i) {
    if (!(std::abs(xa[i]) <= kMaxMagnitude) || !(std::abs(xb[i]) <= kMaxMagnitude)) return HUGE_VAL;
  }
  double r[7] = {0, 0, 0, 0, 0, 0, 0};
  if (!PieceResiduals(piece, xa, xb, r)) return HUGE_VAL;
  const double lever = std::max(scale, (TransformPoint(xa, piece.a.point) - TransformPoint(xb, piece.b.point)).norm());
  double sum = 0.0;
  for (int i = 0; i < NumResiduals(piece); ++i) {
    const double e = r[i] * (IsAngle(piece.kind, i) ? lever : length);
    sum += e * e;
  }
  return std::isfinite(sum) ? sum : HUGE_VAL;
}

ceres::CostFunction* NewPieceCost(const Piece& piece) {
  return new ceres::AutoDiffCostFunction<PieceFunctor, ceres::DYNAMIC, kPoseSize, kPoseSize>(
      new PieceFunctor{piece}, NumResiduals(piece));
}

}  // namespace tenon::solver::internal

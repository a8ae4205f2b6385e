#pragma once
// Private: relations compiled into Ceres residual blocks over body poses.
// Not installed; tests include it by relative path.

#include <array>
#include <vector>

#include <ceres/ceres.h>

#include "tenon/kinematics/spatial.hpp"
#include "tenon/solver/relation.hpp"

namespace tenon::solver::internal {

/// Size of a pose parameter block: unit quaternion (x, y, z, w; Eigen's memory
/// order) then translation.
inline constexpr int kPoseSize = 7;
/// Size of its tangent space: rotation vector (world frame, applied on the
/// left) then translation.
inline constexpr int kTangentSize = 6;

/// A pose parameter block.
using PoseParameters = std::array<double, kPoseSize>;

/// world_T_body as a parameter block.
PoseParameters ToParameters(const kinematics::Pose& world_T_body);
/// A parameter block as a pose (the quaternion is normalised).
kinematics::Pose FromParameters(const double* x);

/// A new manifold for a pose block: EigenQuaternionManifold x EuclideanManifold<3>.
ceres::Manifold* NewPoseManifold();

/// One residual block: a relation between an entity on body `a.body` and one
/// on body `b.body`. Colinear compiles to two on-line pieces, every other
/// relation to one piece.
struct Piece {
  Predicate kind = Predicate::kCoincident;
  Entity a;
  Entity b;
  double offset = 0.0;
  double value = 0.0;
  /// 1 / characteristic length: lengths are multiplied by it.
  double inv_length = 1.0;
  /// Index of the relation in the problem.
  int relation = -1;
  /// For parallel only: 0 admits both directions (the predicate), +1 only
  /// equal and -1 only opposite directions (one discrete branch of it, as
  /// the conflict evidence searches them one at a time).
  int direction_sign = 0;
};

/// Residual count of a piece.
int NumResiduals(const Piece& piece);

/// The pieces of a validated relation.
std::vector<Piece> CompilePieces(const Relation& relation, int relation_index, double inv_length);

/// Moves `*x`, the pose of `body`, to minimise the residuals of `pieces`
/// (each has `body` as one of its two bodies) with every other body held at
/// its pose in `poses`: Levenberg-Marquardt over the one body
/// (ceres::TinySolver), which costs microseconds where a Ceres problem costs
/// a setup. `length` is the characteristic length; the solve stops once the
/// residual norm is far below `tolerance`, or where a round of the descent
/// has come to rest at a local minimum that is no solution (a positive
/// semidefinite Hessian whose quadratic model keeps most of the cost).
/// Returns the final sum of squares.
double PlaceBody(const std::vector<const Piece*>& pieces, int body, const std::vector<PoseParameters>& poses,
                 double length, double tolerance, PoseParameters* x);

/// Numbers beyond this magnitude (length units) make the residuals' squares
/// overflow: a relation with such an entity, offset or value, or judged at
/// such a pose, is never satisfied.
inline constexpr double kMaxMagnitude = 1e150;

/// The error of `piece` at poses `xa`, `xb` in length units: its length
/// residuals times `length` (the characteristic length), its angle residuals
/// (radians) times the lever they act over, the larger of `scale` (the
/// relation's own size) and the distance between the two entities' points.
/// Returns the squared norm, or HUGE_VAL when a number is not finite or
/// beyond `kMaxMagnitude`.
double PieceSquaredLengthError(const Piece& piece, const double* xa, const double* xb, double length, double scale);

/// Autodiff cost over the pose blocks of `piece.a.body` then `piece.b.body`.
ceres::CostFunction* NewPieceCost(const Piece& piece);

}  // namespace tenon::solver::internal

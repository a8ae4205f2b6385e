#pragma once
// Private: a subset of a problem's relations as a Ceres problem over the
// poses of the bodies they touch.

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/SparseCore>
#include <ceres/ceres.h>

#include "relation_cost.hpp"
#include "tenon/solver/problem.hpp"
#include "tenon/solver/solver_options.hpp"

namespace tenon::solver::internal {

/// Poses of every body of a problem, one parameter block each.
using PoseState = std::vector<PoseParameters>;

/// A Ceres problem over `relations` whose parameter blocks live in `*state`
/// (which must outlive it and not be resized). Fixed bodies are constant.
class CompiledProblem {
 public:
  /// Compiles `relations` (indices into `problem.relations()`).
  CompiledProblem(const Problem& problem, std::vector<int> relations, double inv_length, PoseState* state);

  /// The relations, as given.
  const std::vector<int>& relations() const { return relations_; }
  /// Non-fixed bodies the relations touch, sorted.
  const std::vector<int>& moving_bodies() const { return moving_; }

  /// Places the moving bodies one at a time, from their poses in `*state`:
  /// next is always the body with the most residual rows to bodies already
  /// placed (fixed bodies are placed from the start; a component without one
  /// keeps its first body where it is), and it is moved to satisfy those
  /// relations alone, from its pose, then half turns about its own axes,
  /// then seeded random orientations (`seed`), until one start does. Each
  /// body is a six-parameter problem, so a start far from the solution costs
  /// microseconds per body instead of failing a long chain's global descent.
  void Place(const SolverOptions& options, std::uint64_t seed);

  /// Levenberg-Marquardt from the current poses in `*state`.
  void Minimize(const SolverOptions& options);

  /// Scaled residual norm of each relation (parallel to `relations()`).
  std::vector<double> RelationResiduals() const;

  /// Jacobian in the tangent space at the current poses: one row per
  /// residual, 6 columns per moving body (rotation vector, then translation
  /// divided by the characteristic length so that every column is
  /// dimensionless). `relation_rows`, if given, receives the [begin, end) row
  /// range of each relation. Rotation columns are per radian (rotation
  /// vector in the world frame about the body origin). An inequality row
  /// (engaged's band overlap) whose residual is <= `inactive_below` is zero.
  Eigen::SparseMatrix<double> Jacobian(std::vector<std::pair<int, int>>* relation_rows = nullptr,
                                       double inactive_below = 0.0) const;

 private:
  const Problem& problem_;
  std::vector<int> relations_;
  double inv_length_;
  PoseState* state_;
  std::vector<Piece> pieces_;
  std::vector<int> piece_relation_;  // position in relations_
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_;
  std::unique_ptr<ceres::Manifold> manifold_;
  std::unique_ptr<ceres::Problem> ceres_;
  std::vector<int> moving_;
  std::vector<int> column_of_body_;  // per body: first column, or -1
};

}  // namespace tenon::solver::internal

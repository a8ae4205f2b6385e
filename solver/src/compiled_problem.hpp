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
  /// `direction_signs`, when not empty, is parallel to `relations`: a
  /// parallel relation given +1 or -1 is compiled as that one branch of it
  /// (directions equal or opposite; see `Piece::direction_sign`).
  CompiledProblem(const Problem& problem, std::vector<int> relations, double inv_length, PoseState* state,
                  const std::vector<int>& direction_signs = {});

  /// The relations, as given.
  const std::vector<int>& relations() const { return relations_; }
  /// The problem they belong to.
  const Problem& problem() const { return problem_; }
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
  /// With `give_up_when_open`, a cycle that neither the closing body's fits
  /// nor the local descent closes is not searched over branches: the
  /// placement stops there (the bodies after it keep their poses) and is
  /// not tried again in the order by index, so that a start that only looks
  /// for another solution gives up fast.
  void Place(const SolverOptions& options, std::uint64_t seed, bool give_up_when_open = false);

  /// Whether the placement order closes a cycle: some body is placed against
  /// two or more bodies placed before it (or a fixed one and another).
  bool HasCycles() const;

  /// Places the moving bodies in the order of `Place`, but keeps up to
  /// `width` partial placements (a beam) instead of one, so that the
  /// discrete branches of the joints on a cycle (a `parallel` turned over, a
  /// tilt on the other side) are chosen by the cycles that must close rather
  /// than body by body. Each body's branches are the distinct local
  /// solutions from its pose in `prior`, its three half turns and seeded
  /// random orientations; a placement scores the distance of every placed
  /// body from its pose in `prior` (radians squared plus squared fractions
  /// of the characteristic length, as a pose-graph prior) plus 1e4 times the
  /// relations left unsatisfied (squared residuals). Leaves `*state` at the
  /// best placement and returns its score. A body tied to one placed body
  /// is fitted from 8 starts, or from `discrete_starts` (when more) where two
  /// of the first reach the same fit (its branches are discrete, as a welded
  /// joint's: a few starts miss one of them); `*discrete`, if given, is set
  /// to whether any body's were.
  double PlaceBranches(const SolverOptions& options, std::uint64_t seed, const PoseState& prior, int width,
                       int discrete_starts = 0, bool* discrete = nullptr);

  /// Levenberg-Marquardt from the current poses in `*state`.
  void Minimize(const SolverOptions& options);

  /// Scaled residual norm of each relation (parallel to `relations()`).
  std::vector<double> RelationResiduals() const;

  /// Error of each relation in length units at the current poses (parallel
  /// to `relations()`; see `PieceSquaredLengthError`); `scale_of` gives the
  /// size of every relation of the problem, by problem index.
  std::vector<double> LengthErrors(const std::vector<double>& scale_of) const;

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

  // One step of the placement: a body and its pieces to bodies placed before
  // it (none for an anchor, left where it is).
  struct Step {
    int body = -1;
    std::vector<int> pieces;
    int neighbours = 0;  // distinct bodies those pieces reach
  };
  // `by_index`: ties broken by index alone (the order before cycles were
  // closed as soon as they can be), the placement's second try.
  std::vector<Step> Order(bool by_index = false) const;
  // One placement along `steps`; false when a cycle was left open.
  bool PlaceAlong(const std::vector<Step>& steps, const SolverOptions& options, std::uint64_t seed,
                  bool give_up_when_open);
  // Squared scaled residual of piece `i` at the current poses (HUGE_VAL
  // where it cannot be evaluated); `r` is scratch.
  double PieceSquare(std::size_t i, std::vector<double>* r) const;
  // Whether every piece has a squared scaled residual within the tolerance.
  bool PiecesHold(const SolverOptions& options) const;
  // The placement's local closure, as incremental bundle adjustment does
  // (Snavely et al., "Modeling the world from Internet photo collections",
  // IJCV 2008, re-optimise as views are added): `body` closes a cycle that
  // none of its own fits closes, so the bodies placed near it (a hinge on
  // the cycle has turned the wrong way in the placement) move with it, by
  // the joint descent over the relations among placed bodies, the rest
  // held. Keeps the result and returns true when each of those relations
  // then has a squared scaled residual <= tolerance^2; otherwise puts the
  // poses back.
  // The window is the placed moving bodies within `depth` joints of `body`,
  // at most `max_bodies` of them, nearest first.
  bool CloseLocally(int body, const std::vector<bool>& placed, double tolerance, int depth = 8,
                    std::size_t max_bodies = 64);
  // When that fails: the cycle's branch is searched on the bodies next to
  // `body` that only one other placed body holds (each placed freely, on a
  // branch its start chose) and that lie on a short cycle through `body`:
  // each is placed again from its half turns and from random orientations
  // (samples of its discrete and continuous branches: a hinge's flip and
  // its angle), `body` fitted to it; a fit that holds is kept, else the
  // pair with its placed neighbours is closed by a local descent
  // (CloseLocally, one joint deep) from each sample, the least misfit
  // first. Keeps the first that closes and returns true, else puts the
  // poses back.
  bool CloseByBranches(int body, const std::vector<bool>& placed, const SolverOptions& options, std::uint64_t seed);
  // Whether a placed body of `targets` other than `from` is reached from
  // `from` within `max_joints` joints among placed bodies, not through
  // `body`: `from` and that target close a cycle through `body` of at most
  // max_joints + 2 joints.
  bool ShortCycle(int from, int body, const std::vector<int>& targets, const std::vector<bool>& placed,
                  int max_joints) const;
};

}  // namespace tenon::solver::internal

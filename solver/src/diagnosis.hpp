#pragma once
// Private: degrees of freedom, free motions and redundant relations from the
// rank structure of the constraint Jacobian at a solution.

#include <optional>
#include <vector>

#include <Eigen/SparseCore>

#include "compiled_problem.hpp"
#include "tenon/solver/summary.hpp"

namespace tenon::solver::internal {

/// The diagnosis of one component.
struct Diagnosis {
  /// Per moving body of the component (parallel to `CompiledProblem::moving_bodies()`).
  std::vector<int> dof;
  std::vector<std::vector<FreeMotion>> free_motions;
  /// Nullity of the whole component's Jacobian.
  int nullity = 0;
  /// Relations (problem indices) whose removal leaves the rank unchanged.
  /// The caller keeps only satisfied ones.
  std::vector<int> rank_redundant;
  /// False when the redundancy test was skipped (sparse path).
  bool complete = true;
};

/// Diagnoses `compiled` at the current poses. Columns are scaled to unit norm
/// and singular values below `options.rank_tolerance` times the largest count
/// as zero, so the test does not depend on the unit of length.
Diagnosis Diagnose(const CompiledProblem& compiled, const PoseState& state, double length,
                   const SolverOptions& options);

/// Entries of Z = (L D L^T)^-1 inside the pattern of L and on the diagonal,
/// for a unit lower triangular L: the selected inverse of a sparse LDL^T
/// factorisation (Takahashi's recurrence). Indices are those of L: for
/// Eigen's factor of P A P^T, A^-1(r, c) is Z(P r, P c).
struct SparseInverse {
  /// Z(i, j) for i > j, in the pattern of L.
  Eigen::SparseMatrix<double> lower;
  Eigen::VectorXd diagonal;

  /// Z(i, j) in either order, or nothing when (i, j) is outside the pattern.
  std::optional<double> Entry(Eigen::Index i, Eigen::Index j) const;
};

/// The selected inverse of L D L^T from `l`, the strictly lower entries of L
/// (column major, as Eigen's SimplicialLDLT stores them), and `d`. The
/// recurrence needs, for every column j, the pairs of its rows to be in the
/// pattern too; that holds for a symbolic Cholesky pattern (the one Eigen
/// keeps, entries that cancel to zero included), and nothing is returned
/// when it does not.
std::optional<SparseInverse> SelectedInverse(const Eigen::SparseMatrix<double>& l, const Eigen::VectorXd& d);

/// The six free motions of an unconstrained body at `world_T_body`.
std::vector<FreeMotion> AllMotions(const kinematics::Pose& world_T_body);

}  // namespace tenon::solver::internal

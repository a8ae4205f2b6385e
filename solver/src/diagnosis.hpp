#pragma once
// Private: degrees of freedom, free motions and redundant relations from the
// rank structure of the constraint Jacobian at a solution.

#include <vector>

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

/// The six free motions of an unconstrained body at `world_T_body`.
std::vector<FreeMotion> AllMotions(const kinematics::Pose& world_T_body);

}  // namespace tenon::solver::internal

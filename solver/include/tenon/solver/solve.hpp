#pragma once
// Entry point of the spatial-relation solver.

#include "tenon/solver/problem.hpp"
#include "tenon/solver/solver_options.hpp"
#include "tenon/solver/summary.hpp"

namespace tenon::solver {

/// Finds poses of the non-fixed bodies satisfying the relations of `problem`
/// (Levenberg-Marquardt on the pose manifold, each independent component
/// separately, from several deterministic starts) and diagnoses the result:
/// degrees of freedom and free motions per body, redundant relations, and
/// when the relations are inconsistent a smallest conflicting set.
/// "Inconsistent" is an answer (`Summary::status`), not an error.
/// Throws `InvalidArgument` if `options` is invalid; nothing else escapes.
Summary Solve(const Problem& problem, const SolverOptions& options = {});

}  // namespace tenon::solver

#pragma once
// Entry point of the spatial-relation solver.

#include "tenon/solver/problem.hpp"
#include "tenon/solver/solver_options.hpp"
#include "tenon/solver/summary.hpp"

namespace tenon::solver {

/// Finds poses of the non-fixed bodies satisfying the relations of `problem`
/// and diagnoses the result. Each independent component is solved
/// separately, from several deterministic starts (the given poses, then
/// perturbations of them). A start is first refined body by body (each body
/// against the relations to the bodies placed before it, from the fixed ones
/// outwards; see `SolverOptions::place_sequentially`); only if that leaves a
/// relation unsatisfied, as a loop can, does Levenberg-Marquardt on the pose
/// manifold move all the bodies together. The diagnosis gives the
/// degrees of freedom and free motions per body, redundant relations, and
/// when the relations are inconsistent a smallest conflicting set.
/// degrees of freedom and free motions per body, redundant relations, and
/// when the relations are inconsistent a smallest conflicting set.
/// "Inconsistent" is an answer (`Summary::status`), not an error.
/// Throws `InvalidArgument` if `options` is invalid; nothing else escapes.
Summary Solve(const Problem& problem, const SolverOptions& options = {});

}  // namespace tenon::solver

#pragma once
// Options of `Solve`, checked by `SolverOptions::Validate`.

#include <cstdint>

namespace tenon::solver {

/// How `Solve` searches and diagnoses. Residuals are dimensionless: lengths
/// are divided by the problem's characteristic length (see `Summary`), angles
/// are in radians (as differences of unit vectors).
struct SolverOptions {
  /// Levenberg-Marquardt iterations per start, > 0.
  int max_iterations = 200;
  /// Starts per independent component, >= 1: the given poses, then
  /// deterministic seeded random perturbations of them.
  int num_starts = 4;
  /// Whether each start is first refined body by body (see `Solve`): every
  /// moving body in turn is solved against the relations to the bodies
  /// before it, so that starts far from the solution still converge.
  bool place_sequentially = true;
  /// Placements kept by the branch search (see `Solve`), >= 0: where the
  /// body-by-body placement leaves a cycle of relations open, the bodies
  /// are placed again keeping this many partial placements, so that each
  /// joint's discrete branch is chosen by the cycles it is on. 0 turns the
  /// search off.
  int branch_width = 8;
  /// Seed of the perturbations; the same input and seed give the same output.
  std::uint64_t seed = 1;
  /// A relation is satisfied when its scaled residual norm is <= this; in (0, 1).
  double residual_tolerance = 1e-6;
  /// Relative singular-value threshold of the rank test; in (0, 1).
  double rank_tolerance = 1e-6;
  /// Which discrete alternative to return in a component that has several
  /// (0 = the one reached from the given poses when it solves); >= 0. A
  /// component with fewer alternatives returns its first.
  int alternative = 0;
  /// Compute degrees of freedom, free motions and redundant relations.
  bool diagnose = true;
  /// When inconsistent, compute a smallest conflicting set of relations.
  bool find_conflicts = true;
  /// Components whose tangent space has more columns than this (6 per
  /// moving body) use the sparse rank test instead of a dense SVD; > 0.
  int max_dense_columns = 120;
  /// Whether the sparse rank test also finds redundant relations (a
  /// factorisation with the free motions taken out and its selected
  /// inverse: about the cost of the rank test again). When false, large
  /// components report no redundancy and `Summary::diagnosis_complete` is
  /// false.
  bool sparse_redundancy = true;

  /// Throws `InvalidArgument` naming the first option out of range.
  void Validate() const;
};

}  // namespace tenon::solver

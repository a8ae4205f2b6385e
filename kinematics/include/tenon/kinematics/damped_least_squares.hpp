#pragma once
// The numerical inverse kinematics for any DH arm: damped least squares
// (Levenberg-Marquardt with an adaptive damping) from a seed, with seeded
// random restarts. Deterministic: the same arm, target, seed and options give
// the same answer.

#include <cstdint>
#include <string>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/serial_arm.hpp"

namespace tenon::kinematics {

/// Options of `SolveDampedLeastSquares`. `Validate` says what is wrong.
struct DlsOptions {
  /// Iterations (Jacobian evaluations) per start, > 0.
  int max_iterations = 100;
  /// Random restarts after the seed's start fails, >= 0; each start is uniform
  /// within the joint limits.
  int restarts = 4;
  /// Seed of the restarts' random generator.
  std::uint64_t random_seed = 1;
  /// Converged when the tool position is this close to the target (length unit), > 0.
  double position_tolerance = 1e-6;
  /// Converged when the tool orientation is this close (rad), > 0.
  double orientation_tolerance = 1e-9;
  /// Initial damping lambda (dimensionless, on the reach-scaled error), > 0.
  double initial_damping = 1e-3;

  /// An empty string if the options are usable, else what is wrong.
  std::string Validate() const;
};

/// What `SolveDampedLeastSquares` found.
struct DlsResult {
  /// Whether q reaches the target within the tolerances.
  bool converged = false;
  /// The best joint vector found (within the limits), rad.
  JointVector q;
  /// Distance from the tool position at q to the target's (length unit).
  double position_error = 0.0;
  /// Rotation angle between the tool orientation at q and the target's (rad).
  double orientation_error = 0.0;
  /// Iterations used over all starts.
  int iterations = 0;
  /// Starts tried (1 + restarts used).
  int starts = 0;
};

/// Seeks q within the joint limits with WorldTTool(q) = world_T_tool, from
/// `seed` (brought into the limits first), by damped least squares on the
/// position error and the reach-scaled rotation error; restarts from random
/// joint vectors when a start stalls or runs out of iterations. Never throws
/// for an unreachable target: it returns converged = false and the best q.
/// Throws tenon::InvalidArgument if the seed has the wrong size or is not
/// finite, the target not rigid, or the options are invalid.
DlsResult SolveDampedLeastSquares(const SerialArm& arm, const Pose& world_T_tool, const JointVector& seed,
                                  const DlsOptions& options = {});

}  // namespace tenon::kinematics

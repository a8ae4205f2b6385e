#pragma once
// Inverse kinematics: every closed-form solution for UR-type and PUMA-type
// arms, the damped least-squares solver for any other DH arm.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tenon/core/error.hpp"
#include "tenon/kinematics/damped_least_squares.hpp"
#include "tenon/kinematics/serial_arm.hpp"

namespace tenon::kinematics {

/// The outcome of `SolveIk`.
enum class IkStatus {
  kSolved,         ///< at least one solution within the joint limits
  kOutsideLimits,  ///< the pose is reachable in closed form, but only outside the joint limits
  kUnreachable,    ///< closed form: the pose is out of the arm's workspace
  kNotConverged,   ///< numerical: no solution found from the seed and the restarts
};

/// Spelling of a status: "solved", "outside limits", "unreachable", "not converged".
const char* IkStatusName(IkStatus status);

/// Options of `SolveIk`.
struct IkOptions {
  /// Joint vector the answers are chosen near (rad): among the 2 pi turns a
  /// joint's limits admit, the nearest to it; at a singularity the free joint
  /// takes its value; solutions come sorted by distance from it. Also the
  /// numerical solver's seed. Default: all zeros.
  std::optional<JointVector> reference;
  /// A closed-form solution whose computation clamped an acos or asin
  /// argument onto +-1 (a target at or just beyond the workspace's edge) is
  /// kept only when it reproduces the target this well (length unit, rad);
  /// also the numerical solver's tolerance.
  double position_tolerance = 1e-6;
  /// See `position_tolerance`.
  double orientation_tolerance = 1e-9;
  /// Check every closed-form solution by forward kinematics, not only the
  /// clamped ones (about twice the time; the tests show it drops nothing).
  bool check_every_solution = false;
  /// Use the numerical solver even when a closed form exists.
  bool force_numerical = false;
  /// The numerical solver's options (its tolerances are set from the two above).
  DlsOptions numerical;
};

/// Every solution `SolveIk` found.
struct IkResult {
  /// What happened.
  IkStatus status = IkStatus::kUnreachable;
  /// The solutions within the joint limits, no two alike, nearest the reference
  /// first: up to 8 in closed form, at most 1 numerically (rad).
  std::vector<JointVector> solutions;
  /// Whether the closed form answered (else the numerical solver did).
  bool closed_form = false;
  /// Closed-form candidates that reproduce the target before the limits were
  /// applied (branches that coincide at a singularity count once each).
  int solutions_ignoring_limits = 0;
  /// For a status other than kSolved, why, in words.
  std::string reason;
};

/// Joint vectors q within the limits with arm.WorldTTool(q) = world_T_tool
/// (world frame). For a kThreeParallel arm (UR: Hawkins's shoulder / wrist
/// decomposition) or a kSphericalWrist arm (PUMA: wrist-centre decoupling),
/// every solution, up to 8; at a wrist singularity one of each continuum (the
/// free joint at the reference). Otherwise, or with force_numerical, the
/// damped least-squares solver from the reference. Throws
/// tenon::InvalidArgument if the target is not rigid or the reference has the
/// wrong size or is not finite.
IkResult SolveIk(const SerialArm& arm, const Pose& world_T_tool, const IkOptions& options = {});

/// The closed-form solutions of a 6-joint arm in fixed storage (no heap
/// allocation): what `SolveIk` returns for a closed-form arm, without the
/// vectors and the reason's text.
struct ClosedFormSolutions {
  /// kSolved, kOutsideLimits or kUnreachable, as in `IkResult`.
  IkStatus status = IkStatus::kUnreachable;
  /// How many entries of `q` are solutions (0 to 8).
  int count = 0;
  /// As `IkResult::solutions_ignoring_limits`.
  int solutions_ignoring_limits = 0;
  /// The solutions (rad), within the joint limits, no two alike, nearest the
  /// reference first: the first `count` entries.
  std::array<std::array<double, 6>, 8> q{};
};

/// The closed form of `SolveIk` alone, writing into `out` with no heap
/// allocation (the caller's storage; the solver for many poses of a 6-joint
/// arm). Returns false, `out` untouched, when the arm has no closed form
/// (ArmStructure::kGeneral); `force_numerical` and `numerical` are ignored.
/// Throws tenon::InvalidArgument as `SolveIk` does.
bool SolveIkClosedForm(const SerialArm& arm, const Pose& world_T_tool, const IkOptions& options,
                       ClosedFormSolutions& out);

}  // namespace tenon::kinematics

#pragma once
// The outcome of `Solve`: poses, per-relation residuals and the diagnosis.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "tenon/kinematics/spatial.hpp"

namespace tenon::solver {

/// Whether the relations could be satisfied.
enum class SolveStatus {
  kSolved,        ///< every relation holds within `SolverOptions::residual_tolerance`
  kInconsistent,  ///< some relations cannot hold together, with evidence (see `Summary::conflicts`)
  /// No start and no branch tried satisfied every relation, and no set of
  /// relations was shown to conflict: `Summary::unsatisfied` names the
  /// relations left unsatisfied and `Summary::message` what was tried.
  kUndecided,
};

/// "solved", "inconsistent" or "undecided", as in the `tenon solve` JSON.
const char* SolveStatusName(SolveStatus status);

/// Kind of an elementary free motion of a body.
enum class MotionKind {
  kRotation,     ///< rotation about a line
  kTranslation,  ///< translation along a direction
  kScrew,        ///< rotation about a line coupled with translation along it (`pitch`)
};

/// One direction of the motions a body may still make without violating the
/// relations (to first order, other bodies possibly moving along). World frame.
struct FreeMotion {
  MotionKind kind = MotionKind::kTranslation;
  /// Unit axis of rotation, or unit direction of translation (world frame).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  /// For a rotation or screw: the point of the axis nearest the body origin (world frame).
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  /// For a screw: translation along `direction` per radian (length unit).
  double pitch = 0.0;
  /// E.g. "rotation about (0, 0, 1) through (1, 2, 0)".
  std::string description;
};

/// The solved pose and the freedom of one body.
struct BodySolution {
  /// The body's name, as given to `Problem::AddBody`.
  std::string name;
  /// Solved pose (the given pose for a fixed body).
  kinematics::Pose world_T_body = kinematics::Pose::Identity();
  /// Whether the body was fixed.
  bool fixed = false;
  /// Degrees of freedom the body keeps, 0..6 (0 for a fixed body; -1 when not diagnosed).
  int dof = 0;
  /// A basis of the free motions, `dof` entries (translations first).
  std::vector<FreeMotion> free_motions;
  /// Index of the independent component the body belongs to (-1 for fixed
  /// bodies and for bodies in no relation).
  int component = -1;
};

/// How well one relation holds at the returned poses.
struct RelationSolution {
  /// Norm of the scaled residual (dimensionless; lengths divided by the
  /// characteristic length, angles in radians).
  double residual = 0.0;
  /// The relation's error at the returned poses in length units: lengths as
  /// they are, angles times the lever they act over (the larger of the
  /// relation's own size and the distance between its entities), so that a
  /// tiny tilt over a long slide counts as the gap it opens. Infinite when
  /// the numbers overflow.
  double length_error = 0.0;
  /// length_error <= `SolverOptions::residual_tolerance` times the
  /// relation's size (the largest of its entity points, offset, value and
  /// width in the body frames, at least 1% of the problem's typical
  /// relation size; the characteristic length when all are zero).
  bool satisfied = false;
};

/// One of several distinct solutions of a component found from the starts.
struct Alternative {
  /// The component it belongs to.
  int component = -1;
  /// Its index among the component's alternatives (the value of `SolverOptions::alternative` selecting it).
  int index = 0;
  /// E.g. "component 0, alternative 1 of 2: part-b rotated 180.0 deg from alternative 0".
  std::string label;
  /// Bodies of the component and their poses in this alternative (parallel vectors).
  std::vector<int> bodies;
  /// world_T_body of each of `bodies` in this alternative.
  std::vector<kinematics::Pose> world_T_body;
};

/// Everything `Solve` found. Relation and body indices are those of the `Problem`.
struct Summary {
  /// Solved, inconsistent (see `conflicts` and `message`) or undecided (see
  /// `unsatisfied` and `message`).
  SolveStatus status = SolveStatus::kSolved;
  /// One entry per body of the problem, same order.
  std::vector<BodySolution> bodies;
  /// One entry per relation of the problem, same order.
  std::vector<RelationSolution> relations;
  /// Relations that are satisfied and whose removal leaves the rank of the
  /// constraint Jacobian unchanged (sorted).
  std::vector<int> redundant;
  /// When inconsistent: a smallest (irreducible) set of relation indices that
  /// cannot hold together (sorted), from the first inconsistent component.
  std::vector<int> conflicts;
  /// One irreducible conflicting set per inconsistent component.
  std::vector<std::vector<int>> conflict_sets;
  /// When not solved: every relation left unsatisfied at the returned poses (sorted).
  std::vector<int> unsatisfied;
  /// Distinct solutions of components that have more than one (empty otherwise).
  std::vector<Alternative> alternatives;
  /// Number of independent components (connected through moving bodies).
  int num_components = 0;
  /// False when some part of the diagnosis was skipped (a large component
  /// with `SolverOptions::sparse_redundancy` off, or whose reduced normal
  /// matrix was not positive definite in floating point: no redundancy
  /// test) or `diagnose` was off.
  bool diagnosis_complete = true;
  /// The length lengths were divided by (problem unit).
  double characteristic_length = 1.0;
  /// Readable reason, naming relation labels for an inconsistency.
  std::string message;

  /// True when `status` is `kSolved`.
  bool IsSolved() const { return status == SolveStatus::kSolved; }
};

}  // namespace tenon::solver

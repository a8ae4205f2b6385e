#pragma once
// The quasi-static model of a rigid peg entering a chamfered hole
// (D. E. Whitney, "Quasi-static assembly of compliantly supported rigid
// parts", J. Dyn. Sys., Meas., Control 104, 1982): the relations this slice
// uses, in closed form. See docs/commands.md for what is and is not modelled.

#include <string>

namespace tenon::commands {

/// Whitney's clearance ratio c = (D - d) / D of a peg of diameter `d` in a
/// hole of diameter `D` (0 when d >= D).
double ClearanceRatio(double hole_diameter, double peg_diameter);

/// Whether wedging can be ruled out: Whitney shows that two-point contact
/// can wedge only when the angular error at entry exceeds c / mu; below it
/// the peg cannot wedge whatever the compliance. `angle` in rad.
bool WedgingImpossible(double angle, double clearance_ratio, double friction);

/// Whether the lateral error is taken up by the chamfer: the peg's tip lands
/// on the chamfer or in the hole when |error| < chamfer width + (D - d) / 2.
bool CrossesChamfer(double lateral_error, double chamfer, double hole_diameter, double peg_diameter);

/// The insertion depth at which a peg tilted by `angle` (rad) first touches
/// the hole at two points, l2 = c D / angle (small angles); infinite for 0.
double TwoPointDepth(double angle, double clearance_ratio, double hole_diameter);

/// The tilt (rad) that a lateral contact force `force` (N) at the tip gives
/// a peg held with angular compliance `angular` (rad per N length) about a
/// compliance centre `center` (length) behind the tip: theta = angular x
/// force x center. Zero with the centre at the tip (Whitney's remote-centre
/// result: a lateral force there only translates the peg, so a lateral error
/// never grows into an angular one).
double TiltFromLateralForce(double force, double angular, double center);

// --- The quasi-static insertion model and the compliance optimiser ---------
//
// Planar, small angles, rigid peg and hole, after Whitney (1982): the peg is
// held by a support with lateral compliance `lateral` (length / N) and
// angular compliance `angular` (rad / (N length)) about a compliance centre
// `center` ahead of the fingertips along the insertion axis, and driven
// through an axial compliance `axial`. The robot's pose error before contact
// is (lateral error, angular error) at the fingertips. docs/commands.md
// derives every relation used here.

/// What one insertion is: the two diameters, friction, chamfer, depth, the
/// distance from the fingertips to the peg's tip, the error box and the
/// most force the grip transmits.
struct InsertionTask {
  double hole_diameter = 0;     ///< D
  double peg_diameter = 0;      ///< d
  double friction = 0.3;        ///< mu, peg on hole
  double chamfer = 0;           ///< width of the entry chamfer (45 degrees), hole's plus peg's
  double depth = 0;             ///< insertion depth
  double tip_distance = 0;      ///< fingertips to the peg's tip along the axis, >= 0
  double lateral_error = 0;     ///< worst case, length
  double angular_error = 0;     ///< worst case, rad
  double hold_force = 1e300;    ///< the most axial force the grip transmits, N
  /// The lateral contact force the compliance measure keeps the tip within,
  /// N: what the gentlest grip holds (2 x pad friction x the least force).
  double reference_force = 8;
};

/// The wrist's compliance: the optimiser's variables.
struct Compliance {
  double lateral = 0;  ///< length / N, across the axis, at the centre
  double axial = 0;    ///< length / N, along the axis
  double angular = 0;  ///< rad / (N length), about the centre
  double center = 0;   ///< compliance centre, length ahead of the fingertips
};

/// The ranges the optimiser keeps to (docs/workspace-format.md, the robot section's `compliance`).
struct ComplianceRanges {
  double lateral_min = 0.001, lateral_max = 1.0;
  double axial_min = 0.001, axial_max = 1.0;
  double angular_min = 1e-6, angular_max = 1e-3;
  double center_min = 0, center_max = 200;
};

/// The model's answer for one error (lateral `e`, angular `theta` at the
/// fingertips) and one compliance.
struct InsertionForces {
  bool crosses_chamfer = true;   ///< the tip lands within chamfer + radial clearance
  bool slides_on_chamfer = true; ///< mu < 1: the 45-degree chamfer does not stop it
  bool two_point = false;        ///< two-point contact before the full depth
  double two_point_depth = 0;    ///< l2 = c D / |tilt| (infinite when none)
  double tilt = 0;               ///< |tilt| of the peg entering the hole, rad
  bool wedging = false;          ///< two-point contact with l2 < mu D (tilt > c / mu)
  bool jamming = false;          ///< the two-point sliding equilibrium has no finite push
  double jam_margin = 0;         ///< min over the two-point phase of l / (2 mu) - L tilt(l), length (> 0: no jam)
  double peak_force = 0;         ///< the largest axial push over the phases, N
  std::string phase;             ///< where the peak is: "free", "chamfer", "one-point", "two-point"
};

/// The forces of one insertion for one error and compliance: chamfer
/// crossing, one-point contact (tip on the wall) and two-point contact.
InsertionForces Insertion(const InsertionTask& task, const Compliance& compliance, double lateral_error,
                          double angular_error);

/// The worst over the error box [-e, e] x [-theta, theta] (a 5 x 5 grid,
/// corners included): the largest peak force and tilt, any wedging or
/// jamming, the smallest jam margin.
InsertionForces WorstCase(const InsertionTask& task, const Compliance& compliance);

/// The optimiser's result.
struct ComplianceSolution {
  bool feasible = false;
  Compliance compliance;     ///< the chosen one (when feasible)
  InsertionForces worst;     ///< its worst case over the error box
  double measure = 0;        ///< 0..10, ComplianceMeasure
  double required_lateral = 0;  ///< the tip compliance the errors need, length / N
  int evaluations = 0;       ///< model evaluations (WorstCase calls) by NLopt
  std::string why;           ///< the reason, in words (also when infeasible)
};

/// NLopt (COBYLA, derivative-free, with inequality constraints) chooses the
/// lateral, axial and angular compliance (on a log scale) and the centre
/// within `ranges`, minimising the worst-case peak insertion force over the
/// error box subject to no wedging, no jamming, the chamfer crossed and the
/// peak force within the grip's hold. Infeasible when the chamfer cannot be
/// crossed (no compliance helps: the tip lands on the rim) or no compliance
/// in range meets the constraints. Deterministic.
ComplianceSolution OptimizeCompliance(const InsertionTask& task, const ComplianceRanges& ranges);

/// The compliance measure, 0 (firm) .. 10 (most compliant): how much of the
/// wrist's range the errors need, on a log scale. The tip must yield by
/// delta = max(0, e_tip - (D - d) / 2) without pushing harder than
/// `reference_force`; the needed tip compliance delta / reference_force is
/// placed on [lateral_min, lateral_max] logarithmically. Monotone: a tighter
/// clearance, a larger error or a smaller force budget never lowers it; 0
/// when the errors are within the clearance.
double ComplianceMeasure(double required_lateral, const ComplianceRanges& ranges);

/// A thread's start (docs/commands.md): the nut finds the start by turning
/// back up to a full turn while pushed by the axial compliance, so the axial
/// spring follows a pitch of travel; cross-threading is avoided when the tilt
/// across the diameter stays below half a pitch (D theta < p / 2) and the
/// lateral error is within the chamfer plus half a pitch.
struct ThreadTask {
  double diameter = 0, pitch = 0, chamfer = 0, friction = 0.3;
  double tip_distance = 0, lateral_error = 0, angular_error = 0;
  double start_force = 5;  ///< the axial push allowed while finding the start, N
};
struct ThreadSolution {
  bool feasible = false;
  Compliance compliance;
  double measure = 0;
  double axial_force = 0;  ///< the push while following a pitch, N
  int evaluations = 0;
  std::string why;
};
ThreadSolution OptimizeThreadCompliance(const ThreadTask& task, const ComplianceRanges& ranges);

}  // namespace tenon::commands

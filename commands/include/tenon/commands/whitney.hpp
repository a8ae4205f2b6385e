#pragma once
// The quasi-static model of a rigid peg entering a chamfered hole
// (D. E. Whitney, "Quasi-static assembly of compliantly supported rigid
// parts", J. Dyn. Sys., Meas., Control 104, 1982): the relations this slice
// uses, in closed form. See docs/commands.md for what is and is not modelled.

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

}  // namespace tenon::commands

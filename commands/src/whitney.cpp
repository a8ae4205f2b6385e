// Whitney (1982), the relations in closed form. Notation: D hole diameter,
// d peg diameter, c = (D - d) / D, mu friction, theta angular error.

#include "tenon/commands/whitney.hpp"

#include <cmath>
#include <limits>

namespace tenon::commands {

double ClearanceRatio(double hole_diameter, double peg_diameter) {
  if (hole_diameter <= 0 || peg_diameter >= hole_diameter) return 0;
  return (hole_diameter - peg_diameter) / hole_diameter;
}

bool WedgingImpossible(double angle, double clearance_ratio, double friction) {
  // Whitney, section on wedging: the two contact forces can point at each
  // other inside their friction cones only if theta0 > c / mu. Frictionless
  // contacts never wedge.
  if (friction <= 0) return true;
  return std::abs(angle) < clearance_ratio / friction;
}

bool CrossesChamfer(double lateral_error, double chamfer, double hole_diameter, double peg_diameter) {
  const double radial_clearance = std::max(0.0, (hole_diameter - peg_diameter) / 2);
  return std::abs(lateral_error) < chamfer + radial_clearance;
}

double TwoPointDepth(double angle, double clearance_ratio, double hole_diameter) {
  // Two-point contact: the peg, tilted by theta in a hole, touches both walls
  // once l theta ~ D - d = c D (small angles).
  if (std::abs(angle) <= 0) return std::numeric_limits<double>::infinity();
  return clearance_ratio * hole_diameter / std::abs(angle);
}

double TiltFromLateralForce(double force, double angular, double center) {
  return angular * force * center;
}

}  // namespace tenon::commands

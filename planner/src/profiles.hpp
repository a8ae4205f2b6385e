#pragma once
// Profile containment for the insertion operations (private to the
// planner): whether the insertion feature's profile across its normal can
// pass through the receiver's, in some turn about the axis. The paper's size
// rule compares one number (the largest extent); this compares the shapes:
// a circle in a rectangle needs its diameter within the shorter side, a
// rectangle in a circle its diagonal within the diameter, a rectangle in a
// rectangle each side within the other's in one of the two turns.
//
// Lengths are compared at the file's `nearly_equal` tolerance, the
// precision the workspace format gives its lengths everywhere else (thread
// diameters, double-insert distances): a profile that exceeds the
// receiver's by less than that is not proved unable to pass, and is
// admitted with a note in the trace.

#include <optional>
#include <string>

#include "tenon/workspace/workspace.hpp"

namespace tenon::planner {

/// A profile across a feature's normal: a circle (`a` its diameter), a
/// rectangle (`a` >= `b` its sides), or unknown (the rule does not speak).
struct Profile {
  enum class Shape { kUnknown, kCircle, kRectangle };
  Shape shape = Shape::kUnknown;
  double a = 0, b = 0;
  std::string Text() const;  ///< `a circle of diameter 3`, `a 8 x 2 rectangle`
};

/// What goes in: holes, faces, shafts and cylindrical surfaces (the circle
/// of their diameter: the surface's normal runs along its axis); a
/// depression's profile is not known (a half circle open on one side).
Profile InsertionProfile(const Feature& feature);
/// What receives: a cylindrical or rectangular hole; a depression's opening
/// is not known.
Profile ReceivingProfile(const Feature& feature);

struct Containment {
  bool passes = true;
  bool within_tolerance = false;  ///< passes only by the tolerance
  double needed = 0;     ///< the insertion's limiting extent (diameter, diagonal, side)
  double available = 0;  ///< the receiver's
  std::string what;      ///< which extents were compared: `diagonal` and `diameter`, ...
};

/// Nothing when either profile is unknown.
std::optional<Containment> CheckContainment(const Feature& inserted, const Feature& receiver,
                                            const Tolerances& tolerances);

/// The sentence of a containment that fails or passes only by the
/// tolerance, naming the features (`part-b.b1`, `part-a.a3`).
std::string ContainmentText(const Containment& c, const Feature& inserted, const std::string& inserted_name,
                            const Feature& receiver, const std::string& receiver_name, const Tolerances& tolerances);

}  // namespace tenon::planner

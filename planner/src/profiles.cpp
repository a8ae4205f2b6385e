// Profile containment for the insertion operations (issue 14 item 2); see
// profiles.hpp.

#include "profiles.hpp"

#include <algorithm>
#include <cmath>

#include "number_text.hpp"

namespace tenon::planner {

namespace {

Profile Rectangle(double x, double y) { return {Profile::Shape::kRectangle, std::max(x, y), std::min(x, y)}; }
Profile Circle(double d) { return {Profile::Shape::kCircle, d, d}; }

/// `needed` fits `available`: not larger, or larger by less than the
/// tolerance (then `close` is set).
bool Fits(double needed, double available, const Tolerances& tol, bool& close) {
  if (needed <= available * (1 + 1e-9)) return true;
  if (NearlyEqual(needed, available, tol)) return close = true;
  return false;
}

}  // namespace

std::string Profile::Text() const {
  switch (shape) {
    case Shape::kCircle: return "a circle of diameter " + Num(a);
    case Shape::kRectangle: return "a rectangle of " + Num(a) + " x " + Num(b);
    case Shape::kUnknown: break;
  }
  return "an unknown profile";
}

Profile InsertionProfile(const Feature& f) {
  switch (f.type) {
    case FeatureType::kRectangularFace:
    case FeatureType::kRectangularHole: return Rectangle(f.length, f.width);
    case FeatureType::kCylindricalHole:
    case FeatureType::kCircularFace:
    case FeatureType::kCylindricalShaft:
    case FeatureType::kCylindricalSurface: return Circle(f.diameter);
    case FeatureType::kThread:
    case FeatureType::kSemiCylindricalDepression: break;
  }
  return {};
}

Profile ReceivingProfile(const Feature& f) {
  switch (f.type) {
    case FeatureType::kCylindricalHole: return Circle(f.diameter);
    case FeatureType::kRectangularHole: return Rectangle(f.length, f.width);
    default: break;
  }
  return {};
}

std::optional<Containment> CheckContainment(const Feature& inserted, const Feature& receiver, const Tolerances& tol) {
  const Profile in = InsertionProfile(inserted), out = ReceivingProfile(receiver);
  using Shape = Profile::Shape;
  if (in.shape == Shape::kUnknown || out.shape == Shape::kUnknown) return std::nullopt;
  Containment c;
  bool close = false;
  if (in.shape == Shape::kCircle && out.shape == Shape::kCircle) {
    c = {true, false, in.a, out.a, "diameter"};
    c.passes = Fits(in.a, out.a, tol, close);
  } else if (in.shape == Shape::kCircle) {  // in a rectangle: the shorter side bounds it
    c = {true, false, in.a, out.b, "diameter against the shorter side"};
    c.passes = Fits(in.a, out.b, tol, close);
  } else if (out.shape == Shape::kCircle) {  // a rectangle in a circle: its diagonal
    c = {true, false, std::hypot(in.a, in.b), out.a, "diagonal against the diameter"};
    c.passes = Fits(c.needed, out.a, tol, close);
  } else {
    // Rectangle in rectangle, sides sorted: the long side along the long
    // side is the turn that can pass if any can.
    bool close_long = false, close_short = false;
    const bool long_fits = Fits(in.a, out.a, tol, close_long);
    const bool short_fits = Fits(in.b, out.b, tol, close_short);
    if (!long_fits) c = {false, false, in.a, out.a, "longer side"};
    else if (!short_fits) c = {false, false, in.b, out.b, "shorter side"};
    else c = {true, false, close_long ? in.a : in.b, close_long ? out.a : out.b, close_long ? "longer side" : "shorter side"};
    close = close_long || close_short;
  }
  c.within_tolerance = c.passes && close;
  return c;
}

std::string ContainmentText(const Containment& c, const Feature& inserted, const std::string& inserted_name,
                            const Feature& receiver, const std::string& receiver_name, const Tolerances& tol) {
  const std::string shapes = inserted_name + " (" + InsertionProfile(inserted).Text() + ") " +
                             (c.passes ? "passes " : "cannot pass ") + receiver_name + " (" +
                             ReceivingProfile(receiver).Text() + ")";
  if (!c.passes) return shapes + ": its " + c.what + ", " + Num(c.needed) + " > " + Num(c.available);
  return shapes + " only within the nearly_equal tolerance (" + Num(tol.nearly_equal) + "): its " + c.what + ", " +
         Num(c.needed) + " > " + Num(c.available);
}

}  // namespace tenon::planner

#pragma once
// The answer to "is this feature accessible?" (paper section 4.6) and the
// options of the query.

#include <limits>
#include <string>
#include <vector>

namespace tenon::geometry {

/// Outcome of an accessibility query.
enum class AccessStatus {
  kAccessible,  ///< the approach along the normal axis is free
  kBlocked,     ///< something is in the way
  kUndecided,   ///< the feature has too little geometry to decide
};

/// Result of `Subassembly::Accessibility`, and of every accessibility
/// question Tenon answers (assembly::GeometricModel::Check, `tenon access`).
struct AccessResult {
  AccessStatus status = AccessStatus::kUndecided;
  /// Names of the parts in the way (sorted, unique).
  std::vector<std::string> blocked_by;
  /// A readable reason naming the feature and, when blocked, the parts.
  std::string reason;

  bool accessible() const { return status == AccessStatus::kAccessible; }
};

/// Options of the accessibility query.
struct AccessOptions {
  /// Fraction of the feature's profile size (diameter, or the larger side of
  /// a rectangle) by which the swept profile is shrunk sideways and lifted
  /// off the mating surface, so that exact contact (a part resting flush
  /// beside the feature, the walls of the feature's own hole) is not a
  /// collision. Must be in [0, 0.5).
  double contact_tolerance = 1e-3;
  /// Radial thickness of the sleeve that approaches an external feature (a
  /// shaft, an external thread, a cylindrical surface), as a fraction of the
  /// feature's diameter. Must be finite and > 0.
  double sleeve_wall = 0.1;
  /// How far out along the normal axis, from the feature's mating surface
  /// (a hole's opening, a face, a shaft's free end), the approach is tested:
  /// the corridor that the mating part and the fingers holding it pass
  /// (docs/geometry.md). Parts beyond it are obstacles for the path to the
  /// pre-insertion pose, not blockers of the feature. Infinity (the default):
  /// out past the far side of the whole subassembly. Must be > 0.
  double approach_length = std::numeric_limits<double>::infinity();
};

}  // namespace tenon::geometry

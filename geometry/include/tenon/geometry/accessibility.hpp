#pragma once
// The answer to "is this feature accessible?" (paper section 4.6) and the
// options of the query.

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
};

}  // namespace tenon::geometry

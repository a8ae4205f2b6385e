#pragma once
// Whether two placed parts penetrate each other: the interference check of a
// step's final pose (docs/geometry.md).

#include <string>

#include "tenon/geometry/subassembly.hpp"

namespace tenon::geometry {

/// Options of the interference check.
struct InterferenceOptions {
  /// The overlap allowed, as a fraction of the smaller part's volume: what
  /// a mated pair may share through the model's inexactness (polygonal
  /// solids, a part's features drawn a little off its box) without being
  /// taken for a press fit. Must be in [0, 1).
  double tolerance = 0.01;
};

/// The volume two parts share, estimated on the smaller one's material
/// samples (`PartGeometry::material_samples`).
struct InterferenceResult {
  /// The overlap is more than the tolerance allows.
  bool interferes = false;
  /// Estimated shared volume, in the workspace's unit cubed.
  double overlap_volume = 0.0;
  /// The shared volume as a fraction of the smaller part's volume.
  double fraction = 0.0;
  /// Name of the smaller part (the one sampled), and of the other.
  std::string smaller, larger;
};

/// The overlap of the material of `a` and `b` at their poses. A part's
/// cavities (its holes, depressions, internal threads) are not material, so
/// a peg in its hole, however close the fit, shares nothing with it; nor do
/// parts in exact contact. Throws `tenon::InvalidArgument` for a null
/// geometry or a bad tolerance.
InterferenceResult Interference(const PlacedPart& a, const PlacedPart& b, const InterferenceOptions& options = {});

}  // namespace tenon::geometry

#pragma once
// Whether a box (a gripper's finger) meets a part's material: the part's
// solids less its cavities, as the interference check sees them
// (`PartGeometry::IsMaterial`), so a finger that enters a hole is clear of
// it and one that cuts into the wall beside it is not (docs/geometry.md,
// "A box against a part's material").

#include <Eigen/Core>

#include "tenon/geometry/part_geometry.hpp"
#include "tenon/kinematics/spatial.hpp"

namespace tenon::geometry {

/// The answer of `BoxMaterial`.
struct BoxMaterialResult {
  /// Some of the part's material lies strictly inside the box.
  bool hits = false;
  /// When `hits`: how far the material reaches in from the box's surface,
  /// the largest over the material samples inside the box (length, > 0).
  double depth = 0.0;
  /// When not `hits`: a lower bound on the box's distance from the part's
  /// solids (the gap between their bounding boxes), 0 when the box meets
  /// the solids only in their cavities, on a surface or between samples.
  double gap = 0.0;
  /// Material tests made (`IsMaterial` calls), for the benchmarks.
  int samples = 0;
};

/// The box [-half, half] placed at `part_T_box` (the box's frame in the
/// part's frame) against the part's material. A broad phase (the bounding
/// boxes), then the box sampled on a regular grid of cell centres (at least
/// 4 cells across its thinnest side and no coarser than the part's own
/// material samples, at most 32768 cells), the samples inside the part's
/// bounding box tested as `IsMaterial` does (only the cavities whose
/// bounding boxes meet the box's): `depth` is the deepest material
/// sample's. The samples are searched deepest first by branch and bound,
/// leaving out the blocks of cells proved to hold no material (beyond a
/// face plane of each convex solid, outside a solid's AABB tree, in a
/// cavity) or none deeper than the best found; a search that finds no
/// material in a few blocks ends with the exact test of the box against the
/// solids (the CGAL AABB trees of the accessibility query) when that misses.
/// The answer is the one testing every sample gives. A box resting flush on
/// a face is not a hit (the samples lie half a cell inside the box and a
/// surface is not material); material reaching into the box less than half
/// a cell deep may be missed. Deterministic. Throws
/// `tenon::InvalidArgument` for a half extent that is not finite and >= 0.
///
/// `deeper_than` (>= 0) is for a caller that needs only a depth beyond it:
/// the search then leaves out every block no deeper than that from the
/// start. The answer is the same when the deepest material sample is deeper
/// than `deeper_than` or the bounding boxes are apart (`gap` > 0); otherwise
/// `hits` is false and `gap` 0. The box's depth cannot exceed its least half
/// extent, so from there nothing is sampled.
BoxMaterialResult BoxMaterial(const PartGeometry& part, const kinematics::Pose& part_T_box,
                              const Eigen::Vector3d& half, double deeper_than = 0.0);

}  // namespace tenon::geometry

#pragma once
// The geometric description of one feature of a part (paper section 3.2.1,
// table 1): its type, where its centre and normal axis lie in the part frame,
// and its dimensions. Plain data; the workspace loader's glue fills it in.

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "tenon/workspace/workspace.hpp"

namespace tenon::geometry {

/// The feature types are the workspace model's (tenon/workspace.hpp); a
/// thread is one type and `FeatureGeometry::internal` tells which side.
using ::tenon::FeatureType;
using ::tenon::IsHollow;
using ::tenon::ToString;

/// Geometry of one feature, in the frame of the part that carries it: the
/// workspace model's `tenon::Feature` itself (one definition of a feature's
/// name, type, centre, normal and dimensions; no field-by-field copy), plus
/// the one thing the solid model knows beyond it, the in-plane direction of a
/// rectangle's length.
///
/// Where centre and normal lie (docs/workspace-format.md): holes and
/// depressions at the centre of the opening, normal out of it, the cavity runs `depth` against the normal; a shaft at the centre of
/// its free end, running `height` back; a face at its centre, outward normal;
/// a thread on its axis at the band's end nearer the opening or free end, the
/// band running `width` back (`internal` tells the nut side); a cylindrical
/// surface at the middle of its axis, spanning `height`. Lengths are in the
/// workspace's unit; a dimension the type does not have is 0. The solid model
/// normalises `normal` itself; a zero vector makes the feature undecidable.
struct FeatureGeometry : ::tenon::Feature {
  FeatureGeometry() = default;
  /// The workspace's feature as the solid model sees it.
  explicit FeatureGeometry(const ::tenon::Feature& feature) : ::tenon::Feature(feature) {}

  /// Direction of `length` for rectangular holes and faces, part frame,
  /// perpendicular to `normal`. Zero (the default) means "the part's x axis
  /// projected onto the feature plane, or its y axis when x is along the
  /// normal" - the paper puts a part's length along x.
  Eigen::Vector3d length_direction = Eigen::Vector3d::Zero();
};

/// Whether the feature is a cavity in its part: a hollow type or an internal
/// thread. The cavity runs `CavityDepth(feature)` against the normal.
bool HasCavity(const FeatureGeometry& feature);

/// How far a cavity feature runs into its part: `depth` for holes and
/// depressions, `width` (the band) for an internal thread, 0 otherwise.
double CavityDepth(const FeatureGeometry& feature);

}  // namespace tenon::geometry

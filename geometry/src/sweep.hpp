#pragma once
// Private: the volume swept by a mating part's profile along a feature's
// normal axis, cut into the pieces that each part must be tested against.
// Shared by the CGAL query (subassembly.cpp, collision_model.cpp) and the FCL
// cross-check, so the two differ only in their collision tests.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "tenon/kinematics/spatial.hpp"
#include "tenon/geometry/accessibility.hpp"
#include "tenon/geometry/feature_geometry.hpp"
#include "tenon/geometry/part_geometry.hpp"

namespace tenon::geometry::detail {

/// A closed interval of the sweep parameter t (distance along the axis from
/// the feature's centre, positive away from the part).
struct Interval {
  double begin = 0.0;
  double end = 0.0;
};

/// The sweep of a feature, world frame. The profile lies in the plane spanned
/// by `u` and `v` (u x v = axis) and is already shrunk by `tolerance`.
struct Sweep {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  bool rectangular = false;
  double radius = 0.0;       // round profile
  /// Round profile of a part that slides over an external feature (a shaft,
  /// an external thread, a cylindrical surface): the annulus between
  /// `inner_radius` and `radius`. 0 for a solid disc.
  double inner_radius = 0.0;
  double half_length = 0.0;  // rectangular profile, along u
  double half_width = 0.0;   // rectangular profile, along v
  double tolerance = 0.0;
  Interval extent;
  /// The rectangle as a polygon in (u, v) coordinates, counter-clockwise
  /// about `axis`; empty for a round profile.
  std::vector<Eigen::Vector2d> polygon;

  /// Radius of a circle about the axis that holds the whole profile.
  double BoundingRadius() const;
  Eigen::Vector3d PointAt(double t) const { return center + t * axis; }
};

/// The sweep of `feature` of a part at `world_T_part`, reaching out past
/// `scene_box`; or nothing with `reason` set when the feature has too little
/// geometry (section 4.6 then leaves the question open).
std::optional<Sweep> MakeSweep(const FeatureGeometry& feature, const kinematics::Pose& world_T_part,
                               const Eigen::AlignedBox3d& scene_box, const AccessOptions& options,
                               std::string& reason);

/// The pieces of `sweep` to test against a part: its extent minus the stretches
/// where the profile runs inside one of the part's cavities (coaxial, profile
/// within the cavity's cross-section), each widened by the tolerance.
std::vector<Interval> PiecesOutsideCavities(const Sweep& sweep, const PartGeometry& part,
                                            const kinematics::Pose& world_T_part);

/// A right prism: the sweep's profile (the exact disc, or the rectangle)
/// between t0 and t1 along `axis`. A point is
/// `origin + x u + y v + t axis` with (x, y) in the profile and t in [t0, t1].
struct ConvexPrism {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d u = Eigen::Vector3d::UnitX();
  Eigen::Vector3d v = Eigen::Vector3d::UnitY();
  double t0 = 0.0;
  double t1 = 0.0;
  bool round = true;
  double radius = 0.0;
  double inner_radius = 0.0;  ///< round: the hollow of an annular profile, 0 for a disc
  /// The rectangle, counter-clockwise in (x, y), when not `round`.
  std::vector<Eigen::Vector2d> polygon;

  /// Whether the solid triangle abc shares a point with the solid prism.
  /// The triangle is clipped to the slab t0 <= t <= t1 and projected onto the
  /// profile plane; for a right prism that projection meets the profile iff
  /// the triangle meets the prism. Touching counts as meeting.
  bool IntersectsTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) const;
  /// Whether `p` is inside or on the prism.
  bool Contains(const Eigen::Vector3d& p) const;
  /// A point inside the prism (for an annulus, midway across its ring).
  Eigen::Vector3d InteriorPoint() const {
    return origin + axis * ((t0 + t1) / 2.0) + u * ((inner_radius + (inner_radius > 0.0 ? radius : 0.0)) / 2.0);
  }
  Eigen::AlignedBox3d BoundingBox() const;
};

/// The piece `interval` of `sweep` as a prism, world frame.
ConvexPrism MakePrism(const Sweep& sweep, const Interval& interval);

/// `a_T_b * prism_in_b`.
ConvexPrism Transform(const kinematics::Pose& a_T_b, const ConvexPrism& prism_in_b);

}  // namespace tenon::geometry::detail

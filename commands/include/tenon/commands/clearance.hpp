#pragma once
// Whether the gripper's fingers are clear of the parts: oriented boxes
// against each part's material on the solid model (tenon_geometry's solids
// less their cavities, built as the geometric model builds them).

#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "tenon/commands/step.hpp"
#include "tenon/geometry/part_geometry.hpp"
#include "tenon/kinematics/spatial.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

/// Each object's solid, in its own frame.
class Solids {
 public:
  /// From each object's `mesh`, or from its size, shape and features (as
  /// assembly::GeometricModel does). A mesh that cannot be read falls back
  /// to the primitive (the planner's model reports it when geometry is on).
  explicit Solids(const Workspace& workspace);
  const geometry::PartGeometry& part(int object) const { return *parts_[static_cast<std::size_t>(object)]; }

  /// The separation of `box` from `object` placed at `world_T_object`: > 0
  /// when they are apart (a lower bound on their distance), 0 when the box
  /// meets the solid only in its cavities (a finger inside a hole), on a
  /// surface or not at all, < 0 when the part's material lies inside the box
  /// (minus how deep it reaches in). geometry::BoxMaterial: the exact test
  /// against the solids (CGAL AABB trees), then the material
  /// (PartGeometry::IsMaterial, which knows the cavities) sampled in the box.
  /// A separation of `enough` or more may be returned as `enough`, for a
  /// caller that counts none beyond it: when the box's bounding sphere is
  /// that far from the part's bounding box, nothing more is computed.
  ///
  /// `below`, for a caller that keeps only the least separation: a result
  /// of `below` or more says only that the separation is not below it (a
  /// box whose material could reach no deeper than -`below` is not
  /// searched). Below it, the result is the same.
  double Clearance(const Box& box, int object, const kinematics::Pose& world_T_object,
                   double enough = std::numeric_limits<double>::infinity(),
                   double below = std::numeric_limits<double>::infinity()) const;
  /// The same with `object_T_world`, world_T_object.inverse(Eigen::Isometry),
  /// computed once by a caller testing many boxes against the object.
  double Clearance(const Box& box, int object, const kinematics::Pose& world_T_object,
                   const kinematics::Pose& object_T_world, double enough, double below) const;

  /// A bound for every box (half extents finite and > 0) lying in the ball
  /// of `radius` about `centre` (world): `Clearance` of such a box is at
  /// least the smaller of `enough` and the bound. The gap, on the part's
  /// axes, between the ball and the part's bounding box, less a margin for
  /// roundoff, when that is > 0; else minus infinity (no bound).
  double ClearanceBound(const Eigen::Vector3d& centre, double radius, int object,
                        const kinematics::Pose& world_T_object) const;

 private:
  std::vector<std::shared_ptr<const geometry::PartGeometry>> parts_;
};

}  // namespace tenon::commands

#pragma once
// Whether the gripper's fingers are clear of the parts: oriented boxes
// against each part's solid model (tenon_geometry's closed triangle meshes,
// built as the geometric model builds them).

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
  /// when they are apart (the gap along a separating axis, a lower bound on
  /// their distance), <= 0 when they touch or overlap (minus the smallest
  /// overlap along the tested axes), or -(half the box's smallest extent)
  /// when the box lies wholly inside the solid. Separating axes of the box
  /// and each triangle (Akenine-Moeller, "Fast 3D triangle-box overlap
  /// testing", J. Graphics Tools 6(1), 2001); inside by ray parity. The
  /// cavities of primitive parts count as material (conservative).
  double Clearance(const Box& box, int object, const kinematics::Pose& world_T_object) const;

 private:
  std::vector<std::shared_ptr<const geometry::PartGeometry>> parts_;
};

}  // namespace tenon::commands

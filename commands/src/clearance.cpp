// A finger box against a part's material: the geometry room's test
// (geometry::BoxMaterial: the exact test against the solids, then the
// material, cavities excluded, sampled in the box).

#include "tenon/commands/clearance.hpp"

#include <algorithm>
#include <cmath>

#include "tenon/geometry/box_material.hpp"

namespace tenon::commands {

Solids::Solids(const Workspace& workspace) {
  for (const Object& o : workspace.objects) {
    // The solid model's part (FromObject); where that cannot be built, the
    // same without its mesh, then its bare box (extents at least 1e-9).
    Object primitive = o;
    primitive.mesh.clear();
    primitive.box = o.Extents().cwiseMax(1e-9);
    Object bare = primitive;
    bare.shape.clear();
    bare.features.clear();
    std::shared_ptr<const geometry::PartGeometry> part;
    const Object* sources[] = {&o, &primitive};
    for (const Object* source : sources) {
      try {
        part = std::make_shared<const geometry::PartGeometry>(geometry::PartGeometry::FromObject(*source));
        break;
      } catch (const std::exception&) {
        part = nullptr;  // the next, simpler source
      }
    }
    if (!part) part = std::make_shared<const geometry::PartGeometry>(geometry::PartGeometry::FromObject(bare));
    parts_.push_back(std::move(part));
  }
}

double Solids::Clearance(const Box& box, int object, const kinematics::Pose& world_T_object, double enough,
                         double below) const {
  return Clearance(box, object, world_T_object, world_T_object.inverse(Eigen::Isometry), enough, below);
}

double Solids::Clearance(const Box& box, int object, const kinematics::Pose& world_T_object,
                         const kinematics::Pose& object_T_world, double enough, double below) const {
  const geometry::PartGeometry& part = *parts_[static_cast<std::size_t>(object)];
  const Eigen::AlignedBox3d& pb = part.bounding_box();
  if (std::isfinite(enough) && !pb.isEmpty() && box.half.allFinite() && box.half.minCoeff() > 0.0) {
    // BoxMaterial's gap is the distance between the box's bounding box (in
    // the part's frame, within the bounding sphere's radius of its centre on
    // each axis) and the part's; with room for roundoff.
    const Eigen::Vector3d c =
        world_T_object.linear().transpose() * (box.world_T_box.translation() - world_T_object.translation());
    const double radius = box.half.norm();
    double apart = 0.0;
    for (int k = 0; k < 3; ++k) apart = std::max({apart, c[k] - radius - pb.max()[k], pb.min()[k] - c[k] - radius});
    const double roundoff = 1e-9 * std::max({1.0, c.cwiseAbs().maxCoeff() + radius, pb.min().cwiseAbs().maxCoeff(),
                                             pb.max().cwiseAbs().maxCoeff()});
    if (apart >= enough + roundoff) return enough;
  }
  const kinematics::Pose object_T_box = object_T_world * box.world_T_box;
  // Only material deeper than -below can make a result below `below`.
  const geometry::BoxMaterialResult r = geometry::BoxMaterial(part, object_T_box, box.half, below < 0.0 ? -below : 0.0);
  return r.hits ? -r.depth : r.gap;
}

double Solids::ClearanceBound(const Eigen::Vector3d& centre, double radius, int object,
                              const kinematics::Pose& world_T_object) const {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  const Eigen::AlignedBox3d& pb = parts_[static_cast<std::size_t>(object)]->bounding_box();
  if (pb.isEmpty() || !centre.allFinite() || !std::isfinite(radius) || radius < 0.0) return kNone;
  // A box in the ball has its bounding sphere there and its bounding box (in
  // the part's frame) within the ball's on each axis, so Clearance's early
  // test and BoxMaterial's gap are this far apart or more (their roundoff,
  // about 1e-16 of the lengths, well inside the margin).
  const Eigen::Vector3d c = world_T_object.linear().transpose() * (centre - world_T_object.translation());
  double apart = kNone;
  for (int k = 0; k < 3; ++k) apart = std::max({apart, c[k] - radius - pb.max()[k], pb.min()[k] - c[k] - radius});
  const double margin = 1e-7 * std::max({1.0, c.cwiseAbs().maxCoeff() + radius, pb.min().cwiseAbs().maxCoeff(),
                                         pb.max().cwiseAbs().maxCoeff()});
  return apart - margin > 0.0 ? apart - margin : kNone;
}

}  // namespace tenon::commands

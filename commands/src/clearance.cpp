// A finger box against a part's material: the geometry room's test
// (geometry::BoxMaterial: the exact test against the solids, then the
// material, cavities excluded, sampled in the box).

#include "tenon/commands/clearance.hpp"

#include <algorithm>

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

double Solids::Clearance(const Box& box, int object, const kinematics::Pose& world_T_object) const {
  const geometry::PartGeometry& part = *parts_[static_cast<std::size_t>(object)];
  const kinematics::Pose object_T_box = world_T_object.inverse(Eigen::Isometry) * box.world_T_box;
  const geometry::BoxMaterialResult r = geometry::BoxMaterial(part, object_T_box, box.half);
  return r.hits ? -r.depth : r.gap;
}

}  // namespace tenon::commands

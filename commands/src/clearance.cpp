// A finger box against a part's material: the geometry room's test
// (geometry::BoxMaterial: the exact test against the solids, then the
// material, cavities excluded, sampled in the box).

#include "tenon/commands/clearance.hpp"

#include <algorithm>

#include "tenon/geometry/box_material.hpp"

namespace tenon::commands {

Solids::Solids(const Workspace& workspace) {
  for (const Object& o : workspace.objects) {
    std::vector<geometry::FeatureGeometry> features;
    for (const Feature& f : o.features) features.emplace_back(f);
    std::shared_ptr<const geometry::PartGeometry> part;
    if (!o.mesh.empty()) {
      try {
        part = std::make_shared<const geometry::PartGeometry>(geometry::PartGeometry::FromMeshFile(o.mesh, features));
      } catch (const std::exception&) {
        part = nullptr;  // the primitive below
      }
    }
    if (!part) {
      Eigen::Vector3d size = o.size;
      for (int i = 0; i < 3; ++i) size[i] = std::max(size[i], 1e-9);
      try {
        part = std::make_shared<const geometry::PartGeometry>(
            geometry::PartGeometry::FromPrimitive(geometry::BaseShapeFromName(o.shape), size, features));
      } catch (const std::exception&) {
        part = std::make_shared<const geometry::PartGeometry>(
            geometry::PartGeometry::FromPrimitive(geometry::BaseShape::kBox, size, {}));
      }
    }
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

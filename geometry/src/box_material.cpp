// A box against a part's material: bounding boxes, the exact test against
// the solids (collision_model.cpp, CGAL AABB trees), then samples of the box
// tested with PartGeometry::IsMaterial, which knows the cavities.

#include "tenon/geometry/box_material.hpp"

#include <algorithm>
#include <cmath>

#include "collision_model.hpp"
#include "sweep.hpp"
#include "tenon/core/error.hpp"

namespace tenon::geometry {

BoxMaterialResult BoxMaterial(const PartGeometry& part, const kinematics::Pose& part_T_box, const Eigen::Vector3d& half) {
  if (!half.allFinite() || (half.array() < 0.0).any())
    throw tenon::InvalidArgument("box half extents must be finite and >= 0");
  BoxMaterialResult out;
  const Eigen::AlignedBox3d& pb = part.bounding_box();
  if (pb.isEmpty() || !(half.minCoeff() > 0.0)) return out;
  // Broad phase: the box's bounding box in the part's frame.
  Eigen::AlignedBox3d bb;
  for (int k = 0; k < 8; ++k)
    bb.extend(part_T_box * Eigen::Vector3d((k & 1 ? 1 : -1) * half.x(), (k & 2 ? 1 : -1) * half.y(), (k & 4 ? 1 : -1) * half.z()));
  double gap = 0.0;
  for (int k = 0; k < 3; ++k) gap = std::max({gap, bb.min()[k] - pb.max()[k], pb.min()[k] - bb.max()[k]});
  if (gap > 0.0) {
    out.gap = gap;
    return out;
  }
  // The exact test against the solids (all of them: a superset of the
  // material, so a miss is a miss).
  detail::ConvexPrism prism;
  prism.origin = part_T_box.translation();
  prism.u = part_T_box.linear().col(0);
  prism.v = part_T_box.linear().col(1);
  prism.axis = part_T_box.linear().col(2);
  prism.t0 = -half.z();
  prism.t1 = half.z();
  prism.round = false;
  prism.polygon = {{-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()}, {-half.x(), half.y()}};
  if (!part.collision_model().Intersects(prism)) return out;
  // Samples: cells of side about h over the box, anchored to its faces.
  const Eigen::Vector3d size = pb.sizes();
  double part_cell = std::cbrt(std::max(size.prod(), 1e-300) / MaterialSamples::kCells);
  if (!(part_cell > 0.0) || !std::isfinite(part_cell)) part_cell = size.maxCoeff();
  double h = std::min(2.0 * half.minCoeff() / 4.0, part_cell);
  Eigen::Vector3i n;
  for (;;) {
    for (int k = 0; k < 3; ++k) n[k] = std::clamp(static_cast<int>(std::ceil(2.0 * half[k] / h - 1e-9)), 1, 4096);
    if (static_cast<double>(n.x()) * n.y() * n.z() <= 32768.0) break;
    h *= 1.25;
  }
  const Eigen::Vector3d cell = (2.0 * half).cwiseQuotient(n.cast<double>());
  // Only the cells whose centres lie in the part's bounding box (box frame).
  const kinematics::Pose box_T_part = part_T_box.inverse(Eigen::Isometry);
  Eigen::AlignedBox3d pb_in_box;
  for (int k = 0; k < 8; ++k) pb_in_box.extend(box_T_part * pb.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  Eigen::Vector3i lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, static_cast<int>(std::floor((pb_in_box.min()[k] + half[k]) / cell[k] - 0.5)));
    hi[k] = std::min(n[k] - 1, static_cast<int>(std::ceil((pb_in_box.max()[k] + half[k]) / cell[k] - 0.5)));
  }
  for (int i = lo.x(); i <= hi.x(); ++i)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int k = lo.z(); k <= hi.z(); ++k) {
        const Eigen::Vector3d c = -half + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        const double depth = (half - c.cwiseAbs()).minCoeff();
        if (depth <= out.depth) continue;  // cannot deepen the answer
        ++out.samples;
        if (part.IsMaterial(part_T_box * c)) {
          out.hits = true;
          out.depth = depth;
        }
      }
  return out;
}

}  // namespace tenon::geometry

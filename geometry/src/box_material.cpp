// A box against a part's material: bounding boxes, the exact test against
// the solids (collision_model.cpp, CGAL AABB trees), then samples of the box
// tested with PartGeometry::IsMaterial, which knows the cavities.

#include "tenon/geometry/box_material.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <vector>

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
  // IsMaterial's test, with only the cavities that can hold a sample: every
  // sample lies in `bb`, and a cavity whose bounding box (its axis from the
  // opening to the bottom, grown by the radius of its cross-section and the
  // slack) misses `bb` contains none of them. The same answers as
  // IsMaterial, without testing every cavity of a plate of many holes.
  const double slack = 1e-9 * std::max(1.0, pb.diagonal().norm());
  std::vector<const Cavity*> cavities;
  for (const Cavity& c : part.cavities()) {
    const double radius = c.rectangular ? std::hypot(c.length / 2.0 + slack, c.width / 2.0 + slack) : c.diameter / 2.0 + slack;
    const Eigen::Vector3d n_ = c.normal * slack;
    Eigen::AlignedBox3d around(c.opening_center + n_);
    around.extend(c.opening_center - c.normal * c.depth - n_);
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(radius + slack);
    around = Eigen::AlignedBox3d(around.min() - grow, around.max() + grow);
    const Eigen::Vector3d margin = Eigen::Vector3d::Constant(slack);
    if (around.intersects(Eigen::AlignedBox3d(bb.min() - margin, bb.max() + margin))) cavities.push_back(&c);
  }
  const detail::CollisionModel& model = part.collision_model();
  const int solids_from = part.box_is_envelope() ? 1 : 0;
  auto is_material = [&](const Eigen::Vector3d& p) {
    if (!pb.contains(p)) return false;
    for (const Cavity* c : cavities)
      if (c->Contains(p, slack)) return false;
    return model.Contains(p, solids_from);
  };
  // Only the cells whose centres lie in the part's bounding box (box frame).
  const kinematics::Pose box_T_part = part_T_box.inverse(Eigen::Isometry);
  Eigen::AlignedBox3d pb_in_box;
  for (int k = 0; k < 8; ++k) pb_in_box.extend(box_T_part * pb.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
  Eigen::Vector3i lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::max(0, static_cast<int>(std::floor((pb_in_box.min()[k] + half[k]) / cell[k] - 0.5)));
    hi[k] = std::min(n[k] - 1, static_cast<int>(std::ceil((pb_in_box.max()[k] + half[k]) / cell[k] - 0.5)));
  }
  // The answer is the deepest material sample, a sample's depth the least
  // over the axes of its distance from the box's faces (`reach`, per axis
  // and index). The samples are tested deepest first, a level of depth at a
  // time (in grid order within a level): the cells at least as deep as a
  // level form a box of indices, and the first material sample is the
  // answer, the rest being no deeper. With no material every sample is
  // tested, as in grid order.
  std::array<std::vector<double>, 3> reach;
  std::vector<double> levels;
  for (int a = 0; a < 3; ++a) {
    auto& r = reach[static_cast<std::size_t>(a)];
    r.assign(static_cast<std::size_t>(n[a]), 0.0);
    for (int i = lo[a]; i <= hi[a]; ++i) {
      const double c = -half[a] + cell[a] * (i + 0.5);
      r[static_cast<std::size_t>(i)] = half[a] - std::abs(c);
      if (r[static_cast<std::size_t>(i)] > 0.0) levels.push_back(r[static_cast<std::size_t>(i)]);
    }
  }
  std::sort(levels.begin(), levels.end(), std::greater<double>());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  // The box of cells at least `level` deep, [a, b]: along each axis the
  // reach rises to the middle and falls after it, so the indices at least
  // that deep are an interval around the deepest, which grows as the level
  // falls.
  Eigen::Vector3i peak, a, b;
  for (int axis = 0; axis < 3; ++axis) {
    const auto& r = reach[static_cast<std::size_t>(axis)];
    peak[axis] = lo[axis];
    for (int i = lo[axis]; i <= hi[axis]; ++i)
      if (r[static_cast<std::size_t>(i)] > r[static_cast<std::size_t>(peak[axis])]) peak[axis] = i;
    a[axis] = peak[axis];
    b[axis] = peak[axis] - 1;  // empty
  }
  for (const double level : levels) {
    for (int axis = 0; axis < 3; ++axis) {
      if (lo[axis] > hi[axis]) continue;
      const auto& r = reach[static_cast<std::size_t>(axis)];
      if (b[axis] < a[axis] && r[static_cast<std::size_t>(peak[axis])] >= level) b[axis] = a[axis];
      if (b[axis] < a[axis]) continue;
      while (a[axis] > lo[axis] && r[static_cast<std::size_t>(a[axis] - 1)] >= level) --a[axis];
      while (b[axis] < hi[axis] && r[static_cast<std::size_t>(b[axis] + 1)] >= level) ++b[axis];
    }
    if ((a.array() > b.array()).any()) continue;
    for (int i = a.x(); i <= b.x(); ++i)
      for (int j = a.y(); j <= b.y(); ++j)
        for (int k = a.z(); k <= b.z(); ++k) {
          const double depth = std::min({reach[0][static_cast<std::size_t>(i)], reach[1][static_cast<std::size_t>(j)],
                                         reach[2][static_cast<std::size_t>(k)]});
          if (depth != level) continue;  // deeper: tested at an earlier level
          const Eigen::Vector3d c = -half + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
          ++out.samples;
          if (is_material(part_T_box * c)) {
            out.hits = true;
            out.depth = depth;
            return out;
          }
        }
  }
  return out;
}

}  // namespace tenon::geometry

// A box against a part's material: bounding boxes, then samples of the box
// tested with PartGeometry::IsMaterial (which knows the cavities), searched
// by branch and bound over blocks of cells with the solids' face planes
// (collision_model.cpp), and the exact test against the solids (CGAL AABB
// trees) when a search finds nothing soon.

#include "tenon/geometry/box_material.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "collision_model.hpp"
#include "sweep.hpp"
#include "tenon/core/error.hpp"

namespace tenon::geometry {
namespace {

/// A box of cell indices [a, b] of the search below.
struct Block {
  Eigen::Vector3i a, b;
  Eigen::Vector3i tested;  // a cell already found not material, or -1s
};

/// Buffers kept between the calls of a thread (no allocation per box).
struct Scratch {
  std::vector<const Cavity*> cavities;
  std::array<std::vector<double>, 3> reach;
  std::vector<Block> stack;
};

}  // namespace

BoxMaterialResult BoxMaterial(const PartGeometry& part, const kinematics::Pose& part_T_box, const Eigen::Vector3d& half,
                              double deeper_than) {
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
  // A sample's depth is at most the least half extent (below, `reach`).
  if (deeper_than >= half.minCoeff()) return out;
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
  thread_local Scratch scratch;
  std::vector<const Cavity*>& cavities = scratch.cavities;
  cavities.clear();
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
  // and index). Branch and bound over blocks of cells (boxes of indices
  // [a, b], the whole grid first). Along each axis the reach rises to the
  // middle and falls after it, so a block's deepest cell takes on each axis
  // the index of its range nearest the deepest one (`peak`), and its depth
  // bounds the block's. That cell is tested: when it is material, no cell of
  // the block is deeper. Otherwise the block is left out when it provably
  // holds no material (`Empty`), else cut in two across its longest side and
  // the deeper half searched first; a block no deeper than the best sample
  // found is left out. So the answer is the plain scan's, every cell tested
  // being one IsMaterial would test, at the same point.
  if ((lo.array() > hi.array()).any()) return out;
  std::array<std::vector<double>, 3>& reach = scratch.reach;
  Eigen::Vector3i peak;
  for (int a = 0; a < 3; ++a) {
    auto& r = reach[static_cast<std::size_t>(a)];
    r.assign(static_cast<std::size_t>(n[a]), 0.0);
    for (int i = lo[a]; i <= hi[a]; ++i) {
      const double c = -half[a] + cell[a] * (i + 0.5);
      r[static_cast<std::size_t>(i)] = half[a] - std::abs(c);
    }
    peak[a] = lo[a];
    for (int i = lo[a]; i <= hi[a]; ++i)
      if (r[static_cast<std::size_t>(i)] > r[static_cast<std::size_t>(peak[a])]) peak[a] = i;
  }
  auto centre = [&](const Eigen::Vector3i& i) {
    return Eigen::Vector3d(-half + cell.cwiseProduct(Eigen::Vector3d(i.x() + 0.5, i.y() + 0.5, i.z() + 0.5)));
  };
  // A block holds no material sample when its cells' centres (their hull, a
  // box) lie outside the part's bounding box, or outside every solid counted
  // as material, or within one cavity's cross-section with the parts of the
  // hull beyond the cavity's opening and bottom outside every such solid (a
  // finger in a hole, standing out of it). `margin` covers the roundoff
  // between the hull's corners and the points inside it.
  const double margin =
      1e-11 * std::max({1.0, pb.diagonal().norm(), pb.min().cwiseAbs().maxCoeff(), pb.max().cwiseAbs().maxCoeff()});
  const std::size_t first = static_cast<std::size_t>(solids_from);
  auto empty = [&](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    const Eigen::Vector3d ca = centre(a), cb = centre(b);
    const Eigen::Vector3d mid = (ca + cb) / 2.0, extent = (cb - ca) / 2.0;
    kinematics::Pose part_T_block = part_T_box;
    part_T_block.translation() = part_T_box * mid;
    const Eigen::Matrix3d axes = part_T_box.linear() * extent.asDiagonal();
    std::array<Eigen::Vector3d, 8> corners;
    Eigen::AlignedBox3d around;
    for (int k = 0; k < 8; ++k) {
      Eigen::Vector3d& c = corners[static_cast<std::size_t>(k)];
      c = part_T_block.translation();
      for (int axis = 0; axis < 3; ++axis) c += (k >> axis & 1 ? 1.0 : -1.0) * axes.col(axis);
      around.extend(c);
    }
    if (((around.min() - pb.max()).array() > margin).any() || ((pb.min() - around.max()).array() > margin).any()) return true;
    if (model.Excludes(corners.data(), corners.size(), part_T_block, extent, first, margin)) return true;
    const double s = slack - margin;  // Cavity::Contains's slack, less the margin
    for (const Cavity* c : cavities) {
      // Each corner within the cross-section (Cavity::Contains), and the
      // range of the corners' heights t above the opening.
      const Eigen::Vector3d v = c->normal.cross(c->length_direction);
      std::array<double, 8> t;
      bool across = true;
      for (std::size_t k = 0; k < 8 && across; ++k) {
        const Eigen::Vector3d rel = corners[k] - c->opening_center;
        t[k] = rel.dot(c->normal);
        const Eigen::Vector3d off = rel - t[k] * c->normal;
        across = c->rectangular ? std::abs(off.dot(c->length_direction)) <= c->length / 2.0 + s &&
                                      std::abs(off.dot(v)) <= c->width / 2.0 + s
                                : off.norm() <= c->diameter / 2.0 + s;
      }
      if (!across) continue;
      // The hull between the opening (t = 0) and the bottom is in the cavity;
      // beyond them each piece must be outside the solids: its corners and
      // the points where the hull's edges cross the plane.
      bool clear = true;
      for (const double plane : {0.0, -c->depth}) {
        const double side = plane == 0.0 ? 1.0 : -1.0;  // beyond: side * (t - plane) >= 0
        std::array<Eigen::Vector3d, 20> piece;
        std::size_t count = 0;
        for (std::size_t k = 0; k < 8; ++k) {
          const double here = side * (t[k] - plane);
          if (here >= 0.0) piece[count++] = corners[k];
          for (std::size_t bit = 1; bit < 8; bit <<= 1) {
            const std::size_t other = k ^ bit;
            if (other < k) continue;
            const double there = side * (t[other] - plane);
            if ((here < 0.0) != (there < 0.0)) {
              const double w = here / (here - there);
              piece[count++] = corners[k] + w * (corners[other] - corners[k]);
            }
          }
        }
        if (count > 0 && !model.Excludes(piece.data(), count, part_T_block, extent, first, margin)) {
          clear = false;
          break;
        }
      }
      if (clear) return true;
    }
    return false;
  };
  auto depth_of = [&](const Eigen::Vector3i& i) {
    return std::min({reach[0][static_cast<std::size_t>(i.x())], reach[1][static_cast<std::size_t>(i.y())],
                     reach[2][static_cast<std::size_t>(i.z())]});
  };
  auto deepest = [&](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
    return Eigen::Vector3i(peak.cwiseMax(a).cwiseMin(b));
  };
  std::vector<Block>& stack = scratch.stack;
  stack.clear();
  stack.push_back({lo, hi, Eigen::Vector3i::Constant(-1)});
  double best = std::max(0.0, deeper_than);  // depths are > 0; none at or above deeper_than is wanted
  bool intersected = false;
  int searched = 0;
  while (!stack.empty()) {
    const Block block = stack.back();
    stack.pop_back();
    const Eigen::Vector3i d = deepest(block.a, block.b);
    const double bound = depth_of(d);
    if (bound <= best) continue;
    if (d != block.tested) {
      ++out.samples;
      if (is_material(part_T_box * centre(d))) {
        out.hits = true;
        best = out.depth = bound;
        continue;
      }
    }
    if (block.a == block.b) continue;
    // The cells as deep as the block's deepest form a box of indices, the
    // core: when the block is more than its core, the shallower cells are cut
    // off across one axis (up to three pieces), else the block is halved
    // across its longest side.
    std::array<Block, 3> pieces;
    std::size_t count = 0;
    int axis = -1;
    bool halved = false;
    Eigen::Vector3i from, to;
    for (int k = 0; k < 3; ++k) {
      const auto& r = reach[static_cast<std::size_t>(k)];
      from[k] = to[k] = d[k];
      while (from[k] > block.a[k] && r[static_cast<std::size_t>(from[k] - 1)] >= bound) --from[k];
      while (to[k] < block.b[k] && r[static_cast<std::size_t>(to[k] + 1)] >= bound) ++to[k];
      if (axis < 0 && (from[k] > block.a[k] || to[k] < block.b[k])) axis = k;
    }
    // The emptiness test, on the whole grid and on a core (a block with
    // shallower cells usually has material among them).
    const bool whole = block.tested.x() < 0;
    if ((axis < 0 || whole) && empty(block.a, block.b)) continue;
    // After a few blocks without material, the exact test of the box
    // against the solids, once (all of them: a superset of the material, so
    // a miss is a miss: a material cell, being inside the box, would be a
    // point the box and a solid share).
    if (!out.hits && !intersected && ++searched >= 8) {
      intersected = true;
      detail::ConvexPrism prism;
      prism.origin = part_T_box.translation();
      prism.u = part_T_box.linear().col(0);
      prism.v = part_T_box.linear().col(1);
      prism.axis = part_T_box.linear().col(2);
      prism.t0 = -half.z();
      prism.t1 = half.z();
      prism.round = false;
      prism.polygon = {{-half.x(), -half.y()}, {half.x(), -half.y()}, {half.x(), half.y()}, {-half.x(), half.y()}};
      if (!model.Intersects(prism)) return out;
    }
    if (axis >= 0) {
      for (const auto& [p, q] : {std::pair{block.a[axis], from[axis] - 1}, std::pair{to[axis] + 1, block.b[axis]},
                                 std::pair{from[axis], to[axis]}}) {
        if (p > q) continue;
        Block piece = block;
        piece.a[axis] = p;
        piece.b[axis] = q;
        pieces[count++] = piece;
      }
    } else {
      halved = true;
      (block.b - block.a).maxCoeff(&axis);
      const int half_way = (block.a[axis] + block.b[axis]) / 2;
      pieces[0] = pieces[1] = block;
      pieces[0].b[axis] = half_way;
      pieces[1].a[axis] = half_way + 1;
      count = 2;
    }
    // The deepest piece on top of the stack (the core last; of halves, the
    // deeper).
    for (std::size_t k = 0; k < count; ++k) pieces[k].tested = d;
    if (halved && depth_of(deepest(pieces[0].a, pieces[0].b)) > depth_of(deepest(pieces[1].a, pieces[1].b)))
      std::swap(pieces[0], pieces[1]);
    for (std::size_t k = 0; k < count; ++k) stack.push_back(pieces[k]);
  }
  return out;
}

}  // namespace tenon::geometry

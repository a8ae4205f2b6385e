#pragma once
// Private: the exact intersection test of a part's solids against a convex
// prism, built on CGAL AABB trees. CGAL stays inside collision_model.cpp.

#include <memory>
#include <vector>

#include "sweep.hpp"
#include "tenon/geometry/triangle_mesh.hpp"

namespace tenon::geometry::detail {

/// AABB trees over the triangles of each closed solid of a part, part frame.
class CollisionModel {
 public:
  explicit CollisionModel(const std::vector<TriangleMesh>& solids);
  ~CollisionModel();
  CollisionModel(const CollisionModel&) = delete;
  CollisionModel& operator=(const CollisionModel&) = delete;

  /// Whether the solid prism (part frame) and the solid part share a point.
  bool Intersects(const ConvexPrism& prism_in_part) const;

  /// Whether `p` (part frame) lies strictly inside one of the solids (a
  /// point on a surface is not inside). A convex solid (a box, a cylinder,
  /// most primitives) is tested against its face planes; any other with a
  /// ray parity test on its AABB tree (CGAL::Side_of_triangle_mesh).
  /// Solids before `first_solid` (in the order given) are left out.
  bool Contains(const Eigen::Vector3d& p, std::size_t first_solid = 0) const;

  /// Whether no point of the convex hull of `points` (part frame) lies
  /// strictly inside one of the solids from `first_solid` on, as `Contains`
  /// sees it, with `margin` (a length) to spare for roundoff; the hull lies
  /// in the box [-half, half] placed at `part_T_box`. True only when proved
  /// for every such solid: its bounding box is farther than `margin` from
  /// the points' on some axis; or, for a convex solid, every point lies more
  /// than `margin` outside the inner side that one face plane leaves for
  /// `Contains`; or, for any other, the box grown by `margin` meets none of
  /// its triangles and does not lie inside it. False when not proved.
  bool Excludes(const Eigen::Vector3d* points, std::size_t count, const kinematics::Pose& part_T_box,
                const Eigen::Vector3d& half, std::size_t first_solid, double margin) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tenon::geometry::detail

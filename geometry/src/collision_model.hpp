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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tenon::geometry::detail

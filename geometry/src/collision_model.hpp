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

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tenon::geometry::detail

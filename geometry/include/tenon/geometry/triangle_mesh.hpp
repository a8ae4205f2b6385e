#pragma once
// A plain indexed triangle mesh: the exchange format between the mesh reader,
// the primitive builders and the collision models.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace tenon::geometry {

/// A triangle mesh with vertices in some frame (stated where it is used) and
/// triangles as indices into `vertices`, counter-clockwise seen from outside.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
};

}  // namespace tenon::geometry

#pragma once
// Private: reading and checking mesh files with CGAL (mesh_io.cpp).

#include <filesystem>

#include "tenon/geometry/part_geometry.hpp"
#include "tenon/geometry/triangle_mesh.hpp"

namespace tenon::geometry::detail {

/// Reads `file` as a closed, manifold, outward-oriented triangle mesh within
/// `limits`. Throws `MeshError` naming the file and the problem.
TriangleMesh ReadClosedMesh(const std::filesystem::path& file, const MeshLimits& limits);

}  // namespace tenon::geometry::detail

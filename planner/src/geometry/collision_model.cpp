// CGAL translation unit 1 of 2: AABB trees and the exact solid-vs-prism test.
//
// Two closed solids share a point iff their boundaries intersect or one lies
// wholly inside the other. So the test is (1) any triangle of the prism's
// boundary against the part's AABB tree (exact predicates: Epick), then, only
// when no boundary meets, (2) one vertex of each solid inside the convex
// prism, and (3) one corner of the prism inside the solid (ray parity,
// CGAL::Side_of_triangle_mesh on the same tree). Test (2) takes one vertex
// per connected component, since each component may lie inside on its own.

#include "collision_model.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace tenon::planner::geometry::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Mesh = CGAL::Surface_mesh<Point>;
using VertexPointMap = boost::property_map<Mesh, CGAL::vertex_point_t>::const_type;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh, VertexPointMap>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, Kernel, VertexPointMap, Tree>;

Point ToPoint(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

struct Solid {
  Mesh mesh;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<Side> side;
  std::vector<Eigen::Vector3d> component_vertices;  // one per connected component
};

// One vertex of each connected component of `mesh` (union-find over the
// triangles' vertices).
std::vector<Eigen::Vector3d> OneVertexPerComponent(const TriangleMesh& mesh) {
  std::vector<int> parent(mesh.vertices.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  };
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])] = true;
    parent[static_cast<std::size_t>(find(t[1]))] = find(t[0]);
    parent[static_cast<std::size_t>(find(t[2]))] = find(t[0]);
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < parent.size(); ++i) {
    if (used[i] && find(static_cast<int>(i)) == static_cast<int>(i)) out.push_back(mesh.vertices[i]);
  }
  return out;
}

}  // namespace

struct CollisionModel::Impl {
  std::vector<Solid> solids;
};

CollisionModel::CollisionModel(const std::vector<TriangleMesh>& solids) : impl_(std::make_unique<Impl>()) {
  impl_->solids.reserve(solids.size());
  for (const TriangleMesh& in : solids) {
    if (in.triangles.empty()) continue;
    Solid& solid = impl_->solids.emplace_back();
    std::vector<Mesh::Vertex_index> vertices;
    vertices.reserve(in.vertices.size());
    for (const Eigen::Vector3d& p : in.vertices) vertices.push_back(solid.mesh.add_vertex(ToPoint(p)));
    for (const auto& t : in.triangles) {
      // add_face refuses faces that would make the mesh non-manifold; the tree
      // needs only the triangles, so such faces are kept as separate ones.
      if (solid.mesh.add_face(vertices[t[0]], vertices[t[1]], vertices[t[2]]) == Mesh::null_face()) {
        auto a = solid.mesh.add_vertex(ToPoint(in.vertices[t[0]]));
        auto b = solid.mesh.add_vertex(ToPoint(in.vertices[t[1]]));
        auto c = solid.mesh.add_vertex(ToPoint(in.vertices[t[2]]));
        solid.mesh.add_face(a, b, c);
      }
    }
    solid.component_vertices = OneVertexPerComponent(in);
    const VertexPointMap vpm = get(CGAL::vertex_point, std::as_const(solid.mesh));
    solid.tree = std::make_unique<Tree>(faces(solid.mesh).first, faces(solid.mesh).second, solid.mesh, vpm);
    solid.tree->build();  // now, not lazily inside a const query
    solid.side = std::make_unique<Side>(*solid.tree);
  }
}

CollisionModel::~CollisionModel() = default;

bool CollisionModel::Intersects(const ConvexPrism& prism) const {
  const std::size_t n = prism.bottom.size();
  const Eigen::AlignedBox3d box = prism.BoundingBox();
  const CGAL::Bbox_3 bbox(box.min().x(), box.min().y(), box.min().z(), box.max().x(), box.max().y(),
                          box.max().z());

  std::vector<Triangle> boundary;
  boundary.reserve(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const Point b0 = ToPoint(prism.bottom[i]), b1 = ToPoint(prism.bottom[j]);
    const Point t0 = ToPoint(prism.top[i]), t1 = ToPoint(prism.top[j]);
    boundary.emplace_back(b0, b1, t1);
    boundary.emplace_back(b0, t1, t0);
  }
  for (std::size_t i = 1; i + 1 < n; ++i) {
    boundary.emplace_back(ToPoint(prism.bottom[0]), ToPoint(prism.bottom[i + 1]), ToPoint(prism.bottom[i]));
    boundary.emplace_back(ToPoint(prism.top[0]), ToPoint(prism.top[i]), ToPoint(prism.top[i + 1]));
  }

  for (const Solid& solid : impl_->solids) {
    if (!CGAL::do_overlap(solid.tree->bbox(), bbox)) continue;
    for (const Triangle& t : boundary) {
      if (solid.tree->do_intersect(t)) return true;
    }
    for (const Eigen::Vector3d& p : solid.component_vertices) {
      if (prism.Contains(p)) return true;
    }
    if ((*solid.side)(ToPoint(prism.bottom[0])) == CGAL::ON_BOUNDED_SIDE) return true;
  }
  return false;
}

}  // namespace tenon::planner::geometry::detail

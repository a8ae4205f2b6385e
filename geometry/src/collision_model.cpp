// CGAL translation unit 1 of 2: AABB trees over a part's triangles.
//
// Two closed solids share a point iff a triangle of one meets the other solid
// or one lies wholly inside the other. So the test is (1) every triangle of
// the part whose box meets the prism's box (found with the AABB tree) against
// the solid prism (ConvexPrism::IntersectsTriangle: clip to the slab, project,
// compare with the exact disc or rectangle), then (2) a point of the prism
// inside the solid (ray parity, CGAL::Side_of_triangle_mesh on the same tree).
// (1) also finds a solid lying wholly inside the prism. The disc is exact, not
// a polygon, so the test agrees with FCL's cylinder.

#include "collision_model.hpp"

#include <array>
#include <iterator>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

namespace tenon::geometry::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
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
  std::vector<std::array<Eigen::Vector3d, 3>> triangles;  // by face index
};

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
    for (const auto& t : in.triangles) {
      solid.triangles.push_back({in.vertices[static_cast<std::size_t>(t[0])], in.vertices[static_cast<std::size_t>(t[1])],
                                 in.vertices[static_cast<std::size_t>(t[2])]});
    }
    const VertexPointMap vpm = get(CGAL::vertex_point, std::as_const(solid.mesh));
    solid.tree = std::make_unique<Tree>(faces(solid.mesh).first, faces(solid.mesh).second, solid.mesh, vpm);
    solid.tree->build();  // now, not lazily inside a const query
    solid.side = std::make_unique<Side>(*solid.tree);
  }
}

CollisionModel::~CollisionModel() = default;

bool CollisionModel::Intersects(const ConvexPrism& prism) const {
  const Eigen::AlignedBox3d box = prism.BoundingBox();
  const CGAL::Bbox_3 bbox(box.min().x(), box.min().y(), box.min().z(), box.max().x(), box.max().y(),
                          box.max().z());
  std::vector<Primitive::Id> near;
  for (const Solid& solid : impl_->solids) {
    if (!CGAL::do_overlap(solid.tree->bbox(), bbox)) continue;
    near.clear();
    solid.tree->all_intersected_primitives(bbox, std::back_inserter(near));
    for (const Primitive::Id face : near) {
      const auto& t = solid.triangles[static_cast<std::size_t>(face.idx())];
      if (prism.IntersectsTriangle(t[0], t[1], t[2])) return true;
    }
    if ((*solid.side)(ToPoint(prism.InteriorPoint())) == CGAL::ON_BOUNDED_SIDE) return true;
  }
  return false;
}

}  // namespace tenon::geometry::detail

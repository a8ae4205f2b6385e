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

#include <algorithm>
#include <cmath>
#include <array>
#include <utility>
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
  Eigen::AlignedBox3d box;
  /// For a convex solid, its face planes (unit outward normal n, offset d:
  /// inside is n.p < d); empty otherwise.
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  /// `planes` less the repeats of a face's plane (each triangle of a face
  /// gives it again, to within roundoff), for `Excludes`.
  std::vector<std::pair<Eigen::Vector3d, double>> faces;
  double slack = 0.0;  // of the plane test, in length
  std::size_t index = 0;  // in the solids given
};

// Face planes of a closed, outward-oriented mesh when it is convex (every
// vertex on the inner side of every face's plane); otherwise empty. Only
// for small meshes, where the quadratic check is cheap.
std::vector<std::pair<Eigen::Vector3d, double>> ConvexPlanes(const TriangleMesh& mesh, double slack) {
  constexpr std::size_t kMaxFaces = 2048;
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  if (mesh.triangles.size() > kMaxFaces) return {};
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
    if (n.norm() == 0.0) continue;
    const Eigen::Vector3d unit = n.normalized();
    planes.emplace_back(unit, unit.dot(a));
  }
  for (const auto& [n, d] : planes)
    for (const Eigen::Vector3d& v : mesh.vertices)
      if (n.dot(v) - d > slack) return {};
  return planes;
}

// Whether the solid prism and the solid share a point: a triangle whose box
// meets `bbox` (the prism's) meets the prism, or the prism lies inside.
bool Meets(const Solid& solid, const ConvexPrism& prism, const CGAL::Bbox_3& bbox, std::vector<Primitive::Id>& near) {
  near.clear();
  solid.tree->all_intersected_primitives(bbox, std::back_inserter(near));
  for (const Primitive::Id face : near) {
    const auto& t = solid.triangles[static_cast<std::size_t>(face.idx())];
    if (prism.IntersectsTriangle(t[0], t[1], t[2])) return true;
  }
  return (*solid.side)(ToPoint(prism.InteriorPoint())) == CGAL::ON_BOUNDED_SIDE;
}

}  // namespace

struct CollisionModel::Impl {
  std::vector<Solid> solids;
};

CollisionModel::CollisionModel(const std::vector<TriangleMesh>& solids) : impl_(std::make_unique<Impl>()) {
  impl_->solids.reserve(solids.size());
  for (std::size_t index = 0; index < solids.size(); ++index) {
    const TriangleMesh& in = solids[index];
    if (in.triangles.empty()) continue;
    Solid& solid = impl_->solids.emplace_back();
    solid.index = index;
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
    for (const Eigen::Vector3d& p : in.vertices) solid.box.extend(p);
    solid.slack = 1e-9 * std::max(1.0, solid.box.diagonal().norm());
    solid.planes = ConvexPlanes(in, solid.slack);
    for (const auto& [n, d] : solid.planes) {
      bool repeat = false;
      for (const auto& [m, e] : solid.faces) repeat = repeat || (n.dot(m) > 1.0 - 1e-12 && std::abs(d - e) <= solid.slack);
      if (!repeat) solid.faces.emplace_back(n, d);
    }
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
    if (Meets(solid, prism, bbox, near)) return true;
  }
  return false;
}

bool CollisionModel::Contains(const Eigen::Vector3d& p, std::size_t first_solid) const {
  for (const Solid& solid : impl_->solids) {
    if (solid.index < first_solid || !solid.box.contains(p)) continue;
    if (!solid.planes.empty()) {
      bool inside = true;
      for (const auto& [n, d] : solid.planes) {
        if (n.dot(p) - d > -solid.slack) {
          inside = false;
          break;
        }
      }
      if (inside) return true;
    } else if ((*solid.side)(ToPoint(p)) == CGAL::ON_BOUNDED_SIDE) {
      return true;
    }
  }
  return false;
}

bool CollisionModel::Excludes(const Eigen::Vector3d* points, std::size_t count, const kinematics::Pose& part_T_box,
                              const Eigen::Vector3d& half, std::size_t first_solid, double margin) const {
  if (count == 0) return true;
  Eigen::AlignedBox3d box;
  for (std::size_t k = 0; k < count; ++k) box.extend(points[k]);
  std::vector<Primitive::Id> near;
  for (const Solid& solid : impl_->solids) {
    if (solid.index < first_solid) continue;
    // Contains asks solid.box.contains(p) first.
    if (((box.min() - solid.box.max()).array() > margin).any() || ((solid.box.min() - box.max()).array() > margin).any())
      continue;
    if (!solid.planes.empty()) {
      // Contains: inside is n.p - d <= -slack on every plane; a plane with
      // every corner beyond that, with the margin, has every point of their
      // hull beyond it (n.p - d is linear in p).
      bool apart = false;
      for (const auto& [n, d] : solid.faces) {
        bool all = true;
        for (std::size_t k = 0; k < count; ++k) {
          if (!(n.dot(points[k]) - d > -solid.slack + margin)) {
            all = false;
            break;
          }
        }
        if (all) {
          apart = true;
          break;
        }
      }
      if (!apart) return false;
      continue;
    }
    // Any other solid: the exact test of Intersects on this solid alone.
    ConvexPrism hull;
    hull.origin = part_T_box.translation();
    hull.u = part_T_box.linear().col(0);
    hull.v = part_T_box.linear().col(1);
    hull.axis = part_T_box.linear().col(2);
    hull.t0 = -half.z() - margin;
    hull.t1 = half.z() + margin;
    hull.round = false;
    const double x = half.x() + margin, y = half.y() + margin;
    hull.polygon = {{-x, -y}, {x, -y}, {x, y}, {-x, y}};
    const Eigen::AlignedBox3d hb = hull.BoundingBox();
    const CGAL::Bbox_3 bbox(hb.min().x(), hb.min().y(), hb.min().z(), hb.max().x(), hb.max().y(), hb.max().z());
    if (Meets(solid, hull, bbox, near)) return false;
  }
  return true;
}

}  // namespace tenon::geometry::detail

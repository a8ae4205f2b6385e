// The FCL side of the CGAL/FCL cross-check. FCL tests the surface of a
// BVHModel against a solid primitive, so it finds a part crossing or lying
// inside the swept cylinder/box; the one case it cannot see, the sweep lying
// wholly inside a part, is found by a ray-parity test on the part's triangles.

#include "tenon/geometry/fcl_cross_check.hpp"

#include <cmath>
#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include "../src/subassembly_impl.hpp"

namespace tenon::geometry {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::shared_ptr<Bvh> MakeBvh(const TriangleMesh& mesh) {
  auto model = std::make_shared<Bvh>();
  std::vector<fcl::Vector3d> points(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  }
  model->beginModel();
  model->addSubModel(points, triangles);
  model->endModel();
  return model;
}

// Möller-Trumbore ray/triangle crossings along a fixed generic direction;
// an odd count means the point is inside the closed mesh.
bool InsideByParity(const TriangleMesh& mesh, const Eigen::Vector3d& p) {
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5771, 0.5789, 0.5763).normalized();
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d e1 = mesh.vertices[static_cast<std::size_t>(t[1])] - a;
    const Eigen::Vector3d e2 = mesh.vertices[static_cast<std::size_t>(t[2])] - a;
    const Eigen::Vector3d h = dir.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-15) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(h) / det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = dir.dot(q) / det;
    if (v < 0.0 || u + v > 1.0) continue;
    if (e2.dot(q) / det > 0.0) ++crossings;
  }
  return crossings % 2 == 1;
}

}  // namespace

AccessResult AccessibilityFcl(const Subassembly& subassembly, std::string_view part, std::string_view feature,
                              const AccessOptions& options) {
  const Subassembly::Impl& impl = subassembly.impl();
  const Subassembly::Impl::Query q = impl.Prepare(part, feature, options);
  std::vector<std::string> blockers;
  if (q.sweep) {
    const detail::Sweep& sweep = *q.sweep;
    Eigen::Matrix3d frame;
    frame << sweep.u, sweep.v, sweep.axis;
    for (const PlacedPart& placed : impl.parts) {
      bool hit = false;
      const auto pieces = detail::PiecesOutsideCavities(sweep, *placed.geometry, placed.world_T_part);
      for (const TriangleMesh& solid : placed.geometry->solids()) {
        if (hit || solid.triangles.empty()) break;
        fcl::CollisionObjectd body(MakeBvh(solid), placed.world_T_part);
        for (const detail::Interval& piece : pieces) {
          const double length = piece.end - piece.begin;
          // The swept shape: a box, a cylinder, or for a sleeve a ring of
          // boxes (FCL has no annulus), each tangent to the ring's middle circle.
          std::vector<std::pair<std::shared_ptr<fcl::CollisionGeometryd>, fcl::Transform3d>> shapes;
          fcl::Transform3d world_T_shape = fcl::Transform3d::Identity();
          world_T_shape.linear() = frame;
          world_T_shape.translation() = sweep.PointAt((piece.begin + piece.end) / 2.0);
          Eigen::Vector3d probe = world_T_shape.translation();
          if (sweep.rectangular) {
            shapes.emplace_back(std::make_shared<fcl::Boxd>(2.0 * sweep.half_length, 2.0 * sweep.half_width, length),
                                world_T_shape);
          } else if (sweep.inner_radius > 0.0) {
            constexpr int kSegments = 64;
            const double mid = (sweep.inner_radius + sweep.radius) / 2.0;
            const double thickness = sweep.radius - sweep.inner_radius;
            const double chord = 2.0 * mid * std::tan(M_PI / kSegments);
            for (int k = 0; k < kSegments; ++k) {
              const double angle = 2.0 * M_PI * k / kSegments;
              fcl::Transform3d segment = world_T_shape;
              segment.linear() = frame * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
              segment.translation() += segment.linear() * Eigen::Vector3d(mid, 0, 0);
              shapes.emplace_back(std::make_shared<fcl::Boxd>(thickness, chord, length), segment);
            }
            probe += sweep.u * mid;
          } else {
            shapes.emplace_back(std::make_shared<fcl::Cylinderd>(sweep.radius, length), world_T_shape);
          }
          bool collides = false;
          for (const auto& [shape, pose] : shapes) {
            fcl::CollisionObjectd swept(shape, pose);
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            fcl::collide(&body, &swept, request, result);
            if ((collides = result.isCollision())) break;
          }
          const Eigen::Vector3d mid_in_part = placed.world_T_part.inverse(Eigen::Isometry) * probe;
          if (collides || InsideByParity(solid, mid_in_part)) {
            hit = true;
            break;
          }
        }
      }
      if (hit) blockers.push_back(placed.name);
    }
  }
  return impl.Conclude(q, std::move(blockers));
}

}  // namespace tenon::geometry

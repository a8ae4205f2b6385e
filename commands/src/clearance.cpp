// Oriented box against a part's triangle meshes: separating axes per
// triangle (Akenine-Moeller 2001), and ray parity for a box inside a solid.

#include "tenon/commands/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "tenon/geometry/mesh_error.hpp"

namespace tenon::commands {

namespace {

/// Separation of a triangle (box frame) from the box [-h, h] along the 13 axes.
double Separation(const std::array<Eigen::Vector3d, 3>& v, const Eigen::Vector3d& h) {
  double best = -std::numeric_limits<double>::infinity();
  auto test = [&](Eigen::Vector3d axis) {
    const double n = axis.norm();
    if (n < 1e-12) return;
    axis /= n;
    const double p0 = v[0].dot(axis), p1 = v[1].dot(axis), p2 = v[2].dot(axis);
    const double tmin = std::min({p0, p1, p2}), tmax = std::max({p0, p1, p2});
    const double r = h.x() * std::abs(axis.x()) + h.y() * std::abs(axis.y()) + h.z() * std::abs(axis.z());
    best = std::max(best, std::max(tmin - r, -r - tmax));
  };
  const std::array<Eigen::Vector3d, 3> e = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (int i = 0; i < 3; ++i) test(Eigen::Vector3d::Unit(i));
  test(e[0].cross(e[1]));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) test(Eigen::Vector3d::Unit(i).cross(e[static_cast<std::size_t>(j)]));
  return best;
}

/// Whether `p` lies inside the closed mesh (ray parity along a fixed, skew direction).
bool Inside(const geometry::TriangleMesh& m, const Eigen::Vector3d& p) {
  const Eigen::Vector3d dir = Eigen::Vector3d(0.5773, 0.5774, 0.5775).normalized();
  int crossings = 0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& a = m.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d e1 = m.vertices[static_cast<std::size_t>(t[1])] - a, e2 = m.vertices[static_cast<std::size_t>(t[2])] - a;
    const Eigen::Vector3d q = dir.cross(e2);
    const double det = e1.dot(q);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = p - a;
    const double u = s.dot(q) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d r = s.cross(e1);
    const double w = dir.dot(r) / det;
    if (w < 0 || u + w > 1) continue;
    if (e2.dot(r) / det > 0) ++crossings;  // Moeller-Trumbore, ahead of p
  }
  return crossings % 2 == 1;
}

}  // namespace

Solids::Solids(const Workspace& workspace) {
  for (const Object& o : workspace.objects) {
    // The solid model's part (FromObject); where that cannot be built, the
    // same without its mesh, then its bare box (extents at least 1e-9).
    Object primitive = o;
    primitive.mesh.clear();
    primitive.box = o.Extents().cwiseMax(1e-9);
    Object bare = primitive;
    bare.shape.clear();
    bare.features.clear();
    std::shared_ptr<const geometry::PartGeometry> part;
    const Object* sources[] = {&o, &primitive};
    for (const Object* source : sources) {
      try {
        part = std::make_shared<const geometry::PartGeometry>(geometry::PartGeometry::FromObject(*source));
        break;
      } catch (const std::exception&) {
        part = nullptr;  // the next, simpler source
      }
    }
    if (!part) part = std::make_shared<const geometry::PartGeometry>(geometry::PartGeometry::FromObject(bare));
    parts_.push_back(std::move(part));
  }
}

double Solids::Clearance(const Box& box, int object, const kinematics::Pose& world_T_object) const {
  const geometry::PartGeometry& part = *parts_[static_cast<std::size_t>(object)];
  const kinematics::Pose box_T_object = box.world_T_box.inverse() * world_T_object;
  double clearance = std::numeric_limits<double>::infinity();
  // Broad phase: the box's bounding sphere against the part's box.
  const Eigen::AlignedBox3d& bb = part.bounding_box();
  const Eigen::Vector3d centre_in_part = box_T_object.inverse() * Eigen::Vector3d::Zero();
  const double gap = bb.exteriorDistance(centre_in_part) - box.half.norm();
  if (gap > 0) return gap;
  for (const geometry::TriangleMesh& m : part.solids()) {
    for (const auto& t : m.triangles) {
      const std::array<Eigen::Vector3d, 3> v = {box_T_object * m.vertices[static_cast<std::size_t>(t[0])],
                                                box_T_object * m.vertices[static_cast<std::size_t>(t[1])],
                                                box_T_object * m.vertices[static_cast<std::size_t>(t[2])]};
      clearance = std::min(clearance, Separation(v, box.half));
    }
  }
  if (clearance > 0)
    for (const geometry::TriangleMesh& m : part.solids())
      if (Inside(m, centre_in_part)) return -box.half.minCoeff();
  return clearance;
}

}  // namespace tenon::commands

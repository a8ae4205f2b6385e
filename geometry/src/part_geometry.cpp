#include "tenon/core/error.hpp"
#include "tenon/geometry/part_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <numbers>
#include <stdexcept>

#include "collision_model.hpp"
#include "mesh_io.hpp"

namespace tenon::geometry {

namespace detail {
struct SampleCache {
  std::once_flag once;
  MaterialSamples samples;
};
}  // namespace detail

namespace {

TriangleMesh MakeBox(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  const Eigen::Vector3d h = size / 2.0;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  }
  // Two counter-clockwise (seen from outside) triangles per face.
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6},   // -z, +z
                    {0, 1, 5}, {0, 5, 4}, {2, 6, 7}, {2, 7, 3},   // -y, +y
                    {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};  // -x, +x
  return mesh;
}

// A closed cylinder from `base` to `tip`, a polygon of `segments` sides
// inscribed in the circle of `radius`, outward oriented.
TriangleMesh MakeCylinder(const Eigen::Vector3d& base, const Eigen::Vector3d& tip, double radius, int segments) {
  TriangleMesh mesh;
  const Eigen::Vector3d axis = (tip - base).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal();
  const Eigen::Vector3d v = axis.cross(u);
  const int n = std::max(segments, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const Eigen::Vector3d r = radius * (std::cos(a) * u + std::sin(a) * v);
    mesh.vertices.push_back(base + r);
    mesh.vertices.push_back(tip + r);
  }
  mesh.vertices.push_back(base);
  mesh.vertices.push_back(tip);
  const int b = 2 * n, t = 2 * n + 1;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.push_back({2 * i, 2 * j, 2 * j + 1});
    mesh.triangles.push_back({2 * i, 2 * j + 1, 2 * i + 1});
    mesh.triangles.push_back({b, 2 * j, 2 * i});
    mesh.triangles.push_back({t, 2 * i + 1, 2 * j + 1});
  }
  return mesh;
}

void CheckDimension(const FeatureGeometry& f, const char* key, double value) {
  if (!std::isfinite(value) || value < 0.0) {
    throw tenon::InvalidArgument("feature '" + f.name + "': " + key + " must be a finite number >= 0, got " +
                                std::to_string(value));
  }
}

Eigen::Vector3d ProfileLengthDirection(const FeatureGeometry& f, const Eigen::Vector3d& normal) {
  for (const Eigen::Vector3d& c : {f.length_direction, Eigen::Vector3d(Eigen::Vector3d::UnitX()),
                                   Eigen::Vector3d(Eigen::Vector3d::UnitY())}) {
    if (!c.allFinite()) continue;
    const Eigen::Vector3d p = c - normal * normal.dot(c);
    if (p.norm() > 1e-6 * std::max(1.0, c.norm())) return p.normalized();
  }
  return normal.unitOrthogonal();
}

}  // namespace

BaseShape BaseShapeFromName(std::string_view shape) {
  return IsRoundShape(shape) ? BaseShape::kCylinder : BaseShape::kBox;
}

InscribedCylinder CylinderInBox(const Eigen::Vector3d& extents) {
  // The axes largest extent first; of equal ones, the earlier axis first.
  std::array<int, 3> by_size = {0, 1, 2};
  std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return extents[a] > extents[b]; });
  const double l = extents[by_size[0]], w = extents[by_size[1]], h = extents[by_size[2]];
  InscribedCylinder c;
  if (l - w <= w - h) {  // a plate: length and width the closer pair
    c.axis = by_size[2];
    c.diameter = l;
  } else {  // a rod
    c.axis = by_size[0];
    c.diameter = w;
  }
  c.length = extents[c.axis];
  return c;
}

PartGeometry::PartGeometry(std::vector<TriangleMesh> solids, std::vector<FeatureGeometry> features,
                           bool holes_as_cavities)
    : solids_(std::move(solids)), features_(std::move(features)) {
  for (const TriangleMesh& s : solids_) {
    for (const Eigen::Vector3d& p : s.vertices) bounding_box_.extend(p);
  }
  for (const FeatureGeometry& f : features_) {
    if (!holes_as_cavities || !HasCavity(f) || !f.normal.allFinite() || f.normal.norm() < 1e-12 || !f.center.allFinite()) continue;
    Cavity c;
    c.feature = f.name;
    c.opening_center = f.center;
    c.normal = f.normal.normalized();
    c.rectangular = Traits(f.type).rectangular;
    c.length_direction = ProfileLengthDirection(f, c.normal);
    c.diameter = f.diameter;
    c.length = f.length;
    c.width = f.width;
    c.depth = CavityDepth(f);
    const bool sized = c.rectangular ? (c.length > 0 && c.width > 0) : c.diameter > 0;
    if (sized && c.depth > 0) cavities_.push_back(std::move(c));
  }
  model_ = std::make_shared<const detail::CollisionModel>(solids_);
  samples_ = std::make_shared<detail::SampleCache>();
}

bool Cavity::Contains(const Eigen::Vector3d& p, double slack) const {
  const Eigen::Vector3d rel = p - opening_center;
  const double t = rel.dot(normal);
  if (t > slack || t < -depth - slack) return false;
  const Eigen::Vector3d across = rel - t * normal;
  if (!rectangular) return across.norm() <= diameter / 2.0 + slack;
  const Eigen::Vector3d v = normal.cross(length_direction);
  return std::abs(across.dot(length_direction)) <= length / 2.0 + slack &&
         std::abs(across.dot(v)) <= width / 2.0 + slack;
}

bool PartGeometry::IsMaterial(const Eigen::Vector3d& p) const {
  if (!bounding_box_.contains(p)) return false;
  const double slack = 1e-9 * std::max(1.0, bounding_box_.diagonal().norm());
  for (const Cavity& c : cavities_)
    if (c.Contains(p, slack)) return false;
  return model_->Contains(p, box_is_envelope_ ? 1 : 0);
}

const MaterialSamples& PartGeometry::material_samples() const {
  std::call_once(samples_->once, [this] {
    MaterialSamples& out = samples_->samples;
    if (bounding_box_.isEmpty()) return;
    const Eigen::Vector3d size = bounding_box_.sizes();
    if (!(size.minCoeff() > 0.0)) return;
    // Near-cubic cells of side h, about kCells of them over the box; a side
    // thinner than h is one cell thick and h is found again for the others.
    bool thin[3] = {false, false, false};
    double h = 0.0;
    for (int pass = 0; pass < 3; ++pass) {
      double volume = 1.0;
      int free = 0;
      for (int k = 0; k < 3; ++k)
        if (!thin[k]) volume *= size[k], ++free;
      h = std::pow(volume / MaterialSamples::kCells, 1.0 / free);
      bool changed = false;
      for (int k = 0; k < 3; ++k)
        if (!thin[k] && size[k] < h && free > 1) thin[k] = changed = true;
      if (!changed) break;
    }
    Eigen::Vector3i n;
    for (int k = 0; k < 3; ++k) n[k] = thin[k] ? 1 : std::max(1, static_cast<int>(std::lround(size[k] / h)));
    const Eigen::Vector3d cell = size.cwiseQuotient(n.cast<double>());
    out.cell_volume = cell.prod();
    for (int i = 0; i < n.x(); ++i)
      for (int j = 0; j < n.y(); ++j)
        for (int k = 0; k < n.z(); ++k) {
          const Eigen::Vector3d p = bounding_box_.min() + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
          if (IsMaterial(p)) out.points.push_back(p);
        }
  });
  return samples_->samples;
}

PartGeometry PartGeometry::FromMeshFile(const std::filesystem::path& file, std::vector<FeatureGeometry> features,
                                        const MeshLimits& limits, bool holes_as_cavities) {
  std::vector<TriangleMesh> solids;
  solids.push_back(detail::ReadClosedMesh(file, limits));
  return PartGeometry(std::move(solids), std::move(features), holes_as_cavities);
}

PartGeometry PartGeometry::FromPrimitive(BaseShape shape, const Eigen::Vector3d& size,
                                         std::vector<FeatureGeometry> features, int segments) {
  if (!size.allFinite() || (size.array() <= 0.0).any()) {
    throw tenon::InvalidArgument("part size must be three finite numbers > 0");
  }
  std::vector<TriangleMesh> solids;
  if (shape == BaseShape::kBox) {
    solids.push_back(MakeBox(size));
  } else {
    const InscribedCylinder c = CylinderInBox(size);
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    half[c.axis] = c.length / 2.0;
    solids.push_back(MakeCylinder(-half, half, c.diameter / 2.0, segments));
  }
  bool buried = false;
  for (const FeatureGeometry& f : features) {
    CheckDimension(f, "diameter", f.diameter);
    CheckDimension(f, "depth", f.depth);
    CheckDimension(f, "length", f.length);
    CheckDimension(f, "width", f.width);
    CheckDimension(f, "height", f.height);
    if (!f.normal.allFinite() || f.normal.norm() < 1e-12 || !f.center.allFinite()) continue;
    const Eigen::Vector3d n = f.normal.normalized();
    double extent = 0.0;
    if (f.type == FeatureType::kCylindricalShaft) extent = f.height;
    if (f.type == FeatureType::kThread && !f.internal) extent = f.width;
    if (extent > 0.0 && f.diameter > 0.0) {
      solids.push_back(MakeCylinder(f.center - extent * n, f.center, f.diameter / 2.0, segments));
      // A free end on or inside the box: the shaft runs back into it, so
      // the box cannot be the part's shape (it would bury the shaft).
      const Eigen::Vector3d grown = size / 2.0 + Eigen::Vector3d::Constant(1e-9 * size.norm());
      if ((f.center.cwiseAbs().array() <= grown.array()).all()) buried = true;
    }
  }
  PartGeometry part(std::move(solids), std::move(features), true);
  part.box_is_envelope_ = buried;
  return part;
}

PartGeometry PartGeometry::FromObject(const Object& object, const MeshLimits& limits, int segments) {
  std::vector<FeatureGeometry> features;
  features.reserve(object.features.size());
  for (const Feature& f : object.features) features.emplace_back(f);
  if (!object.mesh.empty()) return FromMeshFile(object.mesh, std::move(features), limits);
  return FromPrimitive(BaseShapeFromName(object.shape), object.Extents(), std::move(features), segments);
}

const FeatureGeometry* PartGeometry::FindFeature(std::string_view name) const {
  for (const FeatureGeometry& f : features_) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::size_t PartGeometry::triangle_count() const {
  std::size_t n = 0;
  for (const TriangleMesh& s : solids_) n += s.triangles.size();
  return n;
}

}  // namespace tenon::geometry

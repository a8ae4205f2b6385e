#include "sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tenon::planner::geometry::detail {
namespace {

bool PositiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

// The profile's in-plane length direction, part frame: the one the feature
// gives, else the part's x axis (its length, section 3.2), else y, projected
// onto the feature plane.
Eigen::Vector3d LengthDirection(const FeatureGeometry& feature, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d candidates[] = {feature.length_direction, Eigen::Vector3d::UnitX(),
                                        Eigen::Vector3d::UnitY()};
  for (const Eigen::Vector3d& c : candidates) {
    if (!c.allFinite()) continue;
    const Eigen::Vector3d projected = c - normal * normal.dot(c);
    if (projected.norm() > 1e-6 * std::max(1.0, c.norm())) return projected.normalized();
  }
  return normal.unitOrthogonal();
}

// Subtracts [cut.begin, cut.end] from every interval of `pieces`.
void Subtract(std::vector<Interval>& pieces, const Interval& cut) {
  std::vector<Interval> out;
  for (const Interval& piece : pieces) {
    if (cut.end <= piece.begin || cut.begin >= piece.end) {
      out.push_back(piece);
      continue;
    }
    if (cut.begin > piece.begin) out.push_back({piece.begin, cut.begin});
    if (cut.end < piece.end) out.push_back({cut.end, piece.end});
  }
  pieces = std::move(out);
}

}  // namespace

double Sweep::BoundingRadius() const {
  return rectangular ? std::hypot(half_length, half_width) : radius;
}

std::optional<Sweep> MakeSweep(const FeatureGeometry& feature, const kinematics::Pose& world_T_part,
                               const Eigen::AlignedBox3d& scene_box, const AccessOptions& options,
                               std::string& reason) {
  const std::string what = "feature '" + feature.name + "' (" + std::string(ToString(feature.type)) + ")";
  if (!feature.center.allFinite()) {
    reason = what + " has a non-finite centre";
    return std::nullopt;
  }
  if (!feature.normal.allFinite() || feature.normal.norm() < 1e-12) {
    reason = what + " has no normal axis";
    return std::nullopt;
  }
  const Eigen::Vector3d normal = feature.normal.normalized();

  Sweep sweep;
  sweep.rectangular = feature.type == FeatureType::kRectangularHole ||
                      feature.type == FeatureType::kRectangularFace;
  double size = 0.0;
  if (sweep.rectangular) {
    if (!PositiveFinite(feature.length) || !PositiveFinite(feature.width)) {
      reason = what + " has zero or unknown length or width";
      return std::nullopt;
    }
    size = std::max(feature.length, feature.width);
  } else {
    if (!PositiveFinite(feature.diameter)) {
      reason = what + " has zero or unknown diameter";
      return std::nullopt;
    }
    size = feature.diameter;
  }
  sweep.tolerance = options.contact_tolerance * size;
  const double tol = sweep.tolerance;

  // Where the sweep stops: into a cavity to its depth (the peg must reach the
  // bottom, section 4.7 step 4), at the end of a cylindrical surface's span,
  // else just off the mating surface.
  double begin = tol;
  if (HasCavity(feature)) {
    const double depth = CavityDepth(feature);
    if (!PositiveFinite(depth)) {
      reason = what + " has zero or unknown depth";
      return std::nullopt;
    }
    begin = std::min(tol, -(depth - tol));
  } else if (feature.type == FeatureType::kCylindricalSurface) {
    if (!PositiveFinite(feature.height)) {
      reason = what + " has zero or unknown height";
      return std::nullopt;
    }
    begin = feature.height / 2.0 + tol;
  }

  const Eigen::Vector3d u_part = LengthDirection(feature, normal);
  sweep.center = world_T_part * feature.center;
  sweep.axis = (world_T_part.linear() * normal).normalized();
  sweep.u = (world_T_part.linear() * u_part).normalized();
  sweep.v = sweep.axis.cross(sweep.u).normalized();

  if (sweep.rectangular) {
    sweep.half_length = feature.length / 2.0 - tol;
    sweep.half_width = feature.width / 2.0 - tol;
    if (sweep.half_length <= 0.0 || sweep.half_width <= 0.0) {
      reason = what + " is too thin for the contact tolerance";
      return std::nullopt;
    }
    sweep.polygon = {{-sweep.half_length, -sweep.half_width},
                     {sweep.half_length, -sweep.half_width},
                     {sweep.half_length, sweep.half_width},
                     {-sweep.half_length, sweep.half_width}};
  } else {
    sweep.radius = feature.diameter / 2.0 - tol;
    const int n = std::max(options.round_segments, 3);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      sweep.polygon.emplace_back(sweep.radius * std::cos(a), sweep.radius * std::sin(a));
    }
  }

  // "From far outside": past every corner of the scene's box.
  double end = begin + size;
  if (!scene_box.isEmpty()) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner = scene_box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
      end = std::max(end, (corner - sweep.center).dot(sweep.axis) + size);
    }
  }
  sweep.extent = {begin, end};
  return sweep;
}

std::vector<Interval> PiecesOutsideCavities(const Sweep& sweep, const PartGeometry& part,
                                            const kinematics::Pose& world_T_part) {
  std::vector<Interval> pieces = {sweep.extent};
  for (const Cavity& cavity : part.cavities()) {
    const Eigen::Vector3d n = (world_T_part.linear() * cavity.normal).normalized();
    const double alignment = n.dot(sweep.axis);
    if (std::abs(alignment) < 1.0 - 1e-9) continue;
    const Eigen::Vector3d o = world_T_part * cavity.opening_center;
    const Eigen::Vector3d cu = (world_T_part.linear() * cavity.length_direction).normalized();
    const Eigen::Vector3d cv = n.cross(cu);
    const double slack = 1e-9 * (1.0 + sweep.BoundingRadius());
    // The cross-sections are convex, so the profile polygon lies within the
    // cavity's when all its corners do.
    bool inside = true;
    for (const Eigen::Vector2d& q : sweep.polygon) {
      Eigen::Vector3d rel = sweep.center + q.x() * sweep.u + q.y() * sweep.v - o;
      rel -= n * n.dot(rel);
      if (cavity.rectangular) {
        inside = std::abs(rel.dot(cu)) <= cavity.length / 2.0 + slack &&
                 std::abs(rel.dot(cv)) <= cavity.width / 2.0 + slack;
      } else {
        inside = rel.norm() <= cavity.diameter / 2.0 + slack;
      }
      if (!inside) break;
    }
    if (!inside) continue;
    const double t_opening = (o - sweep.center).dot(sweep.axis);
    Interval cut = alignment > 0.0 ? Interval{t_opening - cavity.depth, t_opening}
                                   : Interval{t_opening, t_opening + cavity.depth};
    cut.begin -= sweep.tolerance;
    cut.end += sweep.tolerance;
    Subtract(pieces, cut);
  }
  return pieces;
}

bool ConvexPrism::Contains(const Eigen::Vector3d& p) const {
  for (const auto& [n, offset] : planes) {
    if (n.dot(p) > offset + 1e-12 * (1.0 + std::abs(offset))) return false;
  }
  return true;
}

Eigen::AlignedBox3d ConvexPrism::BoundingBox() const {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : bottom) box.extend(p);
  for (const Eigen::Vector3d& p : top) box.extend(p);
  return box;
}

namespace {
void ComputePlanes(ConvexPrism& prism) {
  prism.planes.clear();
  const std::size_t n = prism.bottom.size();
  const Eigen::Vector3d axis = (prism.top[0] - prism.bottom[0]).normalized();
  prism.planes.emplace_back(-axis, -axis.dot(prism.bottom[0]));
  prism.planes.emplace_back(axis, axis.dot(prism.top[0]));
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d edge = prism.bottom[(i + 1) % n] - prism.bottom[i];
    // Counter-clockwise about the axis, so edge x axis points outward.
    const Eigen::Vector3d out = edge.cross(axis).normalized();
    prism.planes.emplace_back(out, out.dot(prism.bottom[i]));
  }
}
}  // namespace

ConvexPrism MakePrism(const Sweep& sweep, const Interval& interval) {
  ConvexPrism prism;
  for (const Eigen::Vector2d& q : sweep.polygon) {
    const Eigen::Vector3d in_plane = q.x() * sweep.u + q.y() * sweep.v;
    prism.bottom.push_back(sweep.PointAt(interval.begin) + in_plane);
    prism.top.push_back(sweep.PointAt(interval.end) + in_plane);
  }
  ComputePlanes(prism);
  return prism;
}

ConvexPrism Transform(const kinematics::Pose& a_T_b, const ConvexPrism& prism_in_b) {
  ConvexPrism prism;
  for (const Eigen::Vector3d& p : prism_in_b.bottom) prism.bottom.push_back(a_T_b * p);
  for (const Eigen::Vector3d& p : prism_in_b.top) prism.top.push_back(a_T_b * p);
  ComputePlanes(prism);
  return prism;
}

}  // namespace tenon::planner::geometry::detail

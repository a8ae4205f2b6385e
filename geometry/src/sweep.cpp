#include "sweep.hpp"

#include <algorithm>
#include <cmath>

namespace tenon::geometry::detail {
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
  sweep.rectangular = Traits(feature.type).rectangular;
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
  } else if (feature.type == FeatureType::kCylindricalShaft || feature.type == FeatureType::kCylindricalSurface ||
             (feature.type == FeatureType::kThread && !feature.internal)) {
    // The mating part is hollow (a hole, a nut): it comes as a sleeve, and
    // whatever stands on the axis inside the feature's own diameter (a peg
    // already fitted through the part, say) goes into its hollow.
    sweep.inner_radius = feature.diameter / 2.0 + tol;
    sweep.radius = feature.diameter / 2.0 * (1.0 + 2.0 * options.sleeve_wall) - tol;
  } else {
    sweep.radius = feature.diameter / 2.0 - tol;
  }

  // "From far outside": past every corner of the scene's box.
  double end = begin + size;
  if (!scene_box.isEmpty()) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner = scene_box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
      end = std::max(end, (corner - sweep.center).dot(sweep.axis) + size);
    }
  }
  // Bounded: only the corridor the mating part and the fingers pass, out
  // from the mating surface (or from where a cylindrical surface's span
  // ends); never shorter than the profile's size beyond where it starts.
  end = std::min(end, std::max(begin, 0.0) + options.approach_length);
  end = std::max(end, begin + size);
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
    // The cross-sections are convex, so a rectangle lies within the cavity's
    // when all its corners do; a disc when its centre is far enough inside.
    bool inside = true;
    if (!sweep.rectangular) {
      Eigen::Vector3d rel = sweep.center - o;
      rel -= n * n.dot(rel);
      const double r = sweep.radius;
      inside = cavity.rectangular ? std::abs(rel.dot(cu)) + r <= cavity.length / 2.0 + slack &&
                                        std::abs(rel.dot(cv)) + r <= cavity.width / 2.0 + slack
                                  : rel.norm() + r <= cavity.diameter / 2.0 + slack;
    }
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

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Sutherland-Hodgman: the part of `poly` where sign * (t - bound) >= 0.
std::vector<Eigen::Vector3d> ClipSlab(const std::vector<Eigen::Vector3d>& poly, const std::vector<double>& t,
                                      std::vector<double>& t_out, double bound, double sign) {
  std::vector<Eigen::Vector3d> out;
  t_out.clear();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double di = sign * (t[i] - bound), dj = sign * (t[j] - bound);
    if (di >= 0.0) {
      out.push_back(poly[i]);
      t_out.push_back(t[i]);
    }
    if ((di >= 0.0) != (dj >= 0.0)) {
      const double s = di / (di - dj);
      out.push_back(poly[i] + s * (poly[j] - poly[i]));
      t_out.push_back(bound);
    }
  }
  return out;
}

double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

// Separating-axis test of two convex polygons in the plane (either may be a
// segment or a point): the edge normals of both are the candidate axes.
bool ConvexPolygonsMeet(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& q) {
  for (const auto* poly : {&p, &q}) {
    const std::size_t n = poly->size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d edge = (*poly)[(i + 1) % n] - (*poly)[i];
      if (edge.squaredNorm() == 0.0) continue;
      const Eigen::Vector2d axis(-edge.y(), edge.x());
      double pmin = INFINITY, pmax = -INFINITY, qmin = INFINITY, qmax = -INFINITY;
      for (const Eigen::Vector2d& x : p) pmin = std::min(pmin, x.dot(axis)), pmax = std::max(pmax, x.dot(axis));
      for (const Eigen::Vector2d& x : q) qmin = std::min(qmin, x.dot(axis)), qmax = std::max(qmax, x.dot(axis));
      if (pmax < qmin || qmax < pmin) return false;
    }
  }
  return true;
}

}  // namespace

bool ConvexPrism::IntersectsTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     const Eigen::Vector3d& c) const {
  std::vector<Eigen::Vector3d> poly = {a, b, c};
  std::vector<double> t = {(a - origin).dot(axis), (b - origin).dot(axis), (c - origin).dot(axis)};
  std::vector<double> t_clipped;
  poly = ClipSlab(poly, t, t_clipped, t0, 1.0);
  if (poly.empty()) return false;
  poly = ClipSlab(poly, t_clipped, t, t1, -1.0);
  if (poly.empty()) return false;
  std::vector<Eigen::Vector2d> q;
  q.reserve(poly.size());
  for (const Eigen::Vector3d& p : poly) q.emplace_back((p - origin).dot(u), (p - origin).dot(v));
  if (!round) return ConvexPolygonsMeet(polygon, q);
  // An annulus: the polygon must reach the outer disc and not lie wholly in
  // the hollow (a convex polygon does when all its vertices do).
  if (inner_radius > 0.0 &&
      std::all_of(q.begin(), q.end(), [&](const Eigen::Vector2d& x) { return x.squaredNorm() < inner_radius * inner_radius; }))
    return false;
  // Disc of `radius` about (0, 0) against the convex polygon q: the centre
  // inside q (when q has area), or an edge within the radius.
  double area = 0.0;
  for (std::size_t i = 0; i < q.size(); ++i) area += Cross(q[i], q[(i + 1) % q.size()]);
  if (std::abs(area) > 1e-300) {
    bool inside = true;
    for (std::size_t i = 0; i < q.size() && inside; ++i) {
      const double side = Cross(q[(i + 1) % q.size()] - q[i], -q[i]);
      inside = area > 0.0 ? side >= 0.0 : side <= 0.0;
    }
    if (inside) return true;
  }
  const Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (SegmentDistance(centre, q[i], q[(i + 1) % q.size()]) <= radius) return true;
  }
  return false;
}

bool ConvexPrism::Contains(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d rel = p - origin;
  const double t = rel.dot(axis);
  if (t < t0 || t > t1) return false;
  const Eigen::Vector2d q(rel.dot(u), rel.dot(v));
  if (round) return q.squaredNorm() <= radius * radius && q.squaredNorm() >= inner_radius * inner_radius;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (Cross(polygon[(i + 1) % polygon.size()] - polygon[i], q - polygon[i]) < 0.0) return false;
  }
  return true;
}

Eigen::AlignedBox3d ConvexPrism::BoundingBox() const {
  Eigen::AlignedBox3d box;
  for (const double t : {t0, t1}) {
    const Eigen::Vector3d centre = origin + t * axis;
    if (round) {
      // A disc of radius r with unit normal a reaches r sqrt(1 - a_k^2) along axis k.
      const Eigen::Vector3d reach =
          radius * (Eigen::Vector3d::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      box.extend(centre - reach);
      box.extend(centre + reach);
    } else {
      for (const Eigen::Vector2d& q : polygon) box.extend(centre + q.x() * u + q.y() * v);
    }
  }
  return box;
}

ConvexPrism MakePrism(const Sweep& sweep, const Interval& interval) {
  ConvexPrism prism;
  prism.origin = sweep.center;
  prism.axis = sweep.axis;
  prism.u = sweep.u;
  prism.v = sweep.v;
  prism.t0 = interval.begin;
  prism.t1 = interval.end;
  prism.round = !sweep.rectangular;
  prism.radius = sweep.radius;
  prism.inner_radius = sweep.inner_radius;
  prism.polygon = sweep.polygon;
  return prism;
}

ConvexPrism Transform(const kinematics::Pose& a_T_b, const ConvexPrism& prism_in_b) {
  ConvexPrism prism = prism_in_b;
  prism.origin = a_T_b * prism_in_b.origin;
  prism.axis = a_T_b.linear() * prism_in_b.axis;
  prism.u = a_T_b.linear() * prism_in_b.u;
  prism.v = a_T_b.linear() * prism_in_b.v;
  return prism;
}

}  // namespace tenon::geometry::detail

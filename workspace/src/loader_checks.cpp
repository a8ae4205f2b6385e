// Checks beyond the shape of the tree: the bytes of the file, and the
// warnings of legal but suspicious input.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "loader_internal.hpp"

namespace tenon::loader {

void CheckBytes(std::string_view text, Diagnostics& diag) {
  // Binary garbage and invalid UTF-8 are reported at their place before the
  // YAML parser sees them.
  int line = 1, column = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t len = 1;
    bool ok = true;
    if (c == 0) {
      ok = false;
    } else if (c < 0x80) {
      ok = (c >= 0x20 && c != 0x7f) || c == '\n' || c == '\r' || c == '\t';
    } else if ((c & 0xE0) == 0xC0) {
      len = 2;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
    } else {
      ok = false;
    }
    if (ok && len > 1) {
      if (i + len > text.size()) ok = false;
      for (std::size_t k = 1; ok && k < len; ++k)
        ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    }
    if (!ok) {
      diag.Error(diag.Loc(line, column), "the file is not UTF-8 text (byte 0x" +
                                   std::string(1, "0123456789abcdef"[c >> 4]) +
                                   std::string(1, "0123456789abcdef"[c & 15]) + ")");
      throw Abort{};
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += len;
  }
}

namespace {

std::string Num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// The part's extents along its own x, y, z (Object::Extents).
Eigen::Vector3d Extents(const Object& o) { return o.Extents(); }

/// The distance from `center` along -`normal` to the far side of a box of
/// `extents` centred at the origin; 0 when the centre lies outside.
double RunInside(const Eigen::Vector3d& center, const Eigen::Vector3d& normal, const Eigen::Vector3d& extents) {
  double run = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double h = extents[i] / 2, n = normal[i];
    if (std::abs(n) < 1e-12) continue;
    run = std::min(run, n > 0 ? (center[i] + h) / n : (h - center[i]) / -n);
  }
  return std::max(run, 0.0);
}

/// A posed part's box in workspace coordinates (axis-aligned).
struct Box {
  Eigen::Vector3d lo, hi;
};
Box WorldBox(const Object& o) {
  const Eigen::Vector3d half = Extents(o) / 2;
  const Eigen::Matrix3d r = o.world_T_object.rotation();
  const Eigen::Vector3d reach = r.cwiseAbs() * half;
  const Eigen::Vector3d c = o.world_T_object.translation();
  return {c - reach, c + reach};
}

}  // namespace

void WarnSuspicious(const Workspace& ws, Values& values) {
  // Features against their part's box: only where the file gave the box
  // (a derived one holds the features by construction). A tolerance of
  // 1e-6 of the part's size forgives rounding.
  for (const Object& o : ws.objects) {
    if (o.size_derived || o.size.maxCoeff() <= 0) continue;
    const Eigen::Vector3d ext = Extents(o);
    const double tol = 1e-6 * ext.maxCoeff();
    for (const Feature& f : o.features) {
      const std::string what = "feature " + o.name + "." + f.name;
      // A shaft or an external thread may stand out of the box: its free
      // end (the centre) outside, as long as it runs back (height, width
      // along -normal) to the box.
      const double back = f.type == FeatureType::kCylindricalShaft              ? f.height
                          : f.type == FeatureType::kThread && !f.internal ? f.width
                                                                          : 0.0;
      auto outside = [&](const Eigen::Vector3d& p) { return ((p.cwiseAbs() - ext / 2).array() > tol).any(); };
      const bool stands_out = back > 0 && f.normal.norm() > 1e-12 && !outside(f.center - back * f.normal.normalized());
      if (outside(f.center) && !stands_out) {
        values.Warn(f.location, what + ": its center (" + Num(f.center[0]) + ", " + Num(f.center[1]) + ", " +
                                    Num(f.center[2]) + ") lies outside the part's box (" + Num(ext[0]) + " x " +
                                    Num(ext[1]) + " x " + Num(ext[2]) + " about the object's origin)");
        continue;
      }
      if (IsHollow(f.type)) {
        const double run = RunInside(f.center, f.normal, ext);
        if (f.depth > run + tol)
          values.Warn(f.location, what + ": depth " + Num(f.depth) + " reaches past the part: from its opening to "
                                      "the far side of the part's box is " + Num(run));
      }
    }
  }
  // Parts overlapping where they start: every object left at the origin,
  // or posed into another. Only parts with a box, and each pair once; a
  // fixed part and what is to be mated to it may touch (a shared face is
  // no overlap), so only overlaps deeper than 1e-6 of the smaller part count.
  std::vector<Box> boxes;
  for (const Object& o : ws.objects) boxes.push_back(WorldBox(o));
  int reported = 0;
  for (std::size_t i = 0; i < ws.objects.size() && reported < 10; ++i) {
    for (std::size_t j = i + 1; j < ws.objects.size() && reported < 10; ++j) {
      const Object& a = ws.objects[i];
      const Object& b = ws.objects[j];
      if (a.size.maxCoeff() <= 0 || b.size.maxCoeff() <= 0) continue;
      const double tol = 1e-6 * std::min(a.size.maxCoeff(), b.size.maxCoeff());
      const Eigen::Vector3d depth = boxes[i].hi.cwiseMin(boxes[j].hi) - boxes[i].lo.cwiseMax(boxes[j].lo);
      if (depth.minCoeff() <= tol) continue;
      ++reported;
      values.Warn(b.location, "objects " + a.name + " and " + b.name +
                                  " overlap where they start (their boxes at their poses intersect); give each a "
                                  "`pose` that puts it apart on the bench");
    }
  }
  // Engaged threads that cannot mesh: both internal or both external, or
  // diameters or pitches not nearly equal.
  for (const Relation& r : ws.relations) {
    if (r.predicate != Predicate::kEngaged || r.args.size() != 2) continue;
    const Feature* t[2];
    for (int k = 0; k < 2; ++k) t[k] = ws.FindObject(r.args[k].object)->FindFeature(r.args[k].feature);
    std::string why;
    if (t[0]->internal == t[1]->internal)
      why = std::string("both are ") + (t[0]->internal ? "internal" : "external");
    else if (!NearlyEqual(t[0]->diameter, t[1]->diameter, ws.tolerances))
      why = "their diameters differ (" + Num(t[0]->diameter) + " and " + Num(t[1]->diameter) + ")";
    else if (!NearlyEqual(t[0]->pitch, t[1]->pitch, ws.tolerances))
      why = "their pitches differ (" + Num(t[0]->pitch) + " and " + Num(t[1]->pitch) + ")";
    if (!why.empty())
      values.Warn(r.location, "engaged threads " + r.args[0].object + "." + r.args[0].feature + " and " +
                                  r.args[1].object + "." + r.args[1].feature + " cannot mesh: " + why);
  }
}

}  // namespace tenon::loader

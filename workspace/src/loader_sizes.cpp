// Sizes: the part's box given (`size`, `box`) or derived from its features,
// and its volume and area estimated when the file does not give them.

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>

#include "loader_internal.hpp"

namespace tenon::loader {

namespace {

std::string List(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  return os.str();
}

/// Extents: three numbers, each > 0 and within the bound of coordinates.
std::optional<Eigen::Vector3d> Extents(const Node& n, const std::string& what, Values& values) {
  auto v = values.Vector(n, what, false);
  if (!v) return std::nullopt;
  if (v->minCoeff() <= 0) {
    values.Error(n, what + ": every extent must be greater than 0");
    return std::nullopt;
  }
  if (v->maxCoeff() > kMaxCoordinate) {
    values.Error(n, what + ": an extent of " + Echo(n[static_cast<std::size_t>(v->maxCoeff() == (*v)[0] ? 0 : v->maxCoeff() == (*v)[1] ? 1 : 2)].Text()) +
                        " is beyond the bound of lengths (at most 1e9 in the file's unit), and its volume "
                        "cannot be computed");
    return std::nullopt;
  }
  return v;
}

}  // namespace

bool ReadSize(const Layers& layers, const std::string& what, Object& object, Values& values) {
  // `box` gives the extents along the part's own axes; `size` is them
  // sorted largest first (workspace-format: Object).
  const Node box_node = layers.Get("box");
  const Node size_node = layers.Get("size");
  std::optional<Eigen::Vector3d> box, size;
  if (box_node && !(box = Extents(box_node, what + ".box", values))) return false;
  if (size_node && !(size = Extents(size_node, what + ".size", values))) return false;
  if (box) {
    Eigen::Vector3d sorted = *box;
    std::sort(sorted.data(), sorted.data() + 3, std::greater<>());
    if (size && (*size - sorted).cwiseAbs().maxCoeff() > 1e-9 * sorted[0]) {
      values.Error(size_node, what + ".size: " + List(*size) + " does not agree with box " + List(*box) +
                                  " (size is the box's extents largest first, " + List(sorted) +
                                  "; give one of them)");
      return false;
    }
    object.box = *box;
    object.size = sorted;
    return true;
  }
  if (!size) return false;
  if ((*size)[0] < (*size)[1] || (*size)[1] < (*size)[2]) {
    Eigen::Vector3d sorted = *size;
    std::sort(sorted.data(), sorted.data() + 3, std::greater<>());
    values.Error(size_node, what + ".size: list [length, width, height], largest first (" + List(sorted) +
                                "); for the extents along the part's own x, y, z axes, write `box: " +
                                List(*size) + "` instead");
    return false;
  }
  object.size = *size;
  return true;
}

void DeriveSize(Object& object, Values& values) {
  // Without a `size`, the part's box is the box of its features: each feature
  // is a disc (or rectangle) at its centre across its normal, swept along the
  // normal by its depth or height. A disc of radius r with unit normal n
  // extends r * sqrt(1 - n_i^2) along axis i.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Feature& f : object.features) {
    const double radius = f.ProfileSize() / 2;
    double run = 0;
    if (f.type == FeatureType::kCylindricalHole || f.type == FeatureType::kRectangularHole ||
        f.type == FeatureType::kSemiCylindricalDepression)
      run = -f.depth;
    else if (f.type == FeatureType::kCylindricalShaft)
      run = -f.height;
    else if (f.type == FeatureType::kThread)
      run = -f.width;
    for (double t : {0.0, run}) {
      const Eigen::Vector3d c = f.center + t * f.normal;
      for (int i = 0; i < 3; ++i) {
        const double e = radius * std::sqrt(std::max(0.0, 1 - f.normal[i] * f.normal[i]));
        lo[i] = std::min(lo[i], c[i] - e);
        hi[i] = std::max(hi[i], c[i] + e);
      }
    }
  }
  Eigen::Vector3d extent = hi - lo;
  if (object.features.empty() || !extent.allFinite() || extent.minCoeff() <= 0) {
    values.Error(object.location, "object " + object.name +
                               ": `size` is missing and cannot be derived from its features "
                               "(they span no volume); give `size` or `mesh`");
    return;
  }
  // The extents stay along the part's axes (`box`), as the solid is built.
  object.box = extent;
  std::sort(extent.data(), extent.data() + 3, std::greater<>());
  object.size = extent;
  object.size_derived = true;
}

void EstimateVolumeAndArea(Object& object) {
  // Volume and area, when not given, come from the box (a cylinder when the
  // shape says so) less the cavities of its holes: an estimate until the solid
  // model of the part is built.
  const double l = object.size[0], w = object.size[1], h = object.size[2];
  const bool round = IsRoundShape(object.shape);
  if (object.volume <= 0 && l > 0) {
    double v = round ? M_PI / 4 * l * w * h : l * w * h;
    for (const Feature& f : object.features) {
      if (f.type == FeatureType::kCylindricalHole) v -= M_PI / 4 * f.diameter * f.diameter * f.depth;
      if (f.type == FeatureType::kRectangularHole) v -= f.length * f.width * f.depth;
    }
    object.volume = std::max(v, 0.05 * l * w * h);
    object.volume_derived = true;
  }
  if (object.area <= 0 && l > 0) {
    object.area = round ? M_PI * l * h + M_PI / 2 * l * w : 2 * (l * w + l * h + w * h);
    object.area_derived = true;
  }
}

}  // namespace tenon::loader

#include "tenon/planner/geometry/feature_geometry.hpp"

#include <array>
#include <utility>

namespace tenon::planner::geometry {
namespace {

constexpr std::array<std::pair<FeatureType, std::string_view>, 8> kNames = {{
    {FeatureType::kCylindricalHole, "cylindrical-hole"},
    {FeatureType::kRectangularHole, "rectangular-hole"},
    {FeatureType::kThread, "thread"},
    {FeatureType::kRectangularFace, "rectangular-face"},
    {FeatureType::kCircularFace, "circular-face"},
    {FeatureType::kCylindricalSurface, "cylindrical-surface"},
    {FeatureType::kSemiCylindricalDepression, "semi-cylindrical-depression"},
    {FeatureType::kCylindricalShaft, "cylindrical-shaft"},
}};

}  // namespace

std::string_view ToString(FeatureType type) {
  for (const auto& [t, name] : kNames) {
    if (t == type) return name;
  }
  return "unknown";
}

std::optional<FeatureType> FeatureTypeFromString(std::string_view name) {
  for (const auto& [t, n] : kNames) {
    if (n == name) return t;
  }
  return std::nullopt;
}

bool IsHollow(FeatureType type) {
  return type == FeatureType::kCylindricalHole || type == FeatureType::kRectangularHole ||
         type == FeatureType::kSemiCylindricalDepression;
}

bool HasCavity(const FeatureGeometry& feature) {
  return IsHollow(feature.type) || (feature.type == FeatureType::kThread && feature.internal);
}

double CavityDepth(const FeatureGeometry& feature) {
  if (IsHollow(feature.type)) return feature.depth;
  if (feature.type == FeatureType::kThread && feature.internal) return feature.width;
  return 0.0;
}

}  // namespace tenon::planner::geometry

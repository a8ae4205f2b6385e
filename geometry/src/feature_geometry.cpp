#include "tenon/geometry/feature_geometry.hpp"


namespace tenon::geometry {

bool HasCavity(const FeatureGeometry& feature) {
  return IsHollow(feature.type) || (feature.type == FeatureType::kThread && feature.internal);
}

double CavityDepth(const FeatureGeometry& feature) {
  if (IsHollow(feature.type)) return feature.depth;
  if (feature.type == FeatureType::kThread && feature.internal) return feature.width;
  return 0.0;
}

}  // namespace tenon::geometry

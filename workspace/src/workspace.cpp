#include "tenon/workspace/workspace.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tenon {

namespace {
using D = Dimension;
// Table 1 of the paper, and the shaft (workspace-format.md's feature table).
constexpr std::array<FeatureTypeTraits, 8> kFeatureTypes{{
    {FeatureType::kCylindricalHole, "cylindrical-hole", {D::kDiameter, D::kDepth}, 2, true, false},
    {FeatureType::kRectangularHole, "rectangular-hole", {D::kLength, D::kWidth, D::kDepth}, 3, true, true},
    {FeatureType::kThread, "thread", {D::kInternal, D::kDiameter, D::kWidth, D::kPitch}, 4, false, false},
    {FeatureType::kRectangularFace, "rectangular-face", {D::kLength, D::kWidth}, 2, false, true},
    {FeatureType::kCircularFace, "circular-face", {D::kDiameter}, 1, false, false},
    {FeatureType::kCylindricalSurface, "cylindrical-surface", {D::kDiameter, D::kHeight}, 2, false, false},
    {FeatureType::kSemiCylindricalDepression, "semi-cylindrical-depression", {D::kDiameter, D::kDepth}, 2, true, false},
    {FeatureType::kCylindricalShaft, "cylindrical-shaft", {D::kDiameter, D::kHeight}, 2, false, false},
}};

constexpr bool InEnumOrder() {
  for (std::size_t i = 0; i < kFeatureTypes.size(); ++i)
    if (static_cast<std::size_t>(kFeatureTypes[i].type) != i) return false;
  return true;
}
static_assert(InEnumOrder(), "kFeatureTypes must list the types in enum order");

}  // namespace

std::string_view ToString(Dimension dimension) {
  switch (dimension) {
    case Dimension::kInternal: return "internal";
    case Dimension::kDiameter: return "diameter";
    case Dimension::kLength: return "length";
    case Dimension::kWidth: return "width";
    case Dimension::kDepth: return "depth";
    case Dimension::kHeight: return "height";
    case Dimension::kPitch: return "pitch";
  }
  return "?";
}

std::span<const FeatureTypeTraits> AllFeatureTypes() { return kFeatureTypes; }

const FeatureTypeTraits& Traits(FeatureType type) { return kFeatureTypes[static_cast<std::size_t>(type)]; }

std::string_view ToString(FeatureType type) { return Traits(type).name; }

std::optional<FeatureType> ParseFeatureType(std::string_view text) {
  for (const FeatureTypeTraits& t : kFeatureTypes)
    if (t.name == text) return t.type;
  return std::nullopt;
}

bool IsHollow(FeatureType type) { return Traits(type).hollow; }

bool IsRoundShape(std::string_view shape) {
  for (std::string_view word : {"cylind", "circular", "disc", "disk", "rod"})
    if (shape.find(word) != std::string_view::npos) return true;
  return false;
}

std::string_view ToString(FeatureRelation relation) {
  switch (relation) {
    case FeatureRelation::kAdjacent: return "adjacent";
    case FeatureRelation::kOverlapping: return "overlapping";
    case FeatureRelation::kInclusive: return "inclusive";
    case FeatureRelation::kEncompassing: return "encompassing";
  }
  return "?";
}

std::string_view FileWord(EntityKind entity) {
  switch (entity) {
    case EntityKind::kPoint: return "center";
    case EntityKind::kAxis:
    case EntityKind::kThread: return "axis";
    case EntityKind::kPlane: return "plane";
  }
  return "?";
}

double Feature::Value(Dimension dimension) const {
  switch (dimension) {
    case Dimension::kInternal: return internal ? 1 : 0;
    case Dimension::kDiameter: return diameter;
    case Dimension::kLength: return length;
    case Dimension::kWidth: return width;
    case Dimension::kDepth: return depth;
    case Dimension::kHeight: return height;
    case Dimension::kPitch: return pitch;
  }
  return 0;
}

double Feature::ProfileSize() const {
  // The largest extent of the profile across the normal axis; for a
  // cylindrical surface, whose normal runs along its axis, the larger of its
  // height and diameter (docs/paper-reproduction.md).
  switch (type) {
    case FeatureType::kCylindricalSurface: return std::max(height, diameter);
    default: return Traits(type).rectangular ? std::max(length, width) : diameter;
  }
}

std::string Feature::DetailKind() const {
  auto it = details.find("kind");
  return it == details.end() ? std::string() : it->second;
}

bool Feature::IsRelatedTo(std::string_view other) const {
  auto in = [&](const std::vector<std::string>& list) {
    return std::find(list.begin(), list.end(), other) != list.end();
  };
  return in(adjacent) || in(overlapping) || in(inclusive) || encompassing == other;
}

std::vector<std::string> Feature::Related() const {
  std::vector<std::string> out;
  auto add = [&](const std::string& feature) {
    if (std::find(out.begin(), out.end(), feature) == out.end()) out.push_back(feature);
  };
  for (const auto& n : adjacent) add(n);
  for (const auto& n : overlapping) add(n);
  for (const auto& n : inclusive) add(n);
  if (!encompassing.empty()) add(encompassing);
  return out;
}

const Feature* Object::FindFeature(std::string_view feature_name) const {
  const int i = FeatureIndex(feature_name);
  return i < 0 ? nullptr : &features[static_cast<std::size_t>(i)];
}

int Object::FeatureIndex(std::string_view feature_name) const {
  for (std::size_t i = 0; i < features.size(); ++i)
    if (features[i].name == feature_name) return static_cast<int>(i);
  return -1;
}

const Object* Workspace::FindObject(std::string_view object_name) const {
  const int i = ObjectIndex(object_name);
  return i < 0 ? nullptr : &objects[static_cast<std::size_t>(i)];
}

int Workspace::ObjectIndex(std::string_view object_name) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].name == object_name) return static_cast<int>(i);
  return -1;
}

bool NearlyEqual(double a, double b, const Tolerances& tolerances) {
  return std::abs(a - b) <= tolerances.nearly_equal * std::max(std::abs(a), std::abs(b));
}

}  // namespace tenon

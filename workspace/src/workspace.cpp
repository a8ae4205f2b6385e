#include "tenon/workspace/workspace.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace tenon {

namespace {
constexpr std::array<std::pair<FeatureType, std::string_view>, 8> kFeatureTypeNames{{
    {FeatureType::kCylindricalHole, "cylindrical-hole"},
    {FeatureType::kRectangularHole, "rectangular-hole"},
    {FeatureType::kThread, "thread"},
    {FeatureType::kRectangularFace, "rectangular-face"},
    {FeatureType::kCircularFace, "circular-face"},
    {FeatureType::kCylindricalSurface, "cylindrical-surface"},
    {FeatureType::kSemiCylindricalDepression, "semi-cylindrical-depression"},
    {FeatureType::kCylindricalShaft, "cylindrical-shaft"},
}};

constexpr std::array<std::pair<Predicate, std::string_view>, 12> kPredicateNames{{
    {Predicate::kOpposed, "opposed"},       {Predicate::kAligned, "aligned"},
    {Predicate::kParallel, "parallel"},     {Predicate::kPerpendicular, "perpendicular"},
    {Predicate::kCoincident, "coincident"}, {Predicate::kColinear, "colinear"},
    {Predicate::kOnLine, "on-line"},        {Predicate::kOnPlane, "on-plane"},
    {Predicate::kCoplanar, "coplanar"},     {Predicate::kAgainst, "against"},
    {Predicate::kEngaged, "engaged"},       {Predicate::kDistance, "distance"},
}};
}  // namespace

std::string_view ToString(FeatureType type) {
  for (const auto& [t, name] : kFeatureTypeNames)
    if (t == type) return name;
  return "?";
}

std::optional<FeatureType> ParseFeatureType(std::string_view text) {
  for (const auto& [t, name] : kFeatureTypeNames)
    if (name == text) return t;
  return std::nullopt;
}

bool IsHollow(FeatureType type) {
  return type == FeatureType::kCylindricalHole || type == FeatureType::kRectangularHole ||
         type == FeatureType::kSemiCylindricalDepression;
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

std::string_view ToString(Operation op) {
  switch (op) {
    case Operation::kFit: return "fit";
    case Operation::kThread: return "thread";
    case Operation::kDoubleInsert: return "double-insert";
  }
  return "?";
}

std::string_view ToString(Entity entity) {
  switch (entity) {
    case Entity::kDefault: return "feature";
    case Entity::kCenter: return "center";
    case Entity::kAxis: return "axis";
    case Entity::kPlane: return "plane";
  }
  return "?";
}

std::string_view ToString(Predicate predicate) {
  for (const auto& [p, name] : kPredicateNames)
    if (p == predicate) return name;
  return "?";
}

std::optional<Predicate> ParsePredicate(std::string_view text) {
  for (const auto& [p, name] : kPredicateNames)
    if (name == text) return p;
  return std::nullopt;
}

double Feature::ProfileSize() const {
  // The largest extent of the profile across the normal axis; for a
  // cylindrical surface, whose normal runs along its axis, the larger of its
  // height and diameter (shared/notes/paper-reproduction.md).
  switch (type) {
    case FeatureType::kRectangularFace:
    case FeatureType::kRectangularHole: return std::max(length, width);
    case FeatureType::kCylindricalSurface: return std::max(height, diameter);
    default: return diameter;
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

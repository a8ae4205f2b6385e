#include "tenon/solver/relation.hpp"

#include <array>
#include <utility>

namespace tenon::solver {
namespace {

constexpr std::array<std::pair<RelationKind, std::string_view>, 12> kNames = {{
    {RelationKind::kOpposed, "opposed"},
    {RelationKind::kAligned, "aligned"},
    {RelationKind::kParallel, "parallel"},
    {RelationKind::kPerpendicular, "perpendicular"},
    {RelationKind::kCoincident, "coincident"},
    {RelationKind::kColinear, "colinear"},
    {RelationKind::kOnLine, "on-line"},
    {RelationKind::kOnPlane, "on-plane"},
    {RelationKind::kCoplanar, "coplanar"},
    {RelationKind::kAgainst, "against"},
    {RelationKind::kEngaged, "engaged"},
    {RelationKind::kDistance, "distance"},
}};

}  // namespace

std::string_view RelationKindName(RelationKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "?";
}

std::optional<RelationKind> RelationKindFromName(std::string_view name) {
  for (const auto& [k, n] : kNames) {
    if (n == name) return k;
  }
  return std::nullopt;
}

}  // namespace tenon::solver

#include "tenon/kinematics/spatial_relation.hpp"

namespace tenon::kinematics {
namespace {

using A = ArgumentKind;
using P = PredicateParameter;

// The table of workspace-format.md's "Relations" section, in enum order.
constexpr std::array<PredicateTraits, 12> kPredicates{{
    {Predicate::kOpposed, "opposed", 2, {A::kAxis, A::kAxis, A::kPoint}, P::kNone},
    {Predicate::kAligned, "aligned", 2, {A::kAxis, A::kAxis, A::kPoint}, P::kNone},
    {Predicate::kParallel, "parallel", 2, {A::kAxis, A::kAxis, A::kPoint}, P::kNone},
    {Predicate::kPerpendicular, "perpendicular", 2, {A::kAxis, A::kAxis, A::kPoint}, P::kNone},
    {Predicate::kCoincident, "coincident", 2, {A::kPoint, A::kPoint, A::kPoint}, P::kNone},
    {Predicate::kColinear, "colinear", 3, {A::kPoint, A::kPoint, A::kAxis}, P::kNone},
    {Predicate::kOnLine, "on-line", 2, {A::kPoint, A::kAxis, A::kPoint}, P::kNone},
    {Predicate::kOnPlane, "on-plane", 2, {A::kAxisOrPoint, A::kPlane, A::kPoint}, P::kOffset},
    {Predicate::kCoplanar, "coplanar", 2, {A::kPlane, A::kPlane, A::kPoint}, P::kOffset},
    {Predicate::kAgainst, "against", 2, {A::kPlane, A::kPlane, A::kPoint}, P::kOffset},
    {Predicate::kEngaged, "engaged", 2, {A::kThread, A::kThread, A::kPoint}, P::kNone},
    {Predicate::kDistance, "distance", 2, {A::kPoint, A::kPoint, A::kPoint}, P::kValue},
}};

constexpr bool InEnumOrder() {
  for (std::size_t i = 0; i < kPredicates.size(); ++i)
    if (static_cast<std::size_t>(kPredicates[i].predicate) != i) return false;
  return true;
}
static_assert(InEnumOrder(), "kPredicates must list the predicates in enum order");

}  // namespace

std::string_view ToString(EntityKind kind) {
  switch (kind) {
    case EntityKind::kPoint: return "point";
    case EntityKind::kAxis: return "axis";
    case EntityKind::kPlane: return "plane";
    case EntityKind::kThread: return "thread";
  }
  return "?";
}

std::span<const PredicateTraits> AllPredicates() { return kPredicates; }

const PredicateTraits& Traits(Predicate predicate) { return kPredicates[static_cast<std::size_t>(predicate)]; }

std::string_view ToString(Predicate predicate) { return Traits(predicate).name; }

std::optional<Predicate> ParsePredicate(std::string_view name) {
  for (const PredicateTraits& t : kPredicates)
    if (t.name == name) return t.predicate;
  return std::nullopt;
}

bool Accepts(ArgumentKind argument, EntityKind kind) {
  // Any entity has a point; an axis may be given as a thread; a plane is
  // never taken for an axis: mixing them is a mistake.
  switch (argument) {
    case ArgumentKind::kPoint: return true;
    case ArgumentKind::kAxis: return kind == EntityKind::kAxis || kind == EntityKind::kThread;
    case ArgumentKind::kPlane: return kind == EntityKind::kPlane;
    case ArgumentKind::kAxisOrPoint:
      return kind == EntityKind::kAxis || kind == EntityKind::kThread || kind == EntityKind::kPoint;
    case ArgumentKind::kThread: return kind == EntityKind::kThread;
  }
  return false;
}

std::string_view ToString(ArgumentKind argument) {
  switch (argument) {
    case ArgumentKind::kPoint: return "a point";
    case ArgumentKind::kAxis: return "an axis";
    case ArgumentKind::kPlane: return "a plane";
    case ArgumentKind::kAxisOrPoint: return "an axis or a point";
    case ArgumentKind::kThread: return "a thread";
  }
  return "?";
}

}  // namespace tenon::kinematics

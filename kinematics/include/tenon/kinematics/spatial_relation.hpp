#pragma once
// The vocabulary of spatial relations (Table 2 of the paper and the ones the
// reorientation commands need): one enum of predicates, one of entity kinds,
// and one traits table that says what each predicate takes. The workspace
// loader, the solver and the commands all read this table.

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace tenon::kinematics {

/// What a relation's argument is: a point, an oriented line, an oriented
/// plane, or a thread (an axis with a band of some width running back from
/// its point).
enum class EntityKind { kPoint, kAxis, kPlane, kThread };

/// "point", "axis", "plane", "thread": the word of messages.
std::string_view ToString(EntityKind kind);

/// The spatial-relation predicates.
enum class Predicate {
  kOpposed,        ///< axis, axis: lines coincide, directions opposite
  kAligned,        ///< axis, axis: lines coincide, directions equal
  kParallel,       ///< axis, axis: directions equal or opposite
  kPerpendicular,  ///< axis, axis: directions at 90 degrees
  kCoincident,     ///< point, point: the points are equal
  kColinear,       ///< point, point, axis: both points lie on the line
  kOnLine,         ///< point, axis: the point lies on the line
  kOnPlane,        ///< axis or point, plane: it lies in the plane (at `offset`)
  kCoplanar,       ///< plane, plane: planes coincide (at `offset`), normals equal
  kAgainst,        ///< plane, plane: planes coincide (at `offset`), normals opposite
  kEngaged,        ///< thread, thread: axes opposed and the bands overlap along the axis
  kDistance,       ///< point, point: the points are `value` apart
};

/// What a predicate accepts at one argument position.
enum class ArgumentKind {
  kPoint,        ///< any entity, taken as its point
  kAxis,         ///< an axis (a thread counts)
  kPlane,        ///< a plane
  kAxisOrPoint,  ///< an axis (a thread counts) or a bare point
  kThread,       ///< a thread
};

/// The number a predicate carries besides its arguments.
enum class PredicateParameter {
  kNone,
  kOffset,  ///< optional signed distance of the first entity from the second plane, along its normal
  kValue,   ///< required distance >= 0
};

/// One row of the predicate table.
struct PredicateTraits {
  Predicate predicate;
  std::string_view name;  ///< the workspace format's spelling: "opposed", "on-line", ...
  int arity;              ///< 2, or 3 for colinear
  std::array<ArgumentKind, 3> arguments;  ///< the first `arity` are used
  PredicateParameter parameter;
};

/// Every predicate, in the order of the enum (and of the format's table).
std::span<const PredicateTraits> AllPredicates();
/// The row of `predicate`.
const PredicateTraits& Traits(Predicate predicate);
/// The workspace format's spelling of `predicate`.
std::string_view ToString(Predicate predicate);
/// The predicate spelled `name`, or nothing.
std::optional<Predicate> ParsePredicate(std::string_view name);
/// Whether an entity of kind `kind` may stand where `argument` is expected.
bool Accepts(ArgumentKind argument, EntityKind kind);
/// "a point", "an axis", "a plane", "an axis or a point", "a thread".
std::string_view ToString(ArgumentKind argument);

}  // namespace tenon::kinematics

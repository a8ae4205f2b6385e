#pragma once
// Spatial relations between entities: the predicates of `tenon solve`.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tenon/solver/entity.hpp"

namespace tenon::solver {

/// The predicates of the workspace format ("Relations: for tenon solve").
enum class RelationKind {
  kOpposed,        ///< axis, axis: lines coincide, directions opposite
  kAligned,        ///< axis, axis: lines coincide, directions equal
  kParallel,       ///< axis, axis: directions equal or opposite
  kPerpendicular,  ///< axis, axis: directions at 90 degrees
  kCoincident,     ///< point, point: the points are equal
  kColinear,       ///< point, point, axis: both points lie on the line
  kOnLine,         ///< point, axis: the point lies on the line
  kOnPlane,        ///< point or axis, plane: it lies in the plane (at `offset`)
  kCoplanar,       ///< plane, plane: planes coincide (at `offset`), normals equal
  kAgainst,        ///< plane, plane: planes coincide (at `offset`), normals opposite
  kEngaged,        ///< thread, thread: axes opposed and the bands overlap along the axis
  kDistance,       ///< point, point: the points are `value` apart
};

/// The workspace-format spelling of a predicate: "opposed", "on-line", ...
std::string_view RelationKindName(RelationKind kind);

/// The predicate spelled `name` in the workspace format, or nothing if unknown.
std::optional<RelationKind> RelationKindFromName(std::string_view name);

/// One spatial relation to satisfy.
struct Relation {
  /// The predicate.
  RelationKind kind = RelationKind::kCoincident;
  /// The arguments in the order of the workspace format (three for colinear,
  /// two otherwise). A thread is accepted where an axis is expected, and any
  /// entity's point where a point is expected.
  std::vector<Entity> arguments;
  /// For against, coplanar, on-plane: signed distance (length unit) of the
  /// first entity from the second plane, along that plane's normal. Default 0.
  std::optional<double> offset;
  /// For distance (required, >= 0): the distance between the points.
  std::optional<double> value;
  /// Name used in messages, e.g. "against: [peg.collar, block.top]". When
  /// empty, `Problem::AddRelation` fills in "relation #INDEX (PREDICATE)".
  std::string label;
};

}  // namespace tenon::solver

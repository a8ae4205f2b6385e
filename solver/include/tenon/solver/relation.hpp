#pragma once
// Spatial relations between entities: the predicates of `tenon solve`.

#include <optional>
#include <string>
#include <vector>

#include "tenon/kinematics/spatial_relation.hpp"
#include "tenon/solver/entity.hpp"

namespace tenon::solver {

/// The predicates of the workspace format, from the one table of
/// tenon/kinematics/spatial_relation.hpp.
using kinematics::Predicate;

/// One spatial relation to satisfy.
struct Relation {
  /// The predicate.
  Predicate kind = Predicate::kCoincident;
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

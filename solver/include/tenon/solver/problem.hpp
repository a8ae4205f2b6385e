#pragma once
// The input of the solver: bodies with starting poses and relations.

#include <string>
#include <string_view>
#include <vector>

#include "tenon/kinematics/spatial.hpp"
#include "tenon/solver/relation.hpp"

namespace tenon::solver {

/// A rigid body whose pose is solved for, unless it is fixed.
struct Body {
  /// Unique, non-empty name (the workspace object name).
  std::string name;
  /// Starting guess (or, when fixed, the pose): body coordinates to world.
  kinematics::Pose world_T_body = kinematics::Pose::Identity();
  /// When true the solver never moves the body.
  bool fixed = false;
};

/// Bodies and relations, checked as they are added. Indices are 0-based and
/// given in insertion order; relation indices are those reported in `Summary`.
class Problem {
 public:
  /// Adds a body and returns its index. Throws `InvalidArgument` if the name is
  /// empty or already used, or the pose is not finite and rigid (rotation
  /// orthonormal within 1e-6, determinant +1).
  int AddBody(std::string name, const kinematics::Pose& world_T_body, bool fixed = false);

  /// Adds a relation and returns its index. Directions are normalised. Throws
  /// `InvalidArgument`, naming the relation's label, on: a wrong argument count
  /// or kind, an unknown body, a non-finite number, a zero direction, a
  /// non-positive thread width, all arguments on one body (or a colinear point
  /// on the axis's own body), an offset on a predicate that takes none, a
  /// missing/negative/non-finite value for distance or a value on another predicate.
  int AddRelation(Relation relation);

  /// The bodies, in insertion order.
  const std::vector<Body>& bodies() const { return bodies_; }
  /// The relations, in insertion order, as normalised by `AddRelation`.
  const std::vector<Relation>& relations() const { return relations_; }
  /// Index of the body called `name`, or -1.
  int FindBody(std::string_view name) const;

 private:
  std::vector<Body> bodies_;
  std::vector<Relation> relations_;
};

}  // namespace tenon::solver

#pragma once
// The workspace's spatial relations (named features of named objects) as a
// solver problem over the objects' poses: the one translation from the file
// format's relations to tenon_solver, used by `tenon solve` and by each
// step's placement (section 4.7).

#include <string>
#include <vector>

#include "tenon/solver/problem.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::assembly {

class RelationCompiler {
 public:
  /// The workspace must outlive the compiler.
  explicit RelationCompiler(const Workspace& workspace) : workspace_(&workspace), body_of_(workspace.objects.size(), -1) {}

  /// The body of object `object` (an index into Workspace::objects), added at
  /// `world_T_object` the first time it is asked for.
  int Body(int object, const kinematics::Pose& world_T_object, bool fixed);
  /// The body of `object` at its workspace pose and `fixed` flag.
  int Body(int object);
  /// Adds `relation` to the problem; every object it names needs a body
  /// (added on demand at its workspace pose). `label` names it in messages.
  /// Throws InvalidInput, located at the relation, when the solver refuses it.
  void Add(const Relation& relation, std::string label);

  solver::Problem& problem() { return problem_; }
  /// The body of each object, -1 where it has none.
  const std::vector<int>& bodies() const { return body_of_; }

 private:
  const Workspace* workspace_;
  solver::Problem problem_;
  std::vector<int> body_of_;
};

}  // namespace tenon::assembly

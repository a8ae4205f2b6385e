#pragma once
// The planner's object database: the workspace as the planner knows it.
// Hidden features exist in the world but enter the database only when the
// simulated sensor reveals them (section 4.5, distinguishing features).

#include <string>
#include <vector>

#include "tenon/planner/goal_network.hpp"
#include "tenon/workspace.hpp"

namespace tenon::planner {

class Database {
 public:
  /// Starts with every feature not marked `hidden`. The workspace must
  /// outlive the database.
  explicit Database(const Workspace& workspace);

  const Workspace& workspace() const { return *workspace_; }
  const Object& object(int index) const;
  const Feature& feature(FeatureId id) const;
  /// `part-b.b1`.
  std::string Name(FeatureId id) const;

  /// Whether the planner knows of the feature.
  bool Known(FeatureId id) const;
  /// The known features of an object, in file order.
  std::vector<FeatureId> KnownFeatures(int object) const;
  /// The known features related to `id` in the feature graph.
  std::vector<FeatureId> Related(FeatureId id) const;
  bool AreRelated(FeatureId a, FeatureId b) const;

  /// The simulated sensor: inspects an object and brings its hidden features
  /// into the database. Returns those newly revealed, in file order.
  std::vector<FeatureId> Sense(int object);

 private:
  const Workspace* workspace_;
  std::vector<std::vector<bool>> known_;
};

}  // namespace tenon::planner

#pragma once
// The planner's object database: the workspace as the planner knows it.
// Hidden features exist in the world but enter the database only when the
// simulated sensor reveals them (section 4.5, distinguishing features).

#include <string>
#include <vector>

#include "tenon/planner/goal_network.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::planner {

class Database {
 public:
  /// Starts with every feature not marked `hidden`. The workspace must
  /// outlive the database.
  explicit Database(const Workspace& workspace);

  const Workspace& workspace() const { return *workspace_; }
  const Object& object(int index) const { return workspace_->objects[static_cast<std::size_t>(index)]; }
  const Feature& feature(FeatureId id) const {
    return object(id.object).features[static_cast<std::size_t>(id.feature)];
  }
  /// `part-b.b1`.
  std::string Name(FeatureId id) const;

  /// Whether the planner knows of the feature.
  bool Known(FeatureId id) const {
    return known_[static_cast<std::size_t>(id.object)][static_cast<std::size_t>(id.feature)];
  }
  /// The known features of an object, in file order.
  std::vector<FeatureId> KnownFeatures(int object) const;
  /// The known features related to `id` in the feature graph.
  std::vector<FeatureId> Related(FeatureId id) const;
  bool AreRelated(FeatureId a, FeatureId b) const;

  /// The simulated sensor: inspects an object and brings its hidden features
  /// into the database. Returns those newly revealed, in file order.
  std::vector<FeatureId> Sense(int object);

  /// Colours of the known features of an object (indexed by feature; -1 for
  /// unknown ones): two features share a colour when they are of one type and
  /// dimensions and bear the same relations to features that are themselves
  /// alike, the symmetry of section 4.5. Computed once per state of the
  /// database.
  const std::vector<int>& SymmetryColours(int object) const;

 private:
  const Workspace* workspace_;
  std::vector<std::vector<bool>> known_;
  mutable std::vector<std::vector<int>> colours_;  ///< empty: not computed since the last Sense
};

}  // namespace tenon::planner

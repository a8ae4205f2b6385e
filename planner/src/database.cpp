#include "tenon/planner/database.hpp"

#include <algorithm>
#include <cassert>

#include "tenon/planner/questions.hpp"

namespace tenon::planner {

std::string ToString(AnswerSource source) {
  switch (source) {
    case AnswerSource::kGeometry: return "geometry";
    case AnswerSource::kUser: return "user";
    case AnswerSource::kDefault: return "default";
  }
  return "?";
}

Database::Database(const Workspace& workspace) : workspace_(&workspace) {
  for (const Object& o : workspace.objects) {
    std::vector<bool> known;
    for (const Feature& f : o.features) known.push_back(!f.hidden);
    known_.push_back(std::move(known));
  }
}

const Object& Database::object(int index) const {
  return workspace_->objects[static_cast<std::size_t>(index)];
}

const Feature& Database::feature(FeatureId id) const {
  return object(id.object).features[static_cast<std::size_t>(id.feature)];
}

std::string Database::Name(FeatureId id) const {
  return object(id.object).name + "." + feature(id).name;
}

bool Database::Known(FeatureId id) const {
  return known_[static_cast<std::size_t>(id.object)][static_cast<std::size_t>(id.feature)];
}

std::vector<FeatureId> Database::KnownFeatures(int object_index) const {
  std::vector<FeatureId> out;
  const auto& known = known_[static_cast<std::size_t>(object_index)];
  for (std::size_t i = 0; i < known.size(); ++i)
    if (known[i]) out.push_back({object_index, static_cast<int>(i)});
  return out;
}

std::vector<FeatureId> Database::Related(FeatureId id) const {
  std::vector<FeatureId> out;
  const Object& o = object(id.object);
  for (const std::string& name : feature(id).Related()) {
    const FeatureId other{id.object, o.FeatureIndex(name)};
    assert(other.feature >= 0);
    if (Known(other)) out.push_back(other);
  }
  return out;
}

bool Database::AreRelated(FeatureId a, FeatureId b) const {
  if (a.object != b.object || a == b || !Known(a) || !Known(b)) return false;
  return feature(a).IsRelatedTo(feature(b).name);
}

std::vector<FeatureId> Database::Sense(int object_index) {
  std::vector<FeatureId> revealed;
  auto& known = known_[static_cast<std::size_t>(object_index)];
  for (std::size_t i = 0; i < known.size(); ++i) {
    if (!known[i]) {
      known[i] = true;
      revealed.push_back({object_index, static_cast<int>(i)});
    }
  }
  return revealed;
}

std::vector<int> GoalNetwork::Candidates(int t) const {
  const GoalNode& goal = nodes[static_cast<std::size_t>(object_goals[static_cast<std::size_t>(t)])];
  std::vector<int> out = goal.subgoals;
  out.insert(out.end(), goal.choice_points.begin(), goal.choice_points.end());
  std::sort(out.begin(), out.end(), [&](int a, int b) {
    return nodes[static_cast<std::size_t>(a)].enumeration_index < nodes[static_cast<std::size_t>(b)].enumeration_index;
  });
  return out;
}

}  // namespace tenon::planner

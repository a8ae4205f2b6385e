#include "tenon/planner/database.hpp"

#include <algorithm>
#include <cassert>
#include <map>
#include <tuple>

#include "tenon/planner/questions.hpp"

namespace tenon::planner {

namespace {

/// Colours the known features of an object so that two features share a
/// colour when they are of one type and dimensions and bear the same
/// relations to features that are themselves alike (section 4.5): colour
/// refinement until the partition is stable. Indexed by feature; -1 for a
/// feature the database does not know.
std::vector<int> ComputeColours(const Database& db, int object) {
  const Object& o = db.object(object);
  const std::vector<FeatureId> features = db.KnownFeatures(object);
  std::vector<int> colour(o.features.size(), -1);
  std::size_t classes = 0;
  {
    using Key = std::tuple<int, double, double, double, double, double, double, bool, std::string>;
    std::map<Key, int> ids;
    for (FeatureId f : features) {
      const Feature& x = db.feature(f);
      const Key key{static_cast<int>(x.type), x.diameter, x.depth, x.length, x.width, x.height, x.pitch, x.internal, x.DetailKind()};
      colour[static_cast<std::size_t>(f.feature)] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
    }
    classes = ids.size();
  }
  // Neighbours by index, once.
  std::vector<std::vector<std::pair<int, int>>> neighbours(o.features.size());
  for (FeatureId f : features) {
    const Feature& x = db.feature(f);
    auto add = [&](const std::vector<std::string>& names, int relation) {
      for (const std::string& n : names) {
        const int g = o.FeatureIndex(n);
        if (db.Known({object, g})) neighbours[static_cast<std::size_t>(f.feature)].emplace_back(relation, g);
      }
    };
    add(x.adjacent, 1);
    add(x.overlapping, 2);
    add(x.inclusive, 3);
    if (!x.encompassing.empty()) add({x.encompassing}, 4);
  }
  for (std::size_t round = 0; round < features.size(); ++round) {
    std::map<std::vector<int>, int> ids;
    std::vector<int> next(colour.size(), -1);
    for (FeatureId f : features) {
      const auto i = static_cast<std::size_t>(f.feature);
      std::vector<int> key;
      key.reserve(1 + neighbours[i].size());
      for (auto [relation, g] : neighbours[i]) key.push_back(relation * 1'000'000 + colour[static_cast<std::size_t>(g)]);
      std::sort(key.begin(), key.end());
      key.insert(key.begin(), colour[i]);
      next[i] = ids.emplace(std::move(key), static_cast<int>(ids.size())).first->second;
    }
    colour = std::move(next);
    if (ids.size() == classes) break;
    classes = ids.size();
  }
  return colour;
}

}  // namespace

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

std::string Database::Name(FeatureId id) const {
  return object(id.object).name + "." + feature(id).name;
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

const std::vector<int>& Database::SymmetryColours(int object_index) const {
  if (colours_.empty()) colours_.resize(known_.size());
  auto& c = colours_[static_cast<std::size_t>(object_index)];
  if (c.empty()) c = ComputeColours(*this, object_index);
  return c;
}

std::vector<FeatureId> Database::Sense(int object_index) {
  colours_.clear();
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
  const ObjectGoal& goal = Goal(t);
  std::vector<int> out = goal.subgoals.ToVector();
  out.insert(out.end(), goal.choice_points.begin(), goal.choice_points.end());
  std::sort(out.begin(), out.end(), [&](int a, int b) {
    return nodes[static_cast<std::size_t>(a)].enumeration_index < nodes[static_cast<std::size_t>(b)].enumeration_index;
  });
  return out;
}

}  // namespace tenon::planner

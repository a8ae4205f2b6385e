// The feature graph of an object (section 3.2.1 of the paper): symmetric
// and inverse relations completed, contradictions and unknown names
// reported.

#include <algorithm>

#include "loader_internal.hpp"

namespace tenon::loader {

void CompleteGraph(Object& object, const std::set<std::string>& rejected, Values& values) {
  // The loader completes symmetric relations (adjacent, overlapping) and the
  // inverse pair inclusive/encompassing, and rejects what cannot hold.
  auto index = [&](const std::string& n) { return object.FeatureIndex(n); };
  auto add_unique = [](std::vector<std::string>& list, const std::string& n) {
    if (std::find(list.begin(), list.end(), n) == list.end()) list.push_back(n);
  };
  const std::size_t count = object.features.size();
  std::vector<std::vector<std::string>> adjacent(count), overlapping(count), inclusive(count);
  std::vector<std::string> encompassing(count);
  std::vector<SourceLocation> encompassing_from(count);
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    const Feature& f = object.features[i];
    const std::string what = "feature " + object.name + "." + f.name;
    auto check = [&](const std::string& other, const char* relation) {
      if (other == f.name) {
        values.Error(f.location, what + ": a feature cannot be " + std::string(relation) + " to itself");
        return -1;
      }
      const int j = index(other);
      // A feature already reported as bad is not reported again as unknown.
      if (j < 0 && !rejected.count(other))
        values.Error(f.location, what + ": `" + std::string(relation) + "` names `" + other +
                              "`, which is no feature of " + object.name);
      return j;
    };
    for (const auto& o : f.adjacent)
      if (int j = check(o, "adjacent"); j >= 0) {
        add_unique(adjacent[i], o);
        add_unique(adjacent[static_cast<std::size_t>(j)], f.name);
      } else ok = false;
    for (const auto& o : f.overlapping)
      if (int j = check(o, "overlapping"); j >= 0) {
        add_unique(overlapping[i], o);
        add_unique(overlapping[static_cast<std::size_t>(j)], f.name);
      } else ok = false;
    auto set_encompassing = [&](std::size_t inner, const std::string& outer, const SourceLocation& from) {
      if (!encompassing[inner].empty() && encompassing[inner] != outer) {
        values.Error(from, "feature " + object.name + "." + object.features[inner].name +
                        " cannot lie inside both " + encompassing[inner] + " and " + outer);
        ok = false;
        return;
      }
      encompassing[inner] = outer;
      encompassing_from[inner] = from;
    };
    for (const auto& o : f.inclusive)
      if (int j = check(o, "inclusive"); j >= 0) {
        add_unique(inclusive[i], o);
        set_encompassing(static_cast<std::size_t>(j), f.name, f.location);
      } else ok = false;
    if (!f.encompassing.empty()) {
      if (int j = check(f.encompassing, "encompassing"); j >= 0) {
        set_encompassing(i, f.encompassing, f.location);
        add_unique(inclusive[static_cast<std::size_t>(j)], f.name);
      } else ok = false;
    }
  }
  if (!ok) return;
  // Containment must not loop: a feature cannot lie inside itself.
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t steps = 0;
    std::string at = encompassing[i];
    while (!at.empty() && steps <= count) {
      if (at == object.features[i].name) {
        values.Error(encompassing_from[i], "feature " + object.name + "." + object.features[i].name +
                                        " lies inside itself through `inclusive`/`encompassing`");
        return;
      }
      at = encompassing[static_cast<std::size_t>(index(at))];
      ++steps;
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    object.features[i].adjacent = adjacent[i];
    object.features[i].overlapping = overlapping[i];
    object.features[i].inclusive = inclusive[i];
    object.features[i].encompassing = encompassing[i];
  }
}

}  // namespace tenon::loader

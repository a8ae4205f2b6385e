#include "tenon/workspace/check.hpp"

#include <cmath>
#include <string>

#include "tenon/workspace/operation.hpp"

namespace tenon {

std::vector<Diagnostic> CheckWorkspace(const Workspace& ws) {
  std::vector<Diagnostic> problems;
  auto fail = [&](const SourceLocation& where, std::string message) { problems.push_back({where, std::move(message)}); };
  const std::size_t operations = AllOperations().size();
  for (const Object& o : ws.objects) {
    for (const Feature& f : o.features) {
      auto what = [&] { return "feature " + o.name + "." + f.name; };
      if (!f.center.allFinite()) fail(f.location, what() + ": the center is not finite");
      if (!f.normal.allFinite() || std::abs(f.normal.norm() - 1.0) > 1e-6)
        fail(f.location, what() + ": the normal is not a finite unit vector");
      const FeatureTypeTraits& t = Traits(f.type);
      for (int i = 0; i < t.dimension_count; ++i) {
        const Dimension d = t.dimensions[static_cast<std::size_t>(i)];
        if (d == Dimension::kInternal) continue;
        const double v = f.Value(d);
        if (!std::isfinite(v) || v <= 0)
          fail(f.location, what() + ": a " + std::string(t.name) + " needs a finite `" + std::string(ToString(d)) +
                               "` > 0, found " + std::to_string(v));
      }
      auto known = [&](const std::string& name, const char* relation) {
        if (!o.FindFeature(name)) fail(f.location, what() + ": " + relation + " names `" + name + "`, which is no feature of " + o.name);
      };
      for (const std::string& n : f.adjacent) known(n, "adjacent");
      for (const std::string& n : f.overlapping) known(n, "overlapping");
      for (const std::string& n : f.inclusive) known(n, "inclusive");
      if (!f.encompassing.empty()) known(f.encompassing, "encompassing");
    }
  }
  for (std::size_t i = 0; i < ws.tasks.size(); ++i) {
    const Task& t = ws.tasks[i];
    auto what = [&] { return "task " + std::to_string(i) + " (`" + t.text + "`)"; };
    if (static_cast<std::size_t>(t.operation) >= operations)
      fail(t.location, what() + ": operation id " + std::to_string(static_cast<int>(t.operation)) + " is not registered");
    for (const std::string* name : {&t.first, &t.second})
      if (!ws.FindObject(*name)) fail(t.location, what() + ": no object named `" + *name + "`");
    if (t.first == t.second) fail(t.location, what() + ": an object cannot mate with itself");
  }
  const int n = static_cast<int>(ws.tasks.size());
  for (const auto& [before, after] : ws.order)
    if (before < 0 || before >= n || after < 0 || after >= n || before == after)
      fail({}, "order: (" + std::to_string(before) + ", " + std::to_string(after) + ") needs two different task indices 0.." +
                   std::to_string(n - 1));
  for (std::size_t i = 0; i < ws.relations.size(); ++i) {
    const Relation& r = ws.relations[i];
    auto what = [&] { return "relation " + std::to_string(i) + " (" + std::string(ToString(r.predicate)) + ")"; };
    if (static_cast<int>(r.args.size()) != kinematics::Traits(r.predicate).arity)
      fail(r.location, what() + ": takes " + std::to_string(kinematics::Traits(r.predicate).arity) + " arguments, found " +
                           std::to_string(r.args.size()));
    for (const EntityRef& a : r.args) {
      const Object* o = ws.FindObject(a.object);
      if (!o) fail(r.location, what() + ": no object named `" + a.object + "`");
      else if (!o->FindFeature(a.feature)) fail(r.location, what() + ": object " + a.object + " has no feature `" + a.feature + "`");
    }
  }
  return problems;
}

}  // namespace tenon

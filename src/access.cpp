// `tenon access`: plan, execute the first N steps of the plan on the solid
// model of the subassembly, and say whether a feature is still accessible.

#include <nlohmann/json.hpp>

#include <iostream>

#include "commands.hpp"
#include "tenon/workspace/loader.hpp"

namespace tenon::cli {

int Access(const Options& options) {
  const Workspace ws = LoadWorkspace(options.file);
  const auto dot = options.feature.find('.');
  const Object* object = dot == std::string::npos ? nullptr : ws.FindObject(options.feature.substr(0, dot));
  const int feature_index = object ? object->FeatureIndex(options.feature.substr(dot + 1)) : -1;
  if (feature_index < 0)
    throw InvalidInput(SourceLocation{}, "--feature " + options.feature + ": no such feature (expected OBJECT.FEATURE)");
  if (options.after > static_cast<int>(ws.tasks.size()))
    throw InvalidInput(SourceLocation{}, "--after " + std::to_string(options.after) + ": the workspace has only " +
                                             std::to_string(ws.tasks.size()) + " tasks");
  const assembly::GeometricModel model(ws);
  const planner::PlanResult plan = RunPlanner(ws, options, &model);
  if (plan.status != planner::PlanStatus::kPlanned) {
    std::cerr << planner::ToString(plan.status) << ": " << plan.explanation << "\n";
    return ExitStatus(plan.status);
  }
  assembly::AssemblyState state = model.Initial();
  for (int k = 0; k < options.after; ++k) {
    const int t = plan.sequence[static_cast<std::size_t>(k)] - 1;
    const auto& goal = plan.goals[static_cast<std::size_t>(t)];
    const int node = plan.network.nodes[static_cast<std::size_t>(t)].subgoals.front();
    model.Execute(state, t, node, goal.mating);
  }
  const FeatureId id{ws.ObjectIndex(object->name), feature_index};
  const assembly::Accessibility a = model.Check(state, id);
  if (a.status == assembly::Accessibility::Status::kUndecided) {
    std::cerr << "undecided: " << a.reason << "\n";
    return 3;
  }
  const bool accessible = a.status == assembly::Accessibility::Status::kAccessible;
  if (options.json) {
    nlohmann::ordered_json out = {{"accessible", accessible}, {"blocked_by", a.blocked_by}};
    // The feature graph of the subassembly that holds the feature.
    const assembly::SubassemblyGraph g = model.FeatureGraph(state, id.object);
    nlohmann::ordered_json relations = nlohmann::ordered_json::array();
    for (const auto& e : g.edges)
      relations.push_back({ToString(e.relation), g.names[static_cast<std::size_t>(e.a)], g.names[static_cast<std::size_t>(e.b)]});
    out["subassembly"] = {{"parts", g.parts}, {"features", g.names}, {"relations", relations}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << options.feature << (accessible ? " is accessible" : " is not accessible") << " after " << options.after
              << (options.after == 1 ? " step" : " steps") << " of the plan";
    if (!accessible) {
      std::cout << "; blocked by";
      for (const auto& b : a.blocked_by) std::cout << " " << b;
    }
    std::cout << "\n";
  }
  return 0;
}

}  // namespace tenon::cli

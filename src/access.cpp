// `tenon access`: plan, execute the first N steps of the plan on the solid
// model of the subassembly, and say whether a feature is still accessible.

#include <nlohmann/json.hpp>

#include <iostream>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "warnings.hpp"
#include "tenon/core/text.hpp"
#include "tenon/workspace/loader.hpp"
#include "tenon/workspace/task_language.hpp"

namespace tenon::cli {

namespace {

using Json = nlohmann::ordered_json;

/// The feature named by --feature OBJECT.FEATURE, names matched as tasks
/// match them. Throws InvalidInput naming what is wrong.
FeatureId ResolveFeature(const Workspace& ws, const std::string& text) {
  std::string why;
  const std::optional<FeatureId> id = FeatureNamed(ws, text, &why);
  if (!id) throw InvalidInput(SourceLocation{}, "--feature " + text + ": " + why);
  return *id;
}

/// The answer when there is no verdict: the plan failed, or the check could
/// not decide. With --json, one document on stdout; the reason on stderr.
int NoVerdict(const Options& options, const std::string& status, const std::string& explanation,
              const std::vector<std::string>& trace, int exit_status) {
  if (options.json) {
    Json out = {{"status", status}, {"accessible", nullptr}, {"blocked_by", Json::array()}, {"explanation", explanation}};
    if (options.trace) out["trace"] = trace;
    AddWarnings(out);
    std::cout << out.dump(2) << "\n";
  } else if (options.trace) {
    for (const auto& line : trace) std::cout << line << "\n";
  }
  std::cerr << status << ": " << explanation << "\n";
  return exit_status;
}

}  // namespace

int Access(const Options& options) {
  const Workspace ws = LoadInput(options);
  const FeatureId id = ResolveFeature(ws, options.feature);
  const std::string feature_name = ws.objects[static_cast<std::size_t>(id.object)].name + "." +
                                   ws.objects[static_cast<std::size_t>(id.object)].features[static_cast<std::size_t>(id.feature)].name;
  if (options.after > static_cast<int>(ws.tasks.size()))
    throw InvalidInput(SourceLocation{}, "--after " + std::to_string(options.after) + ": the workspace has only " +
                                             std::to_string(ws.tasks.size()) + " tasks");
  // The model executes the steps and checks the feature in any case;
  // --geometry off only keeps it from answering the planner's questions.
  const assembly::GeometricModel model(ws);
  const planner::PlanResult plan = RunPlanner(ws, options, options.geometry ? &model : nullptr);
  if (plan.status != planner::PlanStatus::kPlanned)
    return NoVerdict(options, std::string(planner::ToString(plan.status)), plan.explanation, plan.trace,
                     ExitStatus(plan.status));
  const assembly::AssemblyState state = pipeline::StateAfter(model, plan, options.after);
  const geometry::AccessResult a = model.Check(state, id);
  if (a.status == geometry::AccessStatus::kUndecided)
    return NoVerdict(options, "undecided", a.reason, plan.trace, 3);
  const bool accessible = a.status == geometry::AccessStatus::kAccessible;
  Diagnose(options, feature_name + (accessible ? " accessible" : " not accessible") + " at " +
                        std::to_string(static_cast<long>(ElapsedMs())) + " ms");
  if (options.json) {
    Json out = {{"status", "answered"}, {"accessible", accessible}, {"blocked_by", a.blocked_by}};
    // The feature graph of the subassembly that holds the feature.
    const assembly::SubassemblyGraph g = model.FeatureGraph(state, id.object);
    Json relations = Json::array();
    for (const auto& e : g.edges)
      relations.push_back({ToString(e.relation), g.names[static_cast<std::size_t>(e.a)], g.names[static_cast<std::size_t>(e.b)]});
    out["subassembly"] = {{"parts", g.parts}, {"features", g.names}, {"relations", relations}};
    if (options.trace) out["trace"] = plan.trace;
    AddWarnings(out);
    std::cout << out.dump(2) << "\n";
  } else {
    if (options.trace) {
      for (const auto& line : plan.trace) std::cout << line << "\n";
      std::cout << "\n";
    }
    std::cout << feature_name << (accessible ? " is accessible" : " is not accessible") << " after " << options.after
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

// `tenon path FILE --step N`: the robot's motion for one step of the plan
// alone (docs/cli.md, docs/motion.md); and the path's JSON and text that
// `tenon plan --commands` attaches to each step.

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "format.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/motion/motion.hpp"
#include "tenon/motion/path_json.hpp"

namespace tenon::cli {

int Path(const Options& options) {
  const Workspace ws = LoadInput(options);
  const std::optional<motion::RobotModel> robot = motion::MakeRobot(ws);
  if (!robot)
    throw InvalidInput(SourceLocation{ws.file, 0, 0}, "tenon path: the workspace has no robot arm (`robot: {arm: ...}`)");
  std::optional<assembly::GeometricModel> model;
  if (options.geometry) model.emplace(ws);
  // The plan without the robot's check: this step is planned alone.
  Options plain = options;
  plain.robot_paths = false;
  const planner::PlanResult result = RunPlanner(ws, plain, model ? &*model : nullptr);
  if (result.status != planner::PlanStatus::kPlanned) {
    std::cerr << planner::ToString(result.status) << ": " << result.explanation << "\n";
    if (options.json) std::cout << nlohmann::ordered_json{{"status", planner::ToString(result.status)}, {"explanation", result.explanation}}.dump(2) << "\n";
    return ExitStatus(result.status);
  }
  const commands::Refinement refined = commands::Refine(ws, result);
  if (options.step < 1 || options.step > static_cast<int>(result.sequence.size()))
    throw InvalidInput(SourceLocation{ws.file, 0, 0}, "tenon path: --step " + std::to_string(options.step) +
                                                          ": the plan has " + std::to_string(result.sequence.size()) +
                                                          (result.sequence.size() == 1 ? " step" : " steps"));
  if (static_cast<int>(refined.steps.size()) < options.step) {
    std::cerr << "infeasible: " << refined.reason << "\n";
    if (options.json) std::cout << nlohmann::ordered_json{{"status", "infeasible"}, {"explanation", refined.reason}}.dump(2) << "\n";
    return 1;
  }
  const std::vector<motion::StepScene> scenes = motion::StepScenes(ws, refined.steps);
  const motion::StepScene& scene = scenes[static_cast<std::size_t>(options.step - 1)];
  const motion::StepPath path = motion::PlanStep(ws, *robot, scene);
  Diagnose(options, "path of step " + std::to_string(options.step) + ": " + std::to_string(path.iterations) +
                        " iterations at " + std::to_string(static_cast<long>(ElapsedMs())) + " ms");
  if (options.json) {
    nlohmann::ordered_json out = {{"status", path.ok ? "found" : "infeasible"},
                                  {"step", options.step},
                                  {"task", scene.task + 1},
                                  {"instruction", ws.tasks[static_cast<std::size_t>(scene.task)].text}};
    nlohmann::ordered_json p = nlohmann::ordered_json::parse(motion::PathJson(ws, path));
    for (auto it = p.begin(); it != p.end(); ++it) out[it.key()] = it.value();
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "step " << options.step << " (task " << scene.task + 1 << ": "
              << ws.tasks[static_cast<std::size_t>(scene.task)].text << ")\n"
              << motion::PathText(ws, path);
  }
  if (!path.ok) {
    std::cerr << "infeasible: " << path.reason << "\n";
    return 1;
  }
  return 0;
}

}  // namespace tenon::cli

#include "tenon/pipeline/pipeline.hpp"

#include <memory>

#include "tenon/commands/validator.hpp"
#include "tenon/motion/validator.hpp"

namespace tenon::pipeline {

Outcome Run(const Workspace& workspace, const Options& options) {
  planner::PlanOptions plan_options = options.plan;
  // Questions go to the solid model first, then to the fallback.
  planner::ChainAnswerer answerers;
  planner::ChainValidator validators;
  std::optional<assembly::GeometryAnswerer> by_geometry;
  std::optional<assembly::GeometryValidator> geometry_check;
  if (options.model) {
    by_geometry.emplace(*options.model);
    geometry_check.emplace(*options.model);
    answerers.Add(&*by_geometry);
    validators.Add(&*geometry_check);
  }
  if (options.fallback) answerers.Add(options.fallback);
  // A step with no feasible grasp or insertion turns the plan down too, and
  // the search tries other choices.
  std::unique_ptr<commands::CommandsValidator> by_commands;
  if (options.commands) {
    by_commands = std::make_unique<commands::CommandsValidator>(workspace, options.commands_options);
    validators.Add(by_commands.get());
  }
  // With an arm: every step's grasp reached and its path planned (docs/motion.md).
  const std::optional<motion::RobotModel> robot =
      options.robot_paths ? motion::MakeRobot(workspace) : std::nullopt;
  std::unique_ptr<motion::PathValidator> by_robot;
  if (robot) {
    by_robot = std::make_unique<motion::PathValidator>(workspace, *robot);
    validators.Add(by_robot.get());
  }
  plan_options.validator = validators.empty() ? nullptr : &validators;
  plan_options.answerer = &answerers;

  Outcome out;
  // A path blocked by a part a later task moves is an order-dependent
  // nogood: the planner's search itself moves that task earlier.
  out.plan = planner::Plan(workspace, plan_options);
  if (out.plan.status != planner::PlanStatus::kPlanned) return out;
  if (by_robot) out.paths = by_robot->PathsOf(out.plan);
  if (options.commands) out.refinement = commands::Refine(workspace, out.plan, options.commands_options);
  return out;
}

assembly::AssemblyState StateAfter(const assembly::GeometricModel& model, const planner::PlanResult& plan, int steps) {
  assembly::AssemblyState state = model.Initial();
  for (int k = 0; k < steps; ++k) {
    const int t = plan.sequence[static_cast<std::size_t>(k)];
    model.Execute(state, t, plan.network.Goal(t).subgoals.front(), plan.goals[static_cast<std::size_t>(t)].mating);
  }
  return state;
}

std::optional<planner::SearchStrategy> SearchStrategyNamed(std::string_view name) {
  if (name == "fast") return planner::SearchStrategy::kConflictDirected;
  if (name == "chronological") return planner::SearchStrategy::kChronological;
  return std::nullopt;
}

}  // namespace tenon::pipeline

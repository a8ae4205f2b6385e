#pragma once
// The planning pipeline: a workspace's plan with the engines that answer the
// planner's questions and turn down its plans, then the plan refined to robot
// commands. The command (`tenon plan`, `access`, `view`, `bench`) and the
// Python module both plan through `Run`, so they give the same answers.

#include <optional>
#include <string_view>
#include <vector>

#include "tenon/assembly/geometric_model.hpp"
#include "tenon/commands/refine.hpp"
#include "tenon/motion/motion.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::pipeline {

struct Options {
  /// The search's own options (trace, strategy, step limit). Its `answerer`
  /// and `validator` are ignored: `Run` sets them from the fields below.
  planner::PlanOptions plan;
  /// The solid model: when set, it answers accessibility questions and turns
  /// down steps whose features are blocked or whose parts interfere.
  const assembly::GeometricModel* model = nullptr;
  /// Asked what the solid model does not answer (the user, or a fixed answer).
  planner::Answerer* fallback = nullptr;
  /// Turn down plans with a step that has no feasible grasp or insertion, and
  /// refine the plan to commands.
  bool commands = false;
  commands::Options commands_options;
  /// With a robot arm in the workspace: every step's grasp reached and its
  /// path planned; a path blocked by a part that a later task moves makes the
  /// planner put that task earlier.
  bool robot_paths = true;
};

struct Outcome {
  planner::PlanResult plan;
  /// One path a step when the workspace has an arm and the plan succeeded.
  std::vector<motion::StepPath> paths;
  /// The commands, when `Options::commands` and the plan succeeded.
  std::optional<commands::Refinement> refinement;
};

Outcome Run(const Workspace& workspace, const Options& options);

/// The solid model's state after the first `steps` steps of a planned
/// `plan`, each executed with the features the plan chose: what `tenon
/// access --after` and the Python module's `access` check a feature
/// against. `steps` is at most the plan's length (the caller checks it
/// against the workspace's tasks).
assembly::AssemblyState StateAfter(const assembly::GeometricModel& model, const planner::PlanResult& plan, int steps);

/// The search strategy a user names: "fast" (conflict-directed, the default)
/// or "chronological" (the paper's backtracking); none for another name. The
/// command line and the Python module read `--search` / `search=` with it.
std::optional<planner::SearchStrategy> SearchStrategyNamed(std::string_view name);


}  // namespace tenon::pipeline

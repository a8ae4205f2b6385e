#pragma once
// The robot's check of a tentative plan (the planner's PlanValidator): each
// step refined to its commands, its grasp reached and its path planned; the
// first step without one is a nogood naming the parts that block it.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tenon/motion/motion.hpp"
#include "tenon/planner/planner.hpp"

namespace tenon::motion {

/// Rejects a plan whose step has no reachable grasp or no path. The nogood
/// holds the step's choice and the choices of the earlier steps that put
/// a blocking part where it is; when a blocking part is one a later task
/// moves away, `Suggestion` names the precedence that would clear the way.
class PathValidator : public planner::PlanValidator {
 public:
  PathValidator(const Workspace& workspace, const RobotModel& robot, const PathOptions& options = {});
  std::optional<planner::Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                       const planner::GoalNetwork& network) override;

  /// (before, after), 0-based tasks: the first precedence a rejection
  /// suggested since `ClearSuggestion`, if any.
  std::optional<std::pair<int, int>> Suggestion() const { return suggestion_; }
  void ClearSuggestion() { suggestion_.reset(); }
  /// The paths of the last plan checked, in its execution order (up to the
  /// step that failed).
  const std::vector<StepPath>& Paths() const { return paths_; }
  /// The paths of a planned plan's steps, in execution order (those the
  /// checks found, else planned now).
  std::vector<StepPath> PathsOf(const planner::PlanResult& plan);

 private:
  const Workspace& workspace_;
  RobotModel robot_;
  PathOptions options_;
  std::optional<std::pair<int, int>> suggestion_;
  std::vector<StepPath> paths_;
  /// Per plan prefix (its tasks and their mating pairs in order), the step's path.
  std::map<std::vector<int>, StepPath> cache_;
};

/// Plans with `options` (whose validator chain must hold `validator`); when
/// the plan is rejected because a part a later task moves blocks an earlier
/// step, plans again with that task first (an added `order` precedence), as
/// long as the file's order constraints allow it. `planned` receives the
/// workspace the result was planned on (the added precedences in `order`).
planner::PlanResult PlanWithReordering(const Workspace& workspace, const planner::PlanOptions& options,
                                       PathValidator& validator, Workspace* planned = nullptr);

/// The refinement of `plan` on `workspace` with each step's path (the
/// commands' steps, then the paths in the same order). `ok` false with the
/// reason when a step has no path.
struct PlannedMotions {
  bool ok = false;
  std::string reason;
  std::vector<StepPath> paths;
};
PlannedMotions PlanMotions(const Workspace& workspace, const RobotModel& robot, const std::vector<commands::Step>& steps,
                           const PathOptions& options = {});

}  // namespace tenon::motion

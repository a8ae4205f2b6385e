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
/// moves away, its `precede` holds (that task, the step's task): the
/// planner then searches the orders with that task first.
class PathValidator : public planner::PlanValidator {
 public:
  PathValidator(const Workspace& workspace, const RobotModel& robot, const PathOptions& options = {});
  std::optional<planner::Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                       const planner::GoalNetwork& network) override;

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
  std::vector<StepPath> paths_;
  /// Per plan prefix (its tasks and their mating pairs in order), the step's path.
  std::map<std::vector<int>, StepPath> cache_;
};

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

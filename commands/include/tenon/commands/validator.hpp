#pragma once
// The commands as the planner's business (issue 10 item 6): a plan whose step
// has no feasible grasp or insertion is turned down like a plan with an
// inaccessible feature, and the search tries other feature choices.

#include <optional>
#include <vector>

#include "tenon/commands/refine.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::commands {

/// Refines each plan the search finds (Refine) and returns, for the first
/// step without a feasible grasp or insertion, a nogood: that step's choice
/// with the choices of the earlier steps that joined the parts on either
/// side of it (they decide what is carried, what is left to grasp and where
/// the other parts stand). The reason names the goal, the step and what failed.
class CommandsValidator : public planner::PlanValidator {
 public:
  explicit CommandsValidator(const Workspace& workspace, Options options = {})
      : workspace_(workspace), options_(options), solids_(workspace) {
    if (!options_.solids) options_.solids = &solids_;
  }
  CommandsValidator(const CommandsValidator&) = delete;  // options_ points at solids_
  CommandsValidator& operator=(const CommandsValidator&) = delete;
  std::optional<planner::Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                       const planner::GoalNetwork& network) override;
  /// Plans checked so far.
  int checked() const { return checked_; }

 private:
  const Workspace& workspace_;
  Options options_;
  Solids solids_;
  int checked_ = 0;
};

}  // namespace tenon::commands

#pragma once
// The planner's prose (private to the planner): the trace in the manner of
// the paper's Appendix D, written from the search's events and from the
// pipeline's stages. Every sentence of the trace, except those the
// heuristics write about themselves (rulebase.hpp), is built here.

#include <string>
#include <vector>

#include "events.hpp"
#include "refine.hpp"
#include "tenon/planner/database.hpp"
#include "tenon/planner/goal_network.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/planner/rulebase.hpp"
#include "tenon/workspace/task_language.hpp"

namespace tenon::planner {

/// The instruction as written in outputs: the task's text, and with its
/// pinned features where it has any (`fit refill.rear into barrel.bore`).
inline std::string TaskText(const Task& task) {
  return task.first_feature.empty() && task.second_feature.empty() ? task.text : InstructionText(task);
}

/// `(fit part-b in part-a)`: the paper's text of an object-level goal.
std::string GoalDescription(const Task& task);

class Presenter : public EventSink {
 public:
  Presenter(const Workspace& ws, const Database& db, const GoalNetwork& net, Trace& trace)
      : ws_(ws), db_(db), net_(net), trace_(trace) {}

  bool enabled() const override { return trace_.enabled(); }
  void Emit(const SearchEvent& event) override;

  /// "Program Input": the goals and the ordering constraints.
  void Goals(const std::vector<std::vector<int>>& preceding);
  /// The candidates that pass the operation constraints, per goal, with
  /// how many pairings there were.
  void Candidates(const std::vector<std::size_t>& possibilities, const std::vector<std::vector<Remark>>& remarks);
  /// Header of a stage: "Application of Heuristic Rules", ...
  void Stage(const std::string& title);
  /// The make-guess rule chose `node` for the goal of task `task`.
  void Guess(int task, int node);
  /// The feature-level plan: the choice of each task, in task order, and
  /// the candidates it tied with.
  void TentativePlan(const std::vector<GoalChoice>& goals);
  /// What the search did, in words.
  void Statistics(const SearchStats& stats);
  /// The end without a plan: "No plan: ..." or "Undecided: ...".
  void NoPlan(bool infeasible, const std::string& explanation);

 private:
  /// A feature-level node's text (made here: the network does not hold it).
  std::string Description(int node) const { return Describe(net_.nodes[static_cast<std::size_t>(node)], db_); }
  const std::string& GoalText(int task) const { return net_.Goal(task).description; }

  const Workspace& ws_;
  const Database& db_;
  const GoalNetwork& net_;
  Trace& trace_;
};

}  // namespace tenon::planner

// The planner's prose in the manner of the paper's Appendix D: the search's
// events and the pipeline's stages as trace lines.

#include "presenter.hpp"

#include "number_text.hpp"

namespace tenon::planner {

namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::string GoalDescription(const Task& task) {
  auto operand = [](const std::string& object, const std::string& feature) {
    return feature.empty() ? object : object + "." + feature;
  };
  return "(" + std::string(ToString(task.operation)) + " " + operand(task.first, task.first_feature) + " " +
         std::string(Spec(task.operation).DescriptionJoiner()) + " " + operand(task.second, task.second_feature) + ")";
}

void Presenter::Emit(const SearchEvent& e) {
  using Kind = SearchEvent::Kind;
  switch (e.kind) {
    case Kind::kSearchBegins:
      trace_.Line(e.other == 0 ? std::string("Constraint Analysis")
                               : "Constraint Analysis, again, without the " +
                                     (e.other == 1 ? std::string("combination") : std::to_string(e.other) + " combinations") +
                                     " of choices the geometric model rejected");
      return;
    case Kind::kCurrentChoice: {
      const GoalNode& current = net_.nodes[static_cast<std::size_t>(e.node)];
      std::string pre;
      for (const MatingPair& p : current.mating) pre += " (ACCESSIBLE " + db_.Name(p.second) + ")";
      for (const MatingPair& p : current.mating) pre += " (ACCESSIBLE " + db_.Name(p.first) + ")";
      trace_.Line("Object Level Goal: " + GoalText(current.task) + ".");
      trace_.Line("  Feature Level Subgoal: " + Describe(current, db_) + ".");
      trace_.Line("  Accessibility preconditions:" + pre);
      return;
    }
    case Kind::kPropagated:
      trace_.Line("The accessibility condition (ACCESSIBLE " + db_.Name(e.feature) +
                  ") is propagated forward from goal " + Description(e.other) +
                  " and gets added to the set of postconditions of goal " +
                  GoalText(net_.nodes[static_cast<std::size_t>(e.node)].task) + ".");
      return;
    case Kind::kCheckPostconditions:
      trace_.Line("The planner checks to see if the execution of " + Description(e.node) +
                  " will violate any of the postconditions associated with " +
                  GoalText(net_.nodes[static_cast<std::size_t>(e.node)].task) + ".");
      return;
    case Kind::kOccupied:
      trace_.Line("Reasoning about the geometry of the features indicates that feature " + db_.Name(e.feature) +
                  (e.consumed ? " will be eliminated" : " will be occupied") + " by executing the subgoal " +
                  Description(e.node) + ".");
      return;
    case Kind::kInaccessible:
      trace_.Line("Feature " + db_.Name(e.feature) + " will not be accessible after " + Description(e.node) + ".");
      return;
    case Kind::kUnanswered:
      trace_.Line("Nobody can say whether feature " + db_.Name(e.feature) + " will be accessible after " +
                  Description(e.node) + ".");
      return;
    case Kind::kQuestionAnswered:
      trace_.Line("Question: " + e.text + " Answer: " + (e.accessible ? "yes" : "no") + " (by " + ToString(e.by) +
                  ")");
      return;
    case Kind::kAlternativeChosen:
      trace_.Line("An alternative feature subgoal " + Description(e.node) + " is chosen for the object level goal " +
                  GoalText(e.task) +
                  (e.by_geometry ? " to avoid the combination of choices the geometric model rejected."
                                 : " to avoid the earlier conflict that arose from the constraint propagation."));
      return;
    case Kind::kNogoodCompleted:
      trace_.Line("Feature level subgoal " + Description(e.node) +
                  " is set aside: with the choices already made it repeats the plan the geometric model rejected (" +
                  e.text + ").");
      return;
    case Kind::kNewChoice:
      trace_.Line("After the geometric model's rejection, the object level goal " + GoalText(e.task) + " takes " +
                  Description(e.node) + " instead of " + Description(e.other) + ".");
      return;
    case Kind::kPlanRejected:
      trace_.Line("The geometric model rejects the tentative plan: " + e.text);
      return;
    // The steps of the search itself are data for a reader of the events;
    // Appendix D has no sentence for them.
    case Kind::kQuestionUnanswered:
    case Kind::kCandidateTried:
    case Kind::kCandidateConflict:
    case Kind::kCandidateAccepted:
    case Kind::kBacktrack:
    case Kind::kGoalExhausted:
    case Kind::kPlanChosen:
      return;
  }
}

void Presenter::Goals(const std::vector<std::vector<int>>& preceding) {
  trace_.Line("Program Input");
  trace_.Line("List of Goals");
  for (std::size_t t = 0; t < ws_.tasks.size(); ++t)
    trace_.Line("  " + std::to_string(t + 1) + " : " + Upper(GoalText(static_cast<int>(t))));
  trace_.Line("Ordering Constraints");
  for (std::size_t t = 0; t < preceding.size(); ++t)
    for (int p : preceding[t])
      trace_.Line("  Goal " + std::to_string(p + 1) + " precedes Goal " + std::to_string(t + 1) + ".");
}

void Presenter::Candidates(const std::vector<std::size_t>& possibilities,
                           const std::vector<std::vector<Remark>>& remarks) {
  if (!trace_.enabled()) return;
  trace_.Line("Initial selection of feature level subgoals completed");
  trace_.Line("After applying the constraints associated with the operations the feature level subgoals "
              "for each object level goal along with its confidence rate are:");
  for (std::size_t t = 0; t < ws_.tasks.size(); ++t) {
    const ObjectGoal& goal = net_.Goal(static_cast<int>(t));
    trace_.Line("Object Level Goal: " + goal.description + ". (" + std::to_string(goal.subgoals.size()) + " of " +
                std::to_string(possibilities[t]) + " pairings pass the operation constraints)");
    for (int s : goal.subgoals) trace_.Line("  " + Description(s) + "  " + Num(net_.nodes[static_cast<std::size_t>(s)].confidence));
    for (const Remark& r : remarks[t])
      trace_.Line(std::string(r.rejected ? "  Rejected by " : "  Admitted by ") + r.rule + ": " + r.description + ": " + r.text);
  }
}

void Presenter::Stage(const std::string& title) { trace_.Line(title); }

void Presenter::Guess(int task, int node) {
  if (!trace_.enabled()) return;
  trace_.Line("Based on the confidence rates associated with feature level subgoals " + Description(node) +
              " has been chosen as the most promising option for goal " + GoalText(task));
}

void Presenter::TentativePlan(const std::vector<GoalChoice>& goals) {
  if (!trace_.enabled()) return;
  trace_.Line("Tentative Plan at the Feature Level");
  for (const GoalChoice& g : goals) {
    trace_.Line("Object Level Goal: " + GoalText(g.task) + ".");
    trace_.Line("  Feature Level Subgoal: " + g.description + ".");
    if (g.tied_nodes.empty()) continue;
    std::string others;
    for (std::size_t i = 0; i < g.tied_nodes.size(); ++i)
      others += (i == 0 ? "" : i + 1 == g.tied_nodes.size() ? " and " : ", ") + Description(g.tied_nodes[i]);
    trace_.Line("  Tied at confidence " + Num(g.confidence) + " with " + others +
                ": no rule prefers the choice to " + (g.tied_nodes.size() == 1 ? "it" : "them") + ".");
  }
}

std::string SearchStatisticsText(const SearchStats& s) {
  auto count = [](long n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::string text = count(s.steps, "candidate", "candidates") + " tried, " +
                     count(s.retries, "passed over for a conflict", "passed over for conflicts") + ", " +
                     count(s.backtracks, "abandoned after being chosen", "abandoned after being chosen") + ", " +
                     count(s.conflicts, "conflicting pair of choices", "conflicting pairs of choices") + " found";
  if (s.rejected_plans > 0) text += ", " + count(s.rejected_plans, "plan", "plans") + " rejected by the geometric model";
  return text + ", " + count(s.orders_tried, "execution order", "execution orders") + " tried";
}

void Presenter::Statistics(const SearchStats& stats) {
  if (!trace_.enabled()) return;
  trace_.Line("Search: " + SearchStatisticsText(stats) + ".");
}

void Presenter::NoPlan(bool infeasible, const std::string& explanation) {
  trace_.Line(std::string(infeasible ? "No plan: " : "Undecided: ") + explanation);
}

}  // namespace tenon::planner

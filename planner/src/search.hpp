#pragma once
// The search over the goals' choice points (private to the planner).

#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "events.hpp"
#include "tenon/planner/database.hpp"
#include "tenon/planner/planner.hpp"

namespace tenon::planner {

/// Answers already given, so that no question is asked twice: keyed by the
/// feature-level subgoal executed and the feature asked about.
struct QuestionCache {
  std::map<std::pair<int, FeatureId>, std::optional<Answer>> answers;
};

struct SearchOutcome {
  PlanStatus status = PlanStatus::kUndecided;
  std::string explanation;
  std::vector<int> order;   ///< execution order, 0-based tasks
  std::vector<int> choice;  ///< chosen feature-level node per task
  std::vector<std::vector<Condition>> postconditions;  ///< per task, for the choice
  SearchStats stats;
  std::vector<QuestionRecord> questions;
  std::vector<Attempt> attempts;
  std::vector<std::string> trace_lines;
  std::vector<Nogood> nogoods;  ///< what the validator found for this order
  bool order_dependent = false;   ///< a conflict came from an accessibility answer
  bool budget_exhausted = false;
};

/// Two confidences closer than this are the same (a tie).
inline constexpr double kSameConfidence = 1e-12;

/// Candidates best first: highest confidence, then the last enumerated.
void SortByPreference(const GoalNetwork& network, std::vector<int>& nodes);

/// Searches for one feature-level subgoal per task, consistent under the
/// execution order `order`, none completing one of `nogoods`. What it does
/// is reported to `events`; `first_round`: the first search in this order
/// (the current choices are said then).
SearchOutcome RunSearch(const Workspace& ws, const Database& db, const GoalNetwork& network,
                        const std::vector<int>& order, const PlanOptions& options, EventSink& events,
                        QuestionCache& cache, const std::vector<Nogood>& nogoods = {}, bool first_round = true);

}  // namespace tenon::planner

#pragma once
// The strategic planner (section 4 of the paper): refines each object-level
// goal to the features that mate, under the operation constraints, the
// heuristics and accessibility propagation, and searches for a consistent set
// of choices and an execution order.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tenon/planner/goal_network.hpp"
#include "tenon/planner/questions.hpp"
#include "tenon/planner/rulebase.hpp"
#include "tenon/workspace/workspace.hpp"

namespace tenon::planner {

enum class SearchStrategy {
  /// Conflict-directed backjumping with forward checking of occupied
  /// features, a record of every conflict, and a matching test between goals
  /// and the features they may use. Complete.
  kConflictDirected,
  /// The paper's chronological backtracking through choice points, kept for
  /// reference and comparison. Complete but exponential.
  kChronological,
};

/// A combination of feature-level choices that cannot all hold, found by a
/// check the rules cannot make (the geometry of the subassembly): the search
/// never tries it again.
struct Nogood {
  std::vector<std::pair<int, int>> choices;  ///< (0-based task, feature-level node)
  std::string reason;                        ///< names the goals, features and parts
  /// An order-dependent conflict: (before, after), 0-based tasks. The
  /// rejected plan did `after` first, and the validator expects the conflict
  /// to go away with `before` done first (e.g. a path blocked by a part that
  /// task `before` moves away). When no plan holds in the orders searched,
  /// the search tries again in the orders with that precedence added (see
  /// PlanResult::added_order), as long as the `order` constraints stay
  /// acyclic; `choices` still hold for the order they were found in.
  std::vector<std::pair<int, int>> precede;
  /// Whether the conflict holds in every execution order: the validator
  /// found it from nothing that another order could change (see
  /// assembly::GeometryValidator: two parts that no other task can move
  /// before the step, meeting at the pose the step's mating gives). The
  /// search keeps such a nogood when it goes on to another order; every
  /// other nogood holds for the order it was found in and is dropped there.
  bool every_order = false;
  /// The parts the check named as the cause, by name: a path's obstacles
  /// ("table" for the table), a feature's blockers, the parts that
  /// interfere. Empty when it named none.
  std::vector<std::string> parts;
};

/// Checks a complete plan, step by step, against something outside the rules
/// (see planner/geometry). Returns the first combination of choices that
/// fails, or nothing when the plan holds.
class PlanValidator {
 public:
  virtual ~PlanValidator() = default;
  /// `order`: execution order of 0-based tasks; `choice`: the chosen
  /// feature-level node of each task.
  virtual std::optional<Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                                      const GoalNetwork& network) = 0;
};

/// Runs validators in turn (the solid model first, then grasps and paths);
/// the first that rejects the plan answers.
class ChainValidator : public PlanValidator {
 public:
  void Add(PlanValidator* validator) { chain_.push_back(validator); }
  bool empty() const { return chain_.empty(); }
  std::optional<Nogood> Check(const std::vector<int>& order, const std::vector<int>& choice,
                              const GoalNetwork& network) override {
    for (PlanValidator* v : chain_)
      if (auto nogood = v->Check(order, choice, network)) return nogood;
    return std::nullopt;
  }

 private:
  std::vector<PlanValidator*> chain_;
};

struct PlanOptions {
  SearchStrategy search = SearchStrategy::kConflictDirected;
  /// Candidates tried before the search gives up (status undecided).
  long max_steps = 5'000'000;
  /// Execution orders tried when `order` leaves a choice.
  int max_orders = 64;
  /// Who answers the questions the rules cannot decide; nullptr: nobody.
  Answerer* answerer = nullptr;
  bool trace = false;
  /// The rules; nullptr: Rulebase::Default().
  const Rulebase* rulebase = nullptr;
  /// Checks each plan found; what it rejects becomes a nogood and the search
  /// goes on. nullptr: the rules alone decide.
  PlanValidator* validator = nullptr;
  /// Plans rejected by the validator before the planner gives up (undecided).
  int max_validation_rounds = 200;
};

enum class PlanStatus { kPlanned, kInfeasible, kUndecided };
std::string ToString(PlanStatus status);

/// The feature-level choice for one task.
struct GoalChoice {
  int task = 0;  ///< index into Workspace::tasks (0-based)
  std::string instruction;
  Operation operation = Operation::kFit;
  std::vector<MatingPair> mating;
  std::vector<std::pair<std::string, std::string>> mating_names;  ///< `part-b.b1`
  std::string description;  ///< paper-style
  double confidence = 0;
  int alternatives = 0;     ///< other candidates kept as choice points
  OperatorStructure op;
  /// The other candidates of the goal whose confidence equals the chosen
  /// one's (the planner took the chosen one by its rule for ties: the last
  /// enumerated), best first: their feature-level nodes and their mating
  /// pairs' names. Empty when there is no tie.
  std::vector<int> tied_nodes;
  std::vector<std::vector<std::pair<std::string, std::string>>> tied_with;
};

struct QuestionRecord {
  std::string text;
  bool accessible = false;
  AnswerSource by = AnswerSource::kDefault;
};

/// One candidate considered by the search, in the order considered.
struct Attempt {
  int task = 0;  ///< index into Workspace::tasks (0-based)
  std::string description;
  bool accepted = false;   ///< it held against the goals already chosen
  std::string conflict;    ///< otherwise: the feature it clashed over, `part-h.h5`
};

struct SearchStats {
  long steps = 0;        ///< candidates tried
  long backtracks = 0;   ///< candidates abandoned after being chosen
  long retries = 0;      ///< candidates passed over for a conflict before one held
  int rejected_plans = 0;  ///< plans the validator turned down
  long conflicts = 0;    ///< distinct conflicting pairs recorded
  int orders_tried = 0;
};

/// The statistics in words: `3 candidates tried, 0 passed over for
/// conflicts, ..., 1 execution order tried`.
std::string SearchStatisticsText(const SearchStats& stats);

/// Why a precedence was added (PlanResult::added_order): the nogood that
/// asked for it.
struct AddedOrderReason {
  int goal = 0;  ///< the goal whose step was rejected (0-based task)
  /// Its features, as `part.feature` (first operand's, second's).
  std::vector<std::pair<std::string, std::string>> mating;
  std::vector<std::string> obstacles;  ///< the parts named in the way (Nogood::parts)
  std::string reason;                  ///< the nogood's reason
};

struct PlanResult {
  PlanStatus status = PlanStatus::kUndecided;
  std::vector<int> sequence;       ///< execution order, indices into Workspace::tasks (0-based)
  std::vector<GoalChoice> goals;   ///< in task order; empty unless planned
  std::vector<QuestionRecord> questions;
  std::vector<std::string> trace;
  /// Why there is no plan, or what is undecided, in terms of goals and features.
  std::string explanation;
  SearchStats stats;
  /// Candidates tried by the search that found the answer (the order that
  /// was chosen), in the order tried.
  std::vector<Attempt> attempts;
  /// What the validator found, in the order found.
  std::vector<Nogood> nogoods;
  /// Precedences (before, after) the search added to the execution order
  /// from the validator's order-dependent nogoods (Nogood::precede), in the
  /// order added; empty when the file's order held.
  std::vector<std::pair<int, int>> added_order;
  /// Why each of added_order was added, in the same order.
  std::vector<AddedOrderReason> added_order_reasons;
  GoalNetwork network;
};

/// Plans the tasks of a workspace. Never throws on an impossible or
/// undecidable task set: that is the status. A workspace that fails
/// `CheckWorkspace` (one built in C++ with an unknown object, say) raises
/// tenon::InvalidInput naming every problem.
PlanResult Plan(const Workspace& workspace, const PlanOptions& options = {});

}  // namespace tenon::planner

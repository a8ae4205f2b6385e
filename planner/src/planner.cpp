// The strategic planner: refinement of object-level goals to feature-level
// subgoals (sections 4.2-4.5), then the search over choice points with
// accessibility propagation (section 4.6) in both directions and a record of
// every conflict (section 6).

#include "tenon/planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "number_text.hpp"
#include "tenon/workspace/check.hpp"
#include "pair_views.hpp"
#include "search.hpp"

namespace tenon::planner {

std::string ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kPlanned: return "planned";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kUndecided: return "undecided";
  }
  return "?";
}

namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string GoalDescription(const Task& task) {
  return "(" + std::string(ToString(task.operation)) + " " + task.first + " " +
         std::string(Spec(task.operation).DescriptionJoiner()) + " " + task.second + ")";
}

class Refiner {
 public:
  Refiner(const Workspace& ws, const Rulebase& rules, Database& db, GoalNetwork& net, Trace& trace)
      : ws_(ws), rules_(rules), db_(db), net_(net), trace_(trace) {}

  /// Builds the object-level goals and their feature-level subgoals. Returns
  /// an explanation when some goal has no candidate at all.
  std::string Refine(const std::vector<std::vector<int>>& preceding);

 private:
  void Enumerate(int t);
  /// Calls `visit` on every pairing of the task's features, in the
  /// enumeration order of the traces; returns how many there were.
  template <typename Visit>
  std::size_t Pairings(const Task& task, Visit visit) const;

  const Workspace& ws_;
  const Rulebase& rules_;
  Database& db_;
  GoalNetwork& net_;
  Trace& trace_;
  std::vector<std::size_t> possibilities_;
  std::vector<std::size_t> rejected_;
};

template <typename Visit>
std::size_t Refiner::Pairings(const Task& task, Visit visit) const {
  const int a = ws_.ObjectIndex(task.first), b = ws_.ObjectIndex(task.second);
  const std::vector<FeatureId> fa = db_.KnownFeatures(a), fb = db_.KnownFeatures(b);
  std::vector<MatingPair> m;
  std::size_t count = 0;
  if (Spec(task.operation).Pairs() == 1) {
    // The moving part's features outer, the receiver's inner, in file order.
    m.resize(1);
    for (FeatureId x : fa)
      for (FeatureId y : fb) {
        m[0] = {x, y};
        visit(m);
        ++count;
      }
    return count;
  }
  // Receiver pairs outer; for each insertion pair (a1, a2), first a1->b1,
  // a2->b2, then a2->b1, a1->b2.
  m.resize(2);
  for (std::size_t i = 0; i < fb.size(); ++i)
    for (std::size_t j = i + 1; j < fb.size(); ++j)
      for (std::size_t k = 0; k < fa.size(); ++k)
        for (std::size_t l = k + 1; l < fa.size(); ++l) {
          m[0] = {fa[k], fb[i]};
          m[1] = {fa[l], fb[j]};
          visit(m);
          m[0] = {fa[l], fb[i]};
          m[1] = {fa[k], fb[j]};
          visit(m);
          count += 2;
        }
  return count;
}

void Refiner::Enumerate(int t) {
  const Task& task = ws_.tasks[static_cast<std::size_t>(t)];
  const int goal = net_.object_goals[static_cast<std::size_t>(t)];
  std::vector<int> accepted;
  possibilities_[static_cast<std::size_t>(t)] = Pairings(task, [&](const std::vector<MatingPair>& mating) {
    if (!rules_.Admits(task.operation, mating, db_, ws_.tolerances)) return;
    GoalNode& node = net_.nodes.emplace_back();
    node.level = GoalNode::Level::kFeature;
    node.node_type = mating.size() > 1 ? GoalNode::NodeType::kAnd : GoalNode::NodeType::kOr;
    node.parent = goal;
    node.mating = mating;
    node.task = t;
    node.op.operation = task.operation;
    node.enumeration_index = static_cast<int>(accepted.size());
    if (Spec(task.operation).Insertion())
      for (const MatingPair& p : mating)
        node.size_difference += db_.feature(p.second).ProfileSize() - db_.feature(p.first).ProfileSize();
    node.rules_applied.emplace_back("operation-constraints");
    accepted.push_back(static_cast<int>(net_.nodes.size()) - 1);
  });
  for (int s : accepted) {
    net_.nodes[static_cast<std::size_t>(s)].confidence = 1.0 / static_cast<double>(accepted.size());
    net_.nodes[static_cast<std::size_t>(s)].description = Describe(net_.nodes[static_cast<std::size_t>(s)], db_);
  }
  net_.nodes[static_cast<std::size_t>(goal)].subgoals = accepted;
  net_.nodes[static_cast<std::size_t>(goal)].rules_applied.emplace_back("operation-constraints");
}

std::string Refiner::Refine(const std::vector<std::vector<int>>& preceding) {
  const std::size_t n = ws_.tasks.size();
  possibilities_.assign(n, 0);
  rejected_.assign(n, 0);
  trace_.Line("Program Input");
  trace_.Line("List of Goals");
  for (std::size_t t = 0; t < n; ++t) {
    GoalNode goal;
    goal.description = GoalDescription(ws_.tasks[t]);
    goal.level = GoalNode::Level::kObject;
    goal.node_type = GoalNode::NodeType::kOr;
    goal.task = static_cast<int>(t);
    goal.op.operation = ws_.tasks[t].operation;
    for (int p : preceding[t]) goal.preceding.push_back(p);
    // The line is written before the goal is moved into the network.
    trace_.Line("  " + std::to_string(t + 1) + " : " + Upper(goal.description));
    net_.nodes.push_back(std::move(goal));
    net_.object_goals.push_back(static_cast<int>(t));
  }
  for (std::size_t t = 0; t < n; ++t)
    for (int p : preceding[t]) net_.nodes[static_cast<std::size_t>(p)].successors.push_back(static_cast<int>(t));
  trace_.Line("Ordering Constraints");
  for (std::size_t t = 0; t < n; ++t)
    for (int p : preceding[t])
      trace_.Line("  Goal " + std::to_string(p + 1) + " precedes Goal " + std::to_string(t + 1) + ".");

  for (std::size_t t = 0; t < n; ++t) Enumerate(static_cast<int>(t));
  trace_.Line("Initial selection of feature level subgoals completed");
  trace_.Line("After applying the constraints associated with the operations the feature level subgoals "
              "for each object level goal along with its confidence rate are:");
  std::string explanation;
  for (std::size_t t = 0; t < n; ++t) {
    const GoalNode& goal = net_.nodes[t];
    trace_.Line("Object Level Goal: " + goal.description + ". (" + std::to_string(goal.subgoals.size()) +
                " of " + std::to_string(possibilities_[t]) + " pairings pass the operation constraints)");
    for (int s : goal.subgoals)
      if (trace_.enabled()) trace_.Line("  " + net_.nodes[static_cast<std::size_t>(s)].description + "  " +
                  Num(net_.nodes[static_cast<std::size_t>(s)].confidence));
    if (!goal.subgoals.empty() || !explanation.empty()) continue;
    // No candidate: say why, from the pairings that came furthest through
    // the rules (reasons are built here only).
    std::vector<std::pair<std::size_t, std::string>> why;
    Pairings(ws_.tasks[t], [&](const std::vector<MatingPair>& mating) {
      std::size_t failed = 0;
      std::string reason;
      if (!rules_.Admits(ws_.tasks[t].operation, mating, db_, ws_.tolerances, &failed, &reason))
        why.emplace_back(failed, reason);
    });
    std::stable_sort(why.begin(), why.end(), [](auto& a, auto& b) { return a.first > b.first; });
    explanation = "goal " + std::to_string(t + 1) + " (" + ws_.tasks[t].text + "): no pair of features of " +
                  ws_.tasks[t].first + " and " + ws_.tasks[t].second + " satisfies the " +
                  Upper(std::string(ToString(ws_.tasks[t].operation))) + " constraints";
    if (why.empty()) {
      explanation += " (one of the parts has too few features)";
    } else {
      explanation += ": ";
      std::set<std::string> shown;
      for (const auto& [depth, text] : why) {
        if (depth != why.front().first || shown.size() >= 4) break;
        if (shown.insert(text).second) explanation += (shown.size() > 1 ? "; " : "") + text;
      }
      const std::size_t more = why.size() - shown.size();
      if (more > 0) explanation += " (and " + std::to_string(more) + " more pairings rejected)";
    }
  }
  return explanation;
}

/// Execution orders consistent with the `order` constraints, list order
/// first, at most `limit`.
std::vector<std::vector<int>> LinearExtensions(std::size_t n, const std::vector<std::vector<int>>& preceding,
                                               int limit, bool& complete) {
  std::vector<std::vector<int>> out;
  std::vector<int> current;
  std::vector<bool> used(n, false);
  complete = true;
  std::function<void()> extend = [&]() {
    if (static_cast<int>(out.size()) >= limit) {
      complete = false;
      return;
    }
    if (current.size() == n) {
      out.push_back(current);
      return;
    }
    for (std::size_t t = 0; t < n; ++t) {
      if (used[t]) continue;
      bool ready = std::all_of(preceding[t].begin(), preceding[t].end(),
                               [&](int p) { return used[static_cast<std::size_t>(p)]; });
      if (!ready) continue;
      used[t] = true;
      current.push_back(static_cast<int>(t));
      extend();
      current.pop_back();
      used[t] = false;
      if (!complete) return;
    }
  };
  extend();
  return out;
}

}  // namespace

PlanResult Plan(const Workspace& ws, const PlanOptions& options) {
  // A workspace built in C++ has not been through the loader's checks.
  if (std::vector<Diagnostic> problems = CheckWorkspace(ws); !problems.empty()) throw InvalidInput(std::move(problems));
  static const Rulebase kDefaultRules = Rulebase::Default();
  const Rulebase& rules = options.rulebase ? *options.rulebase : kDefaultRules;
  PlanResult result;
  Trace trace(options.trace);
  Database db(ws);
  GoalNetwork& net = result.network;
  const std::size_t n = ws.tasks.size();

  // Without `order`, the list order is the execution order.
  std::vector<std::vector<int>> preceding(n);
  if (ws.has_order) {
    for (auto [a, b] : ws.order) {
      auto& list = preceding[static_cast<std::size_t>(b)];
      if (std::find(list.begin(), list.end(), a) == list.end()) list.push_back(a);
    }
  } else {
    for (std::size_t t = 1; t < n; ++t) preceding[t].push_back(static_cast<int>(t) - 1);
  }

  Refiner refiner(ws, rules, db, net, trace);
  std::string explanation = refiner.Refine(preceding);
  if (!explanation.empty()) {
    result.status = PlanStatus::kInfeasible;
    result.explanation = explanation;
    trace.Line("No plan: " + explanation);
    result.trace = trace.lines();
    return result;
  }

  trace.Line("Application of Heuristic Rules");
  RuleContext context{db, net, ws.tolerances, trace};
  for (const auto& rule : rules.heuristics())
    for (std::size_t t = 0; t < n; ++t) rule->Apply(net.object_goals[t], context);

  // Operator structures (figure 5), now that the sensor has told what it could.
  for (GoalNode& node : net.nodes) {
    if (node.level != GoalNode::Level::kFeature) continue;
    const OperationSpec& spec = Spec(node.op.operation);
    node.op = spec.Structure(Views(node.mating, db, spec.NeedsSymmetry()));
  }

  trace.Line("Subgoal Selection");
  for (std::size_t t = 0; t < n; ++t) {
    GoalNode& goal = net.nodes[t];
    std::vector<int> order = net.Candidates(static_cast<int>(t));
    SortByPreference(net, order);
    // The make-guess rule: the most promising subgoal is the current choice,
    // the others wait among the choice points, best first.
    goal.rules_applied.emplace_back("make-guess");
    if (goal.subgoals.size() > 1 && trace.enabled())
      trace.Line("Based on the confidence rates associated with feature level subgoals " +
                 net.nodes[static_cast<std::size_t>(order[0])].description +
                 " has been chosen as the most promising option for goal " + goal.description);
    goal.subgoals = {order[0]};
    goal.choice_points.assign(order.begin() + 1, order.end());
  }

  bool complete_orders = true;
  std::vector<std::vector<int>> orders;
  if (ws.has_order) {
    orders = LinearExtensions(n, preceding, std::max(1, options.max_orders), complete_orders);
  } else {
    orders.emplace_back(n);
    std::iota(orders[0].begin(), orders[0].end(), 0);
  }
  SearchOutcome best;
  bool have_best = false;
  QuestionCache cache;
  for (const auto& order : orders) {
    ++result.stats.orders_tried;
    Trace order_trace(options.trace);
    // Search; a plan the validator turns down adds a nogood, and the search
    // goes on without that combination until a plan holds or none is left.
    std::vector<Nogood> nogoods;
    SearchOutcome outcome;
    for (int round = 0;; ++round) {
      outcome = RunSearch(ws, db, net, order, options, order_trace, cache, nogoods);
      if (outcome.status != PlanStatus::kPlanned || !options.validator) break;
      std::optional<Nogood> violation = options.validator->Check(order, outcome.choice, net);
      if (!violation) break;
      ++result.stats.rejected_plans;
      order_trace.Line("The geometric model rejects the tentative plan: " + violation->reason);
      if (violation->choices.empty() || round + 1 >= options.max_validation_rounds) {
        outcome.status = PlanStatus::kUndecided;
        outcome.explanation = "the geometric model rejected " + std::to_string(round + 1) +
                              " plans in a row (the last: " + violation->reason + ")";
        break;
      }
      nogoods.push_back(std::move(*violation));
    }
    outcome.nogoods = nogoods;
    result.stats.steps += outcome.stats.steps;
    result.stats.backtracks += outcome.stats.backtracks;
    result.stats.retries += outcome.stats.retries;
    result.stats.conflicts += outcome.stats.conflicts;
    for (const auto& q : outcome.questions) {
      bool seen = std::any_of(result.questions.begin(), result.questions.end(),
                              [&](const QuestionRecord& r) { return r.text == q.text; });
      if (!seen) result.questions.push_back(q);
    }
    // "Backtracking" in the paper's sense: any choice that had to give way.
    auto effort = [](const SearchOutcome& o) { return o.stats.backtracks + o.stats.retries; };
    const bool better = !have_best ||
                        (outcome.status == PlanStatus::kPlanned && best.status != PlanStatus::kPlanned) ||
                        (outcome.status == PlanStatus::kPlanned && effort(outcome) < effort(best));
    if (better) {
      best = outcome;
      best.trace_lines = order_trace.lines();
      have_best = true;
    }
    // An order that needs no backtracking is the one to take; and an
    // infeasibility that does not depend on the order holds for all orders.
    if (best.status == PlanStatus::kPlanned && effort(best) == 0) break;
    if (outcome.status == PlanStatus::kInfeasible && !outcome.order_dependent) break;
    if (outcome.status == PlanStatus::kUndecided && outcome.budget_exhausted) break;
  }
  for (const auto& line : best.trace_lines) trace.Line(line);

  result.status = best.status;
  result.explanation = best.explanation;
  result.attempts = best.attempts;
  result.nogoods = best.nogoods;
  if (best.status == PlanStatus::kInfeasible && best.order_dependent && !complete_orders) {
    result.status = PlanStatus::kUndecided;
    result.explanation = "no plan was found in the first " + std::to_string(orders.size()) +
                         " execution orders allowed by `order`, and the others were not tried: " +
                         best.explanation;
  }
  if (result.status == PlanStatus::kPlanned) {
    result.sequence = best.order;
    trace.Line("Tentative Plan at the Feature Level");
    for (std::size_t t = 0; t < n; ++t) {
      const int node_index = best.choice[t];
      GoalNode& goal = net.nodes[t];
      const GoalNode& chosen = net.nodes[static_cast<std::size_t>(node_index)];
      std::vector<int> all = net.Candidates(static_cast<int>(t));
      SortByPreference(net, all);
      goal.subgoals = {node_index};
      goal.choice_points.clear();
      for (int c : all)
        if (c != node_index) goal.choice_points.push_back(c);
      goal.preconditions.clear();
      goal.effects.clear();
      for (const MatingPair& p : chosen.mating)
        for (FeatureId f : {p.second, p.first}) goal.preconditions.push_back({Condition::Kind::kAccessible, f, -1});
      for (const MatingPair& p : chosen.mating) {
        const bool consumed = Consumes(chosen.op.operation, p, db, ws.tolerances);
        for (FeatureId f : {p.first, p.second})
          goal.effects.push_back({consumed ? Condition::Kind::kConsumed : Condition::Kind::kOccupied, f, -1});
      }
      goal.postconditions = best.postconditions[t];
      GoalChoice choice;
      choice.task = static_cast<int>(t);
      choice.instruction = ws.tasks[t].text;
      choice.operation = ws.tasks[t].operation;
      choice.mating = chosen.mating;
      for (const MatingPair& p : chosen.mating) choice.mating_names.emplace_back(db.Name(p.first), db.Name(p.second));
      choice.description = chosen.description;
      choice.confidence = chosen.confidence;
      choice.alternatives = static_cast<int>(goal.choice_points.size());
      choice.op = chosen.op;
      result.goals.push_back(choice);
      trace.Line("Object Level Goal: " + goal.description + ".");
      trace.Line("  Feature Level Subgoal: " + chosen.description + ".");
    }
  } else {
    trace.Line(std::string(result.status == PlanStatus::kInfeasible ? "No plan: " : "Undecided: ") +
               result.explanation);
  }
  result.trace = trace.lines();
  return result;
}

}  // namespace tenon::planner

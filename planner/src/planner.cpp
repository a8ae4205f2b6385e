// The strategic planner: refinement of object-level goals to feature-level
// subgoals (sections 4.2-4.5), then the search over choice points with
// accessibility propagation (section 4.6) in both directions and a record of
// every conflict (section 6). Plan() runs the stages in turn; each is one
// function below, and the prose of the trace is the presenter's.

#include "tenon/planner/planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <numeric>

#include "pair_views.hpp"
#include "presenter.hpp"
#include "refine.hpp"
#include "search.hpp"
#include "tenon/workspace/check.hpp"
#include "tenon/workspace/task_language.hpp"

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

/// Per task, the tasks that must come before it: the `order` constraints,
/// or, without `order`, the task before it in the list.
std::vector<std::vector<int>> Preceding(const Workspace& ws) {
  const std::size_t n = ws.tasks.size();
  std::vector<std::vector<int>> preceding(n);
  if (ws.has_order) {
    for (auto [a, b] : ws.order) {
      auto& list = preceding[static_cast<std::size_t>(b)];
      if (std::find(list.begin(), list.end(), a) == list.end()) list.push_back(a);
    }
  } else {
    for (std::size_t t = 1; t < n; ++t) preceding[t].push_back(static_cast<int>(t) - 1);
  }
  return preceding;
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

/// The execution orders the search tries: the list order without `order`.
std::vector<std::vector<int>> ExecutionOrders(const Workspace& ws, const std::vector<std::vector<int>>& preceding,
                                              const PlanOptions& options, bool& complete) {
  complete = true;
  if (ws.has_order) return LinearExtensions(ws.tasks.size(), preceding, std::max(1, options.max_orders), complete);
  std::vector<std::vector<int>> orders(1, std::vector<int>(ws.tasks.size()));
  std::iota(orders[0].begin(), orders[0].end(), 0);
  return orders;
}

/// Section 4.5: every heuristic on every goal, in the rulebase's order.
void ApplyHeuristics(const Rulebase& rules, RuleContext& context, const GoalNetwork& net) {
  for (const auto& rule : rules.heuristics())
    for (int goal : net.object_goals) rule->Apply(goal, context);
}

/// Operator structures (figure 5), now that the sensor has told what it
/// could: each node's, held once per distinct value (the slots' bits).
void BuildOperatorStructures(GoalNetwork& net, const Database& db) {
  using Key = std::array<std::uint64_t, 5>;
  auto key = [](const OperatorStructure& s) {
    Key k{static_cast<std::uint64_t>(s.operation), 0, 0, 0, 0};
    std::memcpy(&k[1], &s.angle_of_rotation, sizeof(double));
    std::memcpy(&k[2], &s.receiver_distance, sizeof(double));
    std::memcpy(&k[3], &s.insertion_distance, sizeof(double));
    std::memcpy(&k[4], &s.threading_rotation, sizeof(double));
    return k;
  };
  std::map<Key, std::uint32_t> index;
  net.structures.clear();
  std::vector<PairView> views;
  for (GoalNode& node : net.nodes) {
    if (node.level != GoalNode::Level::kFeature) continue;
    const OperationSpec& spec = Spec(node.operation);
    Views(node.mating, db, spec.NeedsSymmetry(), views);
    const OperatorStructure s = spec.Structure(views);
    const auto [it, added] = index.emplace(key(s), static_cast<std::uint32_t>(net.structures.size()));
    if (added) net.structures.push_back(s);
    node.structure = it->second;
  }
}

/// The make-guess rule: the most promising subgoal is the current choice,
/// the others wait among the choice points, best first.
void SelectSubgoals(GoalNetwork& net, Presenter& presenter) {
  for (std::size_t t = 0; t < net.object_goals.size(); ++t) {
    ObjectGoal& goal = net.Goal(static_cast<int>(t));
    std::vector<int> order = net.Candidates(static_cast<int>(t));
    SortByPreference(net, order);
    net.GoalNodeOf(static_cast<int>(t)).rules_applied.emplace_back("make-guess");
    if (goal.subgoals.size() > 1) presenter.Guess(static_cast<int>(t), order[0]);
    goal.subgoals = {order[0]};
    goal.choice_points.assign(order.begin() + 1, order.end());
  }
}

/// The outcome of the search over the execution orders.
struct OrdersOutcome {
  SearchOutcome best;
  std::size_t orders = 0;
  bool complete_orders = true;
};

/// Searches one execution order. A plan the validator turns down adds a
/// nogood, and the search goes on without that combination until a plan
/// holds or none is left. `every_order`: the nogoods found so far that hold
/// in every order (Nogood::every_order), the search's starting point here;
/// the ones found here join it.
SearchOutcome SearchOrder(const Workspace& ws, const Database& db, const GoalNetwork& net,
                          const std::vector<int>& order, const PlanOptions& options, Presenter& presenter,
                          QuestionCache& cache, SearchStats& stats, std::vector<Nogood>& every_order) {
  std::vector<Nogood> nogoods = every_order;
  SearchOutcome outcome;
  std::vector<int> rejected;  // the choices of the last plan the validator turned down
  for (int round = 0;; ++round) {
    outcome = RunSearch(ws, db, net, order, options, presenter, cache, nogoods, round == 0);
    if (outcome.status == PlanStatus::kPlanned && !rejected.empty() && presenter.enabled())
      for (std::size_t t = 0; t < rejected.size(); ++t) {
        if (outcome.choice[t] == rejected[t]) continue;
        SearchEvent e;
        e.kind = SearchEvent::Kind::kNewChoice;
        e.task = static_cast<int>(t);
        e.node = outcome.choice[t];
        e.other = rejected[t];
        presenter.Emit(e);
      }
    if (outcome.status != PlanStatus::kPlanned || !options.validator) break;
    std::optional<Nogood> violation = options.validator->Check(order, outcome.choice, net);
    if (!violation) break;
    ++stats.rejected_plans;
    rejected = outcome.choice;
    if (presenter.enabled()) {
      SearchEvent e;
      e.kind = SearchEvent::Kind::kPlanRejected;
      e.text = violation->reason;
      presenter.Emit(e);
    }
    if (violation->choices.empty() || round + 1 >= options.max_validation_rounds) {
      outcome.status = PlanStatus::kUndecided;
      outcome.explanation = "the geometric model rejected " + std::to_string(round + 1) +
                            " plans in a row (the last: " + violation->reason + ")";
      break;
    }
    if (violation->every_order) every_order.push_back(*violation);
    nogoods.push_back(std::move(*violation));
  }
  outcome.nogoods = nogoods;
  return outcome;
}

/// Tries the execution orders in turn and keeps the best outcome: a plan
/// over none, less backtracking over more.
OrdersOutcome SearchOrders(const Workspace& ws, const Database& db, const GoalNetwork& net,
                           const std::vector<std::vector<int>>& preceding, const PlanOptions& options,
                           PlanResult& result, std::vector<Nogood>& every_order) {
  OrdersOutcome out;
  const std::vector<std::vector<int>> orders = ExecutionOrders(ws, preceding, options, out.complete_orders);
  out.orders = orders.size();
  bool have_best = false;
  QuestionCache cache;
  for (const auto& order : orders) {
    ++result.stats.orders_tried;
    Trace order_trace(options.trace);
    Presenter presenter(ws, db, net, order_trace);
    SearchOutcome outcome = SearchOrder(ws, db, net, order, options, presenter, cache, result.stats, every_order);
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
                        (outcome.status == PlanStatus::kPlanned && out.best.status != PlanStatus::kPlanned) ||
                        (outcome.status == PlanStatus::kPlanned && effort(outcome) < effort(out.best));
    if (better) {
      out.best = std::move(outcome);
      out.best.trace_lines = order_trace.lines();
      have_best = true;
    }
    // An order that needs no backtracking is the one to take; and an
    // infeasibility that does not depend on the order holds for all orders.
    const SearchOutcome& last = better ? out.best : outcome;
    if (out.best.status == PlanStatus::kPlanned && effort(out.best) == 0) break;
    if (last.status == PlanStatus::kInfeasible && !last.order_dependent) break;
    if (last.status == PlanStatus::kUndecided && last.budget_exhausted) break;
  }
  return out;
}

/// Whether the precedences (before, after) over n tasks are acyclic.
bool AcyclicOrder(std::size_t n, const std::vector<std::pair<int, int>>& order) {
  std::vector<std::vector<int>> next(n);
  for (auto [a, b] : order) next[static_cast<std::size_t>(a)].push_back(b);
  std::vector<int> state(n, 0);
  std::function<bool(int)> visit = [&](int v) {
    state[static_cast<std::size_t>(v)] = 1;
    for (int w : next[static_cast<std::size_t>(v)]) {
      if (state[static_cast<std::size_t>(w)] == 1) return false;
      if (state[static_cast<std::size_t>(w)] == 0 && !visit(w)) return false;
    }
    state[static_cast<std::size_t>(v)] = 2;
    return true;
  };
  for (std::size_t v = 0; v < n; ++v)
    if (state[v] == 0 && !visit(static_cast<int>(v))) return false;
  return true;
}

/// Why a nogood asked for a precedence: its rejected goal (the first of its
/// choices, as every validator puts it), that goal's features and the parts
/// it named.
AddedOrderReason Because(const Database& db, const GoalNetwork& net, const Nogood& nogood) {
  AddedOrderReason because;
  because.reason = nogood.reason;
  because.obstacles = nogood.parts;
  if (nogood.choices.empty()) return because;
  const auto [task, node] = nogood.choices.front();
  because.goal = task;
  if (node >= 0 && static_cast<std::size_t>(node) < net.nodes.size())
    for (const MatingPair& p : net.nodes[static_cast<std::size_t>(node)].mating)
      because.mating.emplace_back(db.Name(p.first), db.Name(p.second));
  return because;
}

/// The orders tried, and when none holds a plan, the validator's
/// order-dependent nogoods (Nogood::precede) taken one at a time: the
/// first precedence not yet added that keeps the constraints acyclic joins
/// the `order` constraints (the file's, or none when it has no `order`
/// section: the list order is what the precedence overturns), and the orders
/// allowed by them are searched, with the same database, goal network and
/// answers, and the nogoods that hold in every order (Nogood::every_order);
/// the others are the order's. At most one round a task. Why each
/// precedence was added goes to result.added_order_reasons.
OrdersOutcome SearchOrdersLearningPrecedences(const Workspace& ws, const Database& db, const GoalNetwork& net,
                                              const std::vector<std::vector<int>>& preceding,
                                              const PlanOptions& options, PlanResult& result) {
  std::vector<Nogood> every_order;
  OrdersOutcome searched = SearchOrders(ws, db, net, preceding, options, result, every_order);
  std::vector<std::pair<int, int>> constraints = ws.has_order ? ws.order : std::vector<std::pair<int, int>>{};
  for (std::size_t round = 0; round < ws.tasks.size() && searched.best.status != PlanStatus::kPlanned; ++round) {
    std::optional<std::pair<int, int>> next;
    const Nogood* asked_by = nullptr;
    for (const Nogood& g : searched.best.nogoods) {
      for (const auto& p : g.precede) {
        if (std::find(result.added_order.begin(), result.added_order.end(), p) != result.added_order.end()) continue;
        std::vector<std::pair<int, int>> with = constraints;
        with.push_back(p);
        if (!AcyclicOrder(ws.tasks.size(), with)) continue;
        next = p;
        asked_by = &g;
        break;
      }
      if (next) break;
    }
    if (!next) break;
    constraints.push_back(*next);
    result.added_order.push_back(*next);
    result.added_order_reasons.push_back(Because(db, net, *asked_by));
    Workspace reordered = ws;
    reordered.order = constraints;
    reordered.has_order = true;
    searched = SearchOrders(reordered, db, net, Preceding(reordered), options, result, every_order);
  }
  return searched;
}

/// The planned result: each goal's choice, its alternatives, conditions and
/// effects, in task order.
void ReportPlan(const Workspace& ws, const Database& db, const SearchOutcome& best, PlanResult& result) {
  GoalNetwork& net = result.network;
  result.sequence = best.order;
  for (std::size_t t = 0; t < ws.tasks.size(); ++t) {
    const int node_index = best.choice[t];
    ObjectGoal& goal = net.Goal(static_cast<int>(t));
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
      const bool consumed = Consumes(chosen.operation, p, db, ws.tolerances);
      for (FeatureId f : {p.first, p.second})
        goal.effects.push_back({consumed ? Condition::Kind::kConsumed : Condition::Kind::kOccupied, f, -1});
    }
    goal.postconditions = best.postconditions[t];
    GoalChoice choice;
    choice.task = static_cast<int>(t);
    choice.instruction = TaskText(ws.tasks[t]);
    choice.operation = ws.tasks[t].operation;
    choice.mating = chosen.mating;
    for (const MatingPair& p : chosen.mating) choice.mating_names.emplace_back(db.Name(p.first), db.Name(p.second));
    choice.description = Describe(chosen, db);
    choice.confidence = chosen.confidence;
    choice.alternatives = static_cast<int>(goal.choice_points.size());
    choice.op = net.Structure(chosen);
    // A tie: another candidate as good by every rule; the choice between
    // them was the tie rule's (SortByPreference), and the user is told.
    for (int c : goal.choice_points) {
      const GoalNode& other = net.nodes[static_cast<std::size_t>(c)];
      if (std::abs(other.confidence - chosen.confidence) > kSameConfidence) continue;
      choice.tied_nodes.push_back(c);
      auto& names = choice.tied_with.emplace_back();
      for (const MatingPair& p : other.mating) names.emplace_back(db.Name(p.first), db.Name(p.second));
    }
    result.goals.push_back(choice);
  }
}

}  // namespace

PlanResult Plan(const Workspace& ws, const PlanOptions& options) {
  // A workspace built in C++ has not been through the loader's checks.
  std::vector<Diagnostic> problems = CheckWorkspace(ws);
  if (problems.empty()) problems = CheckPinnedFeatures(ws);
  if (!problems.empty()) throw InvalidInput(std::move(problems));
  static const Rulebase kDefaultRules = Rulebase::Default();
  const Rulebase& rules = options.rulebase ? *options.rulebase : kDefaultRules;
  PlanResult result;
  Trace trace(options.trace);
  Database db(ws);
  GoalNetwork& net = result.network;
  Presenter presenter(ws, db, net, trace);

  // Refinement (sections 4.2, 4.3).
  const std::vector<std::vector<int>> preceding = Preceding(ws);
  Refiner refiner(ws, rules, db, net, trace.enabled());
  refiner.BuildGoals(preceding);
  presenter.Goals(preceding);
  const std::string explanation = refiner.Enumerate();
  presenter.Candidates(refiner.possibilities(), refiner.remarks());
  if (!explanation.empty()) {
    result.status = PlanStatus::kInfeasible;
    result.explanation = explanation;
    presenter.NoPlan(true, explanation);
    result.trace = trace.lines();
    return result;
  }

  // Heuristics (4.4, 4.5), operator structures, the first guess.
  presenter.Stage("Application of Heuristic Rules");
  RuleContext context{db, net, ws.tolerances, trace};
  ApplyHeuristics(rules, context, net);
  BuildOperatorStructures(net, db);
  presenter.Stage("Subgoal Selection");
  SelectSubgoals(net, presenter);

  // The search with propagation (4.6), over the execution orders.
  OrdersOutcome searched = SearchOrdersLearningPrecedences(ws, db, net, preceding, options, result);
  const SearchOutcome& best = searched.best;
  // The precedences learned from the validator, before the search in the
  // orders they allow (the searches that asked for them are not shown).
  for (std::size_t k = 0; k < result.added_order.size(); ++k) {
    const auto [before, after] = result.added_order[k];
    trace.Line("Order added: task " + std::to_string(before + 1) + " before task " + std::to_string(after + 1) +
               ", because " + result.added_order_reasons[k].reason + ".");
  }
  for (const auto& line : best.trace_lines) trace.Line(line);
  result.status = best.status;
  result.explanation = best.explanation;
  result.attempts = best.attempts;
  result.nogoods = best.nogoods;
  if (best.status == PlanStatus::kInfeasible && best.order_dependent && !searched.complete_orders) {
    result.status = PlanStatus::kUndecided;
    result.explanation = "no plan was found in the first " + std::to_string(searched.orders) +
                         " execution orders allowed by `order`, and the others were not tried: " + best.explanation;
  }
  if (result.status == PlanStatus::kPlanned) {
    ReportPlan(ws, db, best, result);
    presenter.TentativePlan(result.goals);
  } else {
    presenter.NoPlan(result.status == PlanStatus::kInfeasible, result.explanation);
  }
  presenter.Statistics(result.stats);
  result.trace = trace.lines();
  return result;
}

}  // namespace tenon::planner

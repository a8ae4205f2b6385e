// Refinement of the object-level goals to feature-level subgoals (sections
// 4.2 and 4.3): every pairing of the operands' known features, in the
// enumeration order of the paper's traces, that passes the operation's
// constraints and the rulebase's.

#include "refine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "presenter.hpp"
#include "profiles.hpp"
#include "tenon/workspace/task_language.hpp"

namespace tenon::planner {

namespace {

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// Whether the candidate uses the task's pinned features, if any: the first
/// operand's pinned feature on the first side of some pair, the second's on
/// the second side of some pair.
bool UsesPins(const std::vector<MatingPair>& mating, int pin_first, int pin_second) {
  auto uses = [&](int pin, auto side) {
    return pin == -1 || std::any_of(mating.begin(), mating.end(), [&](const MatingPair& p) { return side(p).feature == pin; });
  };
  return uses(pin_first, [](const MatingPair& p) { return p.first; }) &&
         uses(pin_second, [](const MatingPair& p) { return p.second; });
}

/// How many mating pairs a pairing of Pairings has: one, or two.
std::size_t PairingWidth(Operation op) { return Spec(op).Pairs() == 1 ? 1 : 2; }

}  // namespace

template <typename Visit>
std::size_t Refiner::Pairings(const Task& task, Visit visit) const {
  const int a = ws_.ObjectIndex(task.first), b = ws_.ObjectIndex(task.second);
  const int pin_a = PinnedFeature(ws_.objects[static_cast<std::size_t>(a)], task.first_feature);
  const int pin_b = PinnedFeature(ws_.objects[static_cast<std::size_t>(b)], task.second_feature);
  // A pin names a feature the database does not know yet (hidden): no candidate uses it.
  const bool pinned = pin_a != -1 || pin_b != -1;
  const std::vector<FeatureId> fa = db_.KnownFeatures(a), fb = db_.KnownFeatures(b);
  std::vector<MatingPair> m;
  std::size_t count = 0;
  auto offer = [&]() {
    if (pinned && !UsesPins(m, pin_a, pin_b)) return;
    visit(m);
    ++count;
  };
  if (PairingWidth(task.operation) == 1) {
    // The moving part's features outer, the receiver's inner, in file order.
    m.resize(1);
    for (FeatureId x : fa)
      for (FeatureId y : fb) {
        m[0] = {x, y};
        offer();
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
          offer();
          m[0] = {fa[l], fb[i]};
          m[1] = {fa[k], fb[j]};
          offer();
        }
  return count;
}

void Refiner::BuildGoals(const std::vector<std::vector<int>>& preceding) {
  const std::size_t n = ws_.tasks.size();
  for (std::size_t t = 0; t < n; ++t) {
    GoalNode node;
    node.level = GoalNode::Level::kObject;
    node.node_type = GoalNode::NodeType::kOr;
    node.task = static_cast<int>(t);
    node.operation = ws_.tasks[t].operation;
    net_.object_goals.push_back(static_cast<int>(net_.nodes.size()));
    net_.nodes.push_back(std::move(node));
    ObjectGoal& goal = net_.goals.emplace_back();
    goal.description = GoalDescription(ws_.tasks[t]);
    for (int p : preceding[t]) goal.preceding.push_back(p);
  }
  for (std::size_t t = 0; t < n; ++t)
    for (int p : preceding[t]) net_.Goal(p).successors.push_back(static_cast<int>(t));
}

std::size_t Refiner::Admit(int t, std::vector<bool>& admits) {
  const Task& task = ws_.tasks[static_cast<std::size_t>(t)];
  std::size_t count = 0;
  possibilities_[static_cast<std::size_t>(t)] = Pairings(task, [&](const std::vector<MatingPair>& mating) {
    const bool admitted = rules_.Admits(task.operation, mating, db_, ws_.tolerances);
    if (explain_) Remember(t, mating, admitted);
    admits.push_back(admitted);
    count += admitted;
  });
  return count;
}

void Refiner::AddCandidates(int t, const std::vector<bool>& admits, std::size_t first, std::size_t count) {
  const Task& task = ws_.tasks[static_cast<std::size_t>(t)];
  const int goal = net_.object_goals[static_cast<std::size_t>(t)];
  const std::size_t width = PairingWidth(task.operation);
  std::vector<int> accepted;
  accepted.reserve(count);
  // Profile sizes by feature, looked up once a task: a feature is in many
  // candidates, and its record is large. One table for each side of the
  // pairs (each side's features are of one object).
  const bool insertion = Spec(task.operation).Insertion();
  struct Sizes {
    int object = -1;
    std::vector<double> size;  // by feature; NaN until looked up
  } sides[2];
  auto profile_size = [&](Sizes& side, FeatureId f) {
    if (side.object != f.object) {
      side.object = f.object;
      side.size.assign(db_.object(f.object).features.size(), std::numeric_limits<double>::quiet_NaN());
    }
    double& s = side.size[static_cast<std::size_t>(f.feature)];
    if (std::isnan(s)) s = db_.feature(f).ProfileSize();
    return s;
  };
  // The pairings again, in the same order: those admitted become nodes.
  std::size_t pairing = first, i = 0;
  Pairings(task, [&](const std::vector<MatingPair>& mating) {
    if (!admits[pairing++]) return;
    GoalNode& node = net_.nodes.emplace_back();
    node.level = GoalNode::Level::kFeature;
    node.node_type = width > 1 ? GoalNode::NodeType::kAnd : GoalNode::NodeType::kOr;
    node.parent = goal;
    node.mating.assign(mating.begin(), mating.end());
    node.task = t;
    node.operation = task.operation;
    node.enumeration_index = static_cast<int>(i);
    if (insertion)
      for (const MatingPair& p : node.mating)
        node.size_difference += profile_size(sides[1], p.second) - profile_size(sides[0], p.first);
    node.rules_applied.emplace_back("operation-constraints");
    node.confidence = 1.0 / static_cast<double>(count);
    accepted.push_back(static_cast<int>(net_.nodes.size()) - 1);
    ++i;
  });
  net_.Goal(t).subgoals = std::move(accepted);
  net_.nodes[static_cast<std::size_t>(goal)].rules_applied.emplace_back("operation-constraints");
}

void Refiner::Remember(int t, const std::vector<MatingPair>& mating, bool admitted) {
  const Operation op = ws_.tasks[static_cast<std::size_t>(t)].operation;
  auto describe = [&] {
    GoalNode node;
    node.mating = mating;
    node.operation = op;
    return Describe(node, db_);
  };
  auto& remarks = remarks_[static_cast<std::size_t>(t)];
  if (!admitted) {
    // Only the added rules' rejections: the operation's own are the
    // paper's, counted in the trace, not listed.
    std::size_t failed = 0;
    std::string why;
    rules_.Admits(op, mating, db_, ws_.tolerances, &failed, &why);
    const auto own = static_cast<std::size_t>(Spec(op).ConstraintCount());
    if (failed < own) return;
    remarks.push_back({describe(), std::string(rules_.constraints()[failed - own]->Name()), why, true});
    return;
  }
  if (!Spec(op).Insertion()) return;
  for (const MatingPair& p : mating) {
    const Feature &in = db_.feature(p.first), &out = db_.feature(p.second);
    const std::optional<Containment> c = CheckContainment(in, out, ws_.tolerances);
    if (c && c->within_tolerance)
      remarks.push_back({describe(), "profile-containment",
                         ContainmentText(*c, in, db_.Name(p.first), out, db_.Name(p.second), ws_.tolerances), false});
  }
}

std::string Refiner::Enumerate() {
  const std::size_t n = ws_.tasks.size();
  possibilities_.assign(n, 0);
  remarks_.assign(n, {});
  // Every task's pairings are judged first, a bit each, so that the
  // network grows once; then the admitted ones become nodes.
  std::vector<bool> admits;
  std::vector<std::size_t> first(n), count(n);
  std::size_t total = 0;
  for (std::size_t t = 0; t < n; ++t) {
    first[t] = admits.size();
    count[t] = Admit(static_cast<int>(t), admits);
    total += count[t];
  }
  net_.nodes.reserve(net_.nodes.size() + total);
  for (std::size_t t = 0; t < n; ++t) AddCandidates(static_cast<int>(t), admits, first[t], count[t]);
  for (std::size_t t = 0; t < n; ++t)
    if (net_.Goal(static_cast<int>(t)).subgoals.empty()) return NoCandidate(static_cast<int>(t));
  return {};
}

std::string Refiner::NoCandidate(int t) const {
  const Task& task = ws_.tasks[static_cast<std::size_t>(t)];
  std::vector<std::pair<std::size_t, std::string>> why;
  Pairings(task, [&](const std::vector<MatingPair>& mating) {
    std::size_t failed = 0;
    std::string reason;
    if (!rules_.Admits(task.operation, mating, db_, ws_.tolerances, &failed, &reason)) why.emplace_back(failed, reason);
  });
  std::stable_sort(why.begin(), why.end(), [](auto& a, auto& b) { return a.first > b.first; });
  std::string pins;
  if (!task.first_feature.empty()) pins += task.first + "." + task.first_feature;
  if (!task.second_feature.empty()) pins += (pins.empty() ? "" : " and ") + task.second + "." + task.second_feature;
  std::string explanation = "goal " + std::to_string(t + 1) + " (" + TaskText(task) + "): no pair of features of " +
                            task.first + " and " + task.second +
                            (pins.empty() ? "" : " that uses " + pins + " (pinned by the task)") +
                            " satisfies the " + Upper(std::string(ToString(task.operation))) + " constraints";
  if (why.empty()) {
    explanation += pins.empty() ? " (one of the parts has too few features)" : " (there is no such pairing)";
    return explanation;
  }
  explanation += ": ";
  std::set<std::string> shown;
  for (const auto& [depth, text] : why) {
    if (depth != why.front().first || shown.size() >= 4) break;
    if (shown.insert(text).second) explanation += (shown.size() > 1 ? "; " : "") + text;
  }
  const std::size_t more = why.size() - shown.size();
  if (more > 0) explanation += " (and " + std::to_string(more) + " more pairings rejected)";
  return explanation;
}

}  // namespace tenon::planner

// Property tests over thousands of seeded random instances: every plan
// satisfies the operation constraints (checked here independently of the
// rulebase) and never reuses a feature an earlier step occupied; every
// "infeasible" agrees with an exhaustive search; the conflict-directed and
// chronological searches agree.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <functional>
#include <set>

#include "instances.hpp"
#include "tenon/planner/planner.hpp"

namespace tp = tenon::planner;
using tenon::Feature;
using tenon::FeatureType;
using tenon::Operation;
using tenon::Workspace;

namespace {

const Feature& F(const Workspace& ws, tenon::FeatureId id) {
  return ws.objects[static_cast<std::size_t>(id.object)].features[static_cast<std::size_t>(id.feature)];
}

/// The operation constraints of section 4.3, written out again.
bool SatisfiesOperation(const Workspace& ws, Operation op, const std::vector<tenon::MatingPair>& m) {
  const auto& tol = ws.tolerances;
  auto near = [&](double a, double b) { return std::abs(a - b) <= tol.nearly_equal * std::max(a, b); };
  if (op == Operation::kThread) {
    const Feature& u = F(ws, m[0].first);
    const Feature& v = F(ws, m[0].second);
    return m.size() == 1 && u.type == FeatureType::kThread && v.type == FeatureType::kThread && u.internal &&
           !v.internal && near(u.diameter, v.diameter) && near(u.width, v.width) && near(u.pitch, v.pitch);
  }
  if (m.size() != (op == Operation::kFit ? 1u : 2u)) return false;
  for (const auto& p : m) {
    const Feature& in = F(ws, p.first);
    const Feature& re = F(ws, p.second);
    const bool hollow = re.type == FeatureType::kCylindricalHole || re.type == FeatureType::kRectangularHole ||
                        re.type == FeatureType::kSemiCylindricalDepression;
    if (!hollow || in.type == FeatureType::kThread || in.ProfileSize() > re.ProfileSize() * (1 + 1e-9)) return false;
  }
  if (op == Operation::kDoubleInsert) {
    const double r = (F(ws, m[0].second).center - F(ws, m[1].second).center).norm();
    const double i = (F(ws, m[0].first).center - F(ws, m[1].first).center).norm();
    if (!near(r, i) || m[0].second == m[1].second || m[0].first == m[1].first) return false;
  }
  return true;
}

std::vector<tenon::FeatureId> Features(const std::vector<tenon::MatingPair>& m) {
  std::vector<tenon::FeatureId> out;
  for (const auto& p : m) out.insert(out.end(), {p.first, p.second});
  return out;
}

bool Operand(const Workspace& ws, int task, int object) {
  const auto& t = ws.tasks[static_cast<std::size_t>(task)];
  const auto& name = ws.objects[static_cast<std::size_t>(object)].name;
  return t.first == name || t.second == name;
}

/// Whether executing `earlier` then `later` is allowed when every question
/// about a related feature is answered `accessible`.
bool Compatible(const Workspace& ws, int te, const std::vector<tenon::MatingPair>& earlier, int tl,
                const std::vector<tenon::MatingPair>& later, bool accessible) {
  for (tenon::FeatureId f : Features(later))
    for (tenon::FeatureId g : Features(earlier)) {
      if (f == g) return false;
      if (!accessible && f.object == g.object && Operand(ws, te, f.object) &&
          F(ws, g).IsRelatedTo(F(ws, f).name))
        return false;
    }
  (void)tl;
  return true;
}

/// Exhaustive search over every combination of candidates and every
/// execution order the constraints allow.
bool ExhaustivelyFeasible(const Workspace& ws, const tp::GoalNetwork& net, bool accessible) {
  const int n = static_cast<int>(ws.tasks.size());
  std::vector<std::vector<int>> preceding(static_cast<std::size_t>(n));
  if (ws.has_order)
    for (auto [a, b] : ws.order) preceding[static_cast<std::size_t>(b)].push_back(a);
  else
    for (int t = 1; t < n; ++t) preceding[static_cast<std::size_t>(t)].push_back(t - 1);
  std::vector<int> order, choice(static_cast<std::size_t>(n), -1);
  std::vector<bool> used(static_cast<std::size_t>(n), false);
  std::function<bool()> extend = [&]() -> bool {
    if (static_cast<int>(order.size()) == n) return true;
    for (int t = 0; t < n; ++t) {
      if (used[static_cast<std::size_t>(t)]) continue;
      bool ready = true;
      for (int p : preceding[static_cast<std::size_t>(t)]) ready &= used[static_cast<std::size_t>(p)];
      if (!ready) continue;
      for (int c : net.Candidates(t)) {
        const auto& m = net.nodes[static_cast<std::size_t>(c)].mating;
        bool ok = true;
        for (int e : order)
          ok &= Compatible(ws, e, net.nodes[static_cast<std::size_t>(choice[static_cast<std::size_t>(e)])].mating, t, m, accessible);
        if (!ok) continue;
        used[static_cast<std::size_t>(t)] = true;
        order.push_back(t);
        choice[static_cast<std::size_t>(t)] = c;
        if (extend()) return true;
        used[static_cast<std::size_t>(t)] = false;
        order.pop_back();
      }
    }
    return false;
  };
  return extend();
}

/// Every valid pairing, enumerated here without the rulebase.
std::size_t CountValidPairings(const Workspace& ws, int t) {
  const auto& task = ws.tasks[static_cast<std::size_t>(t)];
  const int a = ws.ObjectIndex(task.first), b = ws.ObjectIndex(task.second);
  const int na = static_cast<int>(ws.objects[static_cast<std::size_t>(a)].features.size());
  const int nb = static_cast<int>(ws.objects[static_cast<std::size_t>(b)].features.size());
  std::size_t count = 0;
  if (task.operation != Operation::kDoubleInsert) {
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) count += SatisfiesOperation(ws, task.operation, {{{a, i}, {b, j}}});
    return count;
  }
  for (int i = 0; i < na; ++i)
    for (int k = 0; k < na; ++k)
      for (int j = 0; j < nb; ++j)
        for (int l = j + 1; l < nb; ++l)
          if (i != k) count += SatisfiesOperation(ws, task.operation, {{{a, i}, {b, j}}, {{a, k}, {b, l}}});
  return count;
}

void CheckPlan(const Workspace& ws, const tp::PlanResult& r, bool accessible, std::uint64_t seed) {
  ASSERT_EQ(r.goals.size(), ws.tasks.size()) << seed;
  ASSERT_EQ(r.sequence.size(), ws.tasks.size()) << seed;
  for (const auto& g : r.goals)
    EXPECT_TRUE(SatisfiesOperation(ws, g.operation, g.mating)) << "seed " << seed << ": " << g.description;
  for (std::size_t i = 0; i < r.sequence.size(); ++i)
    for (std::size_t j = i + 1; j < r.sequence.size(); ++j) {
      const int te = r.sequence[i], tl = r.sequence[j];
      EXPECT_TRUE(Compatible(ws, te, r.goals[static_cast<std::size_t>(te)].mating, tl,
                             r.goals[static_cast<std::size_t>(tl)].mating, accessible))
          << "seed " << seed << ": step " << i + 1 << " takes a feature step " << j + 1 << " needs";
    }
  if (ws.has_order) {
    std::vector<int> position(ws.tasks.size());
    for (std::size_t i = 0; i < r.sequence.size(); ++i) position[static_cast<std::size_t>(r.sequence[i])] = static_cast<int>(i);
    for (auto [a, b] : ws.order) EXPECT_LT(position[static_cast<std::size_t>(a)], position[static_cast<std::size_t>(b)]) << seed;
  }
}

}  // namespace

TEST(PlannerProperty, PlansAreValidAndInfeasibleAgreesWithExhaustiveSearch) {
  int planned = 0, infeasible = 0, by_search = 0, with_questions = 0;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    tenon::instances::RandomOptions opt;
    opt.holes_per_plate = 3 + static_cast<int>(seed % 6);
    opt.pegs = 1 + static_cast<int>(seed % 4);
    opt.bolts = static_cast<int>(seed % 2);
    opt.double_pegs = static_cast<int>(seed % 3 == 0);
    opt.plates = 1 + static_cast<int>(seed % 5 == 0);
    opt.partial_order = seed % 7 == 0;
    const Workspace ws = tenon::instances::RandomWorkspace(seed, opt);
    const bool accessible = seed % 2 == 0;
    tp::FixedAnswerer answers(accessible);
    tp::PlanOptions options;
    options.answerer = &answers;
    options.max_orders = 1000;
    const tp::PlanResult r = tp::Plan(ws, options);
    ASSERT_NE(r.status, tp::PlanStatus::kUndecided) << "seed " << seed << ": " << r.explanation;
    if (r.status == tp::PlanStatus::kInfeasible && r.network.nodes.size() == ws.tasks.size()) {
      // Refinement found no candidates at all for some goal: check that claim.
      bool some_goal_empty = false;
      for (int t = 0; t < static_cast<int>(ws.tasks.size()); ++t) some_goal_empty |= CountValidPairings(ws, t) == 0;
      EXPECT_TRUE(some_goal_empty) << "seed " << seed;
      ++infeasible;
      continue;
    }
    for (int t = 0; t < static_cast<int>(ws.tasks.size()); ++t) {
      EXPECT_EQ(r.network.Candidates(t).size(), CountValidPairings(ws, t)) << "seed " << seed << " task " << t + 1;
    }
    const bool feasible = ExhaustivelyFeasible(ws, r.network, accessible);
    EXPECT_EQ(r.status == tp::PlanStatus::kPlanned, feasible) << "seed " << seed << ": " << r.explanation;
    if (r.status == tp::PlanStatus::kPlanned) {
      CheckPlan(ws, r, accessible, seed);
      ++planned;
    } else {
      EXPECT_FALSE(r.explanation.empty());
      ++infeasible;
      ++by_search;
    }
    with_questions += !r.questions.empty();
  }
  // The generator must give both kinds, or the test proves little.
  EXPECT_GT(planned, 300);
  EXPECT_GT(infeasible, 300);
  EXPECT_GT(by_search, 100) << "infeasible sets that only the search can prove";
  EXPECT_GT(with_questions, 100) << "instances where accessibility questions arose";
  std::printf("planned %d, infeasible %d (by search %d), with questions %d\n", planned, infeasible, by_search,
              with_questions);
}

TEST(PlannerProperty, ChronologicalAndConflictDirectedAgree) {
  for (std::uint64_t seed = 5000; seed < 5600; ++seed) {
    tenon::instances::RandomOptions opt;
    opt.holes_per_plate = 4 + static_cast<int>(seed % 4);
    opt.pegs = 2 + static_cast<int>(seed % 3);
    const Workspace ws = tenon::instances::RandomWorkspace(seed, opt);
    tp::FixedAnswerer answers(seed % 3 != 0);
    tp::PlanOptions fast;
    fast.answerer = &answers;
    tp::PlanOptions chrono = fast;
    chrono.search = tp::SearchStrategy::kChronological;
    const auto a = tp::Plan(ws, fast);
    const auto b = tp::Plan(ws, chrono);
    ASSERT_EQ(a.status, b.status) << "seed " << seed;
    EXPECT_LE(a.stats.steps, b.stats.steps) << "seed " << seed;
  }
}

TEST(PlannerProperty, MorePegsThanHolesIsInfeasibleAndSaysWhy) {
  const Workspace ws = tenon::instances::PegsIntoHoles(51, 50);
  const tp::PlanResult r = tp::Plan(ws, {});
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("51 (fit peg51 into plate)"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("only 50 features"), std::string::npos) << r.explanation;
  EXPECT_NE(r.explanation.find("plate.h50"), std::string::npos);
  EXPECT_EQ(r.stats.steps, 0) << "the matching test proves it before any choice";
}

TEST(PlannerProperty, ChronologicalSearchGivesUpOnMorePegsThanHoles) {
  const Workspace ws = tenon::instances::PegsIntoHoles(9, 8);
  tp::PlanOptions options;
  options.search = tp::SearchStrategy::kChronological;
  options.max_steps = 20000;
  const tp::PlanResult r = tp::Plan(ws, options);
  EXPECT_EQ(r.status, tp::PlanStatus::kUndecided);
  EXPECT_NE(r.explanation.find("budget"), std::string::npos);
}

TEST(PlannerProperty, SameInputSameResult) {
  const Workspace ws = tenon::instances::RandomWorkspace(42, {});
  tp::FixedAnswerer yes(true);
  tp::PlanOptions options;
  options.answerer = &yes;
  options.trace = true;
  const auto a = tp::Plan(ws, options);
  const auto b = tp::Plan(ws, options);
  EXPECT_EQ(a.trace, b.trace);
  EXPECT_EQ(a.sequence, b.sequence);
}

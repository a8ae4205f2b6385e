// The goal network's slots after planning, and the choice of an execution
// order under `order` constraints.

#include <gtest/gtest.h>

#include <algorithm>
#include <span>
#include <string_view>

#include "tenon/workspace/loader.hpp"
#include "tenon/planner/compact_list.hpp"
#include "tenon/planner/small_list.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/planner/rulebase.hpp"

namespace tp = tenon::planner;

namespace {

tenon::Workspace Example(const std::string& name) {
  return tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/examples/" + name);
}

bool Has(std::span<const tp::Condition> conditions, tp::Condition::Kind kind, const tenon::Workspace& ws,
         const std::string& feature) {
  return std::any_of(conditions.begin(), conditions.end(), [&](const tp::Condition& c) {
    const auto& o = ws.objects[static_cast<std::size_t>(c.feature.object)];
    return c.kind == kind && o.name + "." + o.features[static_cast<std::size_t>(c.feature.feature)].name == feature;
  });
}

}  // namespace

TEST(GoalNetwork, HuberSlotsHoldPreconditionsPostconditionsAndEffects) {
  const auto ws = Example("huber.yaml");
  tp::FixedAnswerer yes(true);
  tp::PlanOptions options;
  options.answerer = &yes;
  const auto r = tp::Plan(ws, options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  const tp::GoalNode& n1 = r.network.GoalNodeOf(0);
  EXPECT_EQ(n1.level, tp::GoalNode::Level::kObject);
  EXPECT_EQ(n1.node_type, tp::GoalNode::NodeType::kOr);
  const tp::ObjectGoal& g1 = r.network.Goal(0);
  EXPECT_EQ(g1.successors.ToVector(), std::vector<int>{1});
  EXPECT_EQ(r.network.Goal(1).preceding.ToVector(), std::vector<int>{0});
  ASSERT_EQ(g1.subgoals.size(), 1u);
  EXPECT_EQ(r.network.nodes[static_cast<std::size_t>(g1.subgoals[0])].parent, r.network.object_goals[0]);
  EXPECT_EQ(g1.choice_points.size(), 2u);
  using K = tp::Condition::Kind;
  EXPECT_TRUE(Has(g1.preconditions, K::kAccessible, ws, "part-a.a3"));
  EXPECT_TRUE(Has(g1.preconditions, K::kAccessible, ws, "part-b.b1"));
  EXPECT_TRUE(Has(g1.postconditions, K::kAccessible, ws, "part-a.a4")) << "propagated from goal 2";
  EXPECT_FALSE(Has(g1.postconditions, K::kAccessible, ws, "part-b.b3")) << "B3 is not related to B1";
  // A 3.4 face in a 3.6 hole is not a close fit: occupied, not consumed.
  EXPECT_TRUE(Has(g1.effects, K::kOccupied, ws, "part-a.a3"));
  // Threading consumes.
  EXPECT_TRUE(Has(r.network.Goal(1).effects, K::kConsumed, ws, "part-a.a4"));
  const auto& applied = g1.heuristics_applied;
  EXPECT_NE(std::find(applied.begin(), applied.end(), "closeness-of-fit"), applied.end());
  EXPECT_NE(std::find(applied.begin(), applied.end(), "find-distinguishing-feature"), applied.end());
  EXPECT_NE(std::find(n1.rules_applied.begin(), n1.rules_applied.end(), "make-guess"), n1.rules_applied.end());
}

TEST(GoalNetwork, ArbibCloseFitConsumesTheHole) {
  const auto ws = Example("arbib.yaml");
  const auto r = tp::Plan(ws, {});
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  EXPECT_TRUE(Has(r.network.Goal(0).effects, tp::Condition::Kind::kConsumed, ws, "part-e.e2"));
  EXPECT_EQ(r.network.Goal(0).choice_points.size(), 3u);
}

TEST(GoalNetwork, FeatureLevelNodesAreSmallAndDescribedOnDemand) {
  // One node per admitted pairing: 110,040 on the 892-task benchmark
  // (benchmarks/README.md). With a std::vector per list a node was 360
  // bytes; with the object-level goals' text and lists in the node, 200.
  EXPECT_LE(sizeof(tp::GoalNode), 104u);
  const auto ws = Example("huber.yaml");
  tp::FixedAnswerer yes(true);
  tp::PlanOptions options;
  options.answerer = &yes;
  const auto r = tp::Plan(ws, options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  const tp::ObjectGoal& goal = r.network.Goal(0);
  EXPECT_EQ(goal.description, "(fit part-b in part-a)");
  const tp::GoalNode& chosen = r.network.nodes[static_cast<std::size_t>(goal.subgoals.front())];
  EXPECT_EQ(chosen.level, tp::GoalNode::Level::kFeature);
  EXPECT_EQ(r.goals[0].description, "(fit feature b1 of part-b in feature a3 of part-a)");
  ASSERT_EQ(chosen.rules_applied.size(), 1u);
  EXPECT_EQ(chosen.rules_applied[0], "operation-constraints");
}

TEST(GoalNetwork, FeatureLevelNodesHoldTheirPairsInPlaceAndShareTheirStructures) {
  // Two allocations a node (its mating pairs and its one rule name) were
  // most of the planner's malloc time on the 892-task benchmark; and the
  // operator structure, 40 bytes a node, takes few distinct values.
  for (const char* name : {"huber.yaml", "torras.yaml", "arbib.yaml"}) {
    const auto ws = Example(name);
    tp::FixedAnswerer yes(true);
    tp::PlanOptions options;
    options.answerer = &yes;
    const auto r = tp::Plan(ws, options);
    ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << name;
    std::size_t features = 0;
    for (const tp::GoalNode& node : r.network.nodes) {
      if (node.level != tp::GoalNode::Level::kFeature) continue;
      ++features;
      const auto* begin = reinterpret_cast<const char*>(&node);
      const auto in_node = [&](const void* p) {
        const auto* c = static_cast<const char*>(p);
        return c >= begin && c < begin + sizeof(node);
      };
      ASSERT_FALSE(node.mating.empty());
      EXPECT_TRUE(in_node(node.mating.data())) << name << ": the mating pairs are in the node";
      EXPECT_TRUE(in_node(node.rules_applied.data())) << name << ": the rule name is in the node";
      ASSERT_LT(node.structure, r.network.structures.size());
    }
    EXPECT_GT(features, r.network.structures.size()) << name << ": structures are shared";
    for (std::size_t t = 0; t < r.goals.size(); ++t) {
      const int chosen = r.network.Goal(static_cast<int>(t)).subgoals.front();
      const tenon::OperatorStructure& s = r.network.Structure(chosen);
      EXPECT_EQ(s.operation, r.goals[t].operation) << name;
      EXPECT_EQ(s.angle_of_rotation, r.goals[t].op.angle_of_rotation) << name;
      EXPECT_EQ(s.receiver_distance, r.goals[t].op.receiver_distance) << name;
      EXPECT_EQ(s.insertion_distance, r.goals[t].op.insertion_distance) << name;
      EXPECT_EQ(s.threading_rotation, r.goals[t].op.threading_rotation) << name;
    }
  }
}

TEST(SmallList, KeepsNInPlaceAndMovesLongerListsToTheHeap) {
  using Pairs = tp::SmallList<tenon::MatingPair, 2>;
  Pairs a;
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.capacity(), 2u);
  a.push_back({{0, 1}, {2, 3}});
  a.push_back({{4, 5}, {6, 7}});
  const auto* in_place = a.data();
  EXPECT_GE(reinterpret_cast<const char*>(in_place), reinterpret_cast<const char*>(&a));
  EXPECT_LT(reinterpret_cast<const char*>(in_place), reinterpret_cast<const char*>(&a) + sizeof(a));
  a.push_back(a[0]);  // an element of its own, while it moves to the heap
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NE(a.data(), in_place);
  EXPECT_EQ(a[2].first.feature, 1);
  EXPECT_EQ(a[1].second.object, 6);
  for (int i = 0; i < 20; ++i) a.push_back({{i, i}, {i, i}});
  ASSERT_EQ(a.size(), 23u);
  EXPECT_EQ(a.back().first.object, 19);
  Pairs b = a;  // a copy owns its own block
  b[0].first.object = 42;
  EXPECT_EQ(a[0].first.object, 0);
  Pairs c = std::move(b);  // the heap block moves
  EXPECT_TRUE(b.empty());  // NOLINT: moved-from lists are empty
  EXPECT_EQ(c.size(), 23u);
  EXPECT_EQ(c[0].first.object, 42);
  const std::vector<tenon::MatingPair> v = {{{9, 9}, {8, 8}}};
  c = v;  // a vector in, as the rooms hand them
  ASSERT_EQ(c.size(), 1u);
  const std::vector<tenon::MatingPair> back = c;  // and out
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].second.feature, 8);
  Pairs d = c;  // in place again: a short copy needs no block
  Pairs e = std::move(d);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].first.object, 9);
  e.clear();
  EXPECT_TRUE(e.empty());
  tp::SmallList<std::string_view, 1> names;
  names.emplace_back("operation-constraints");
  names.emplace_back("make-guess");
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names.front(), "operation-constraints");
  EXPECT_EQ(names.back(), "make-guess");
}

TEST(CompactList, BehavesAsAVectorInOnePointer) {
  EXPECT_EQ(sizeof(tp::CompactList<tp::Condition>), sizeof(void*));
  tp::CompactList<int> a;
  EXPECT_TRUE(a.empty());
  EXPECT_EQ(a.begin(), a.end());
  for (int i = 0; i < 100; ++i) a.push_back(i);
  ASSERT_EQ(a.size(), 100u);
  EXPECT_EQ(a.front(), 0);
  EXPECT_EQ(a.back(), 99);
  a.push_back(a[3]);  // an element of its own, while it grows
  EXPECT_EQ(a.back(), 3);
  a.erase(a.begin() + 1);
  EXPECT_EQ(a[1], 2);
  EXPECT_EQ(a.size(), 100u);
  tp::CompactList<int> b = a;  // a copy owns its own block
  b[0] = 42;
  EXPECT_EQ(a[0], 0);
  EXPECT_FALSE(a == b);
  b[0] = 0;
  EXPECT_TRUE(a == b);
  tp::CompactList<int> c = std::move(b);
  EXPECT_TRUE(b.empty());  // NOLINT: moved-from lists are empty
  EXPECT_EQ(c.size(), 100u);
  c = {7};
  EXPECT_EQ(c.ToVector(), std::vector<int>{7});
  c = std::vector<int>{1, 2, 3};
  EXPECT_EQ(c.ToVector(), (std::vector<int>{1, 2, 3}));
  c.assign(a.begin(), a.begin() + 2);
  EXPECT_EQ(c.ToVector(), (std::vector<int>{0, 2}));
  c.clear();
  EXPECT_TRUE(c.empty());
  tp::CompactList<std::string_view> names;
  names.emplace_back("make-guess");
  EXPECT_EQ(names.front(), "make-guess");
  tp::CompactList<tp::Condition> conditions;
  conditions.push_back({tp::Condition::Kind::kConsumed, {1, 2}, 3});
  EXPECT_EQ(conditions[0].feature.feature, 2);
  EXPECT_EQ(conditions[0].from_goal, 3);
}

TEST(GoalNetwork, TorrasOperatorStructureHoldsDistances) {
  const auto r = tp::Plan(Example("torras.yaml"), {});
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  EXPECT_NEAR(r.goals[1].op.receiver_distance, 1.5, 1e-9);
  EXPECT_NEAR(r.goals[1].op.insertion_distance, 1.5, 1e-9);
}

TEST(ExecutionOrder, PicksTheOrderThatNeedsLeastBacktracking) {
  // Threading first would make the planner give up its preferred hole h1
  // (next to the thread) only after trying; fitting first lets it see the
  // conflict at once. The list order is 1, 2; the planner picks 2, 1.
  const auto ws = tenon::ParseWorkspace(R"(tenon: 1
objects:
  plate:
    size: [6, 4, 1]
    features:
      h1: {type: cylindrical-hole, diameter: 1.0, depth: 1, center: [-1, 0, 0.5], adjacent: [t1]}
      t1: {type: thread, internal: true, diameter: 1.0, width: 0.5, pitch: 0.2, center: [-1, 0, 0.5]}
      h2: {type: cylindrical-hole, diameter: 1.2, depth: 1, center: [1, 0, 0.5]}
  bolt: {size: [3, 1, 1], features: {x: {type: thread, internal: false, diameter: 1.0, width: 0.5, pitch: 0.2}}}
  peg: {size: [2, 1, 1], features: {s: {type: cylindrical-shaft, diameter: 1.0, height: 2}}}
tasks:
  - thread plate with bolt
  - fit peg into plate
order: []
)", "order.yaml");
  tp::FixedAnswerer no(false);
  tp::PlanOptions options;
  options.answerer = &no;
  const auto r = tp::Plan(ws, options);
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned) << r.explanation;
  EXPECT_EQ(r.sequence, (std::vector<int>{1, 0}));
  EXPECT_EQ(r.goals[1].mating_names[0].second, "plate.h2");
  EXPECT_EQ(r.stats.orders_tried, 2);
  // With the order fixed by the list, the same plan needs a backtrack.
  auto fixed = ws;
  fixed.has_order = false;
  const auto listed = tp::Plan(fixed, options);
  ASSERT_EQ(listed.status, tp::PlanStatus::kPlanned);
  EXPECT_EQ(listed.sequence, (std::vector<int>{0, 1}));
  auto accepted = [](const tp::PlanResult& p) {
    return std::count_if(p.attempts.begin(), p.attempts.end(), [](const tp::Attempt& a) { return a.accepted; });
  };
  EXPECT_EQ(accepted(r), 2) << "one choice per goal: nothing taken back";
  EXPECT_EQ(accepted(listed), 3) << "the fit into h1 is taken back";
  EXPECT_EQ(listed.stats.backtracks, 1);
}

TEST(ExecutionOrder, FollowsOrderConstraints) {
  auto ws = Example("arbib.yaml");
  ws.order = {{1, 0}};
  const auto r = tp::Plan(ws, {});
  ASSERT_EQ(r.status, tp::PlanStatus::kPlanned);
  EXPECT_EQ(r.sequence, (std::vector<int>{1, 0}));
  // G now goes first: F keeps its favourite, E3, and G takes E2.
  EXPECT_EQ(r.goals[0].mating_names[0].second, "part-e.e3");
  EXPECT_EQ(r.goals[1].mating_names[0].second, "part-e.e2");
}

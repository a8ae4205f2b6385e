// The search's counts and answers on instances where it works hard: the
// number of distinct pairs of choices checked (said when an infeasibility
// has more conflicts than are listed), under both strategies, and the
// choices of a plan of many tasks. The figures are those of the search
// before its indexes (the kept matching, the index of goals by object, the
// tree of paths that counts the pairs): they must not move.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "instances.hpp"
#include "tenon/planner/planner.hpp"
#include "tenon/planner/questions.hpp"
#include "tenon/workspace/loader.hpp"

namespace tp = tenon::planner;

namespace {

tp::PlanResult PlanChain(tp::SearchStrategy strategy) {
  const tenon::Workspace ws =
      tenon::LoadWorkspace(std::string(TENON_SOURCE_DIR) + "/tests/data/planner/chain-of-holes.yaml");
  tp::FixedAnswerer no(false);
  tp::PlanOptions options;
  options.answerer = &no;
  options.search = strategy;
  return tp::Plan(ws, options);
}

}  // namespace

TEST(PlannerCounts, PairsCheckedConflictDirected) {
  const tp::PlanResult r = PlanChain(tp::SearchStrategy::kConflictDirected);
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("; and more conflicts (2714 pairs of choices recorded)"), std::string::npos)
      << r.explanation;
}

TEST(PlannerCounts, PairsCheckedChronological) {
  // Chronological backtracking considers candidates many times over: the
  // pairs met again are counted once.
  const tp::PlanResult r = PlanChain(tp::SearchStrategy::kChronological);
  ASSERT_EQ(r.status, tp::PlanStatus::kInfeasible);
  EXPECT_NE(r.explanation.find("; and more conflicts (2864 pairs of choices recorded)"), std::string::npos)
      << r.explanation;
}

TEST(PlannerCounts, ManyTasksPlanIsTheSameUnderBothStrategiesAndTheMatchingHolds) {
  // 200 pegs into 6 plates of holes of five sizes: every goal shares its
  // plate with about 33 others. Both strategies find the same first plan
  // (candidates passed over, none abandoned after being chosen), and no hole serves
  // two pegs.
  const tenon::Workspace ws = tenon::instances::ManyTasks(200, 800, 7);
  tp::PlanOptions fast;
  tp::PlanOptions chrono;
  chrono.search = tp::SearchStrategy::kChronological;
  const tp::PlanResult a = tp::Plan(ws, fast), b = tp::Plan(ws, chrono);
  ASSERT_EQ(a.status, tp::PlanStatus::kPlanned);
  ASSERT_EQ(b.status, tp::PlanStatus::kPlanned);
  ASSERT_EQ(a.goals.size(), 200u);
  std::set<std::string> used;
  for (std::size_t t = 0; t < a.goals.size(); ++t) {
    EXPECT_EQ(a.goals[t].mating_names, b.goals[t].mating_names) << "task " << t + 1;
    for (const auto& [first, second] : a.goals[t].mating_names) {
      EXPECT_TRUE(used.insert(first).second) << first;
      EXPECT_TRUE(used.insert(second).second) << second;
    }
  }
}
